// What the hybrid controllers of chapter 3 follow: at each time t, the desired X^d, X_dot^d,
// X_ddot^d of the tool frame E in frame 0 (a TaskSample), the control mode (free motion or
// contact: which rows the selection matrix S (2.17) keeps) and the compliance frame c
// (§3.2.1, (3.30) planar, (3.56) spatial) in which position and force are controlled.
//
// Compliance frame convention (one for both tasks): the rows of R_c0 are the axes of c in
// frame 0, with z_c the inward surface normal, i.e. the direction in which the tool pushes
// on the environment and in which the force is controlled:
//   planar task: x_c = t = (cos b0, 0, sin b0) along the plane, y_c = -y0, z_c = -n_out;
//     constant (the thesis' c_beta0 is constant, (3.32) -> (3.33));
//   3-D task: c = the desired tool frame E^d of (3.55) (the thesis takes c = E; at the
//     desired value the frame is a known function of time, and z_E^d = -n(u, v)), so
//     R_c0 = (R_0E^d)^T and dR_c0/dt = -R_c0 [w^d]x.
// Orientation is controlled in the base frame (the modified scheme of Fig. 3.20').
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "puma560/trajectory/planar_task.hpp"
#include "puma560/trajectory/sphere_task.hpp"
#include "puma560/trajectory/task_sample.hpp"

namespace puma {

// The coordinates the position loop works in.
enum class ControlSpace {
  planar,   // (x_c, z_c, phi) on joints 2, 3, 5 (joints 1, 4, 6 locked), phi = theta2+theta3+theta5
  spatial,  // (x_c, y_c, z_c, alpha, beta, gamma) on all six joints, Z-Y-Z Euler angles in frame 0
};

enum class ControlMode : std::uint8_t {
  free_motion,  // S = I: every direction position-controlled
  contact,      // S drops the normal direction z_c: force-controlled (3.28)
};

struct ReferenceSample {
  TaskSample desired;  // X^d, X_dot^d, X_ddot^d in frame 0
  ControlMode mode = ControlMode::free_motion;
  Eigen::Matrix3d R_c0 = Eigen::Matrix3d::Identity();  // rows: x_c, y_c, z_c in frame 0
  Eigen::Matrix3d R_c0_dot = Eigen::Matrix3d::Zero();  // its time derivative
};

class TaskReference {
 public:
  virtual ~TaskReference() = default;
  virtual ControlSpace space() const noexcept = 0;
  virtual ReferenceSample sample(double t_s) const = 0;
  // The instants [s] where X_ddot^d or the mode jumps (bang-bang corners, the planned
  // arrival), in increasing order; the simulator ends its steps on them.
  virtual std::vector<double> switching_times() const { return {}; }
  // The planned arrival on the surface, where the clock switches to contact mode (+inf:
  // never).
  virtual double planned_contact_time_s() const noexcept { return INFINITY; }
};

// Where a task trajectory's reference jumps: the corners of its bang-bang profiles (the
// acceleration switches) and its planned contact time (the mode switch), sorted, each once.
std::vector<double> task_switching_times(const PlanarTrajectory& trajectory);
std::vector<double> task_switching_times(const SphereTrajectory& trajectory);

// A reference that follows a planned task trajectory (planar or 3-D): the space it is planned
// in, the trajectory and its planned arrival on the surface, where the mode switches.
template <class Trajectory, ControlSpace Space>
class TrajectoryTaskReference : public TaskReference {
 public:
  ControlSpace space() const noexcept override { return Space; }
  std::vector<double> switching_times() const override { return task_switching_times(traj_); }
  double planned_contact_time_s() const noexcept override { return traj_.contact_time_s; }
  const Trajectory& trajectory() const noexcept { return traj_; }

 protected:
  explicit TrajectoryTaskReference(Trajectory trajectory) : traj_(std::move(trajectory)) {}
  // Free motion before the planned contact time, contact mode from then on.
  ControlMode mode_at(double t_s) const noexcept {
    return t_s < traj_.contact_time_s ? ControlMode::free_motion : ControlMode::contact;
  }
  Trajectory traj_;
};

// The planar task of §3.3 (lib/puma560/trajectory/planar_task.hpp): free motion until the arrival
// at A (t < T1), contact mode from then on (dwell and sliding).
class PlanarTaskReference final
    : public TrajectoryTaskReference<PlanarTrajectory, ControlSpace::planar> {
 public:
  explicit PlanarTaskReference(PlanarTrajectory trajectory);
  ReferenceSample sample(double t_s) const override;

 private:
  Eigen::Matrix3d R_c0_;
};

// The 3-D task of §3.4 (lib/puma560/trajectory/sphere_task.hpp): free approach until t < T1,
// contact mode from then on.
class SphereTaskReference final
    : public TrajectoryTaskReference<SphereTrajectory, ControlSpace::spatial> {
 public:
  explicit SphereTaskReference(SphereTrajectory trajectory);
  ReferenceSample sample(double t_s) const override;
};

// A fixed pose held for ever, in free-motion mode, compliance frame = frame 0 (tests of the
// position laws: initial-error responses and steady-state errors under model error).
// For the planar space the pose must be a planar one (R = RotY(phi)).
class ConstantPoseReference final : public TaskReference {
 public:
  ConstantPoseReference(ControlSpace space, const Pose& X_0E);
  ControlSpace space() const noexcept override { return space_; }
  ReferenceSample sample(double t_s) const override;

 private:
  ControlSpace space_;
  TaskSample sample_;
};

// The compliance frame of the planar task from the plane's tangent and outward normal.
Eigen::Matrix3d planar_compliance_rotation(const ContactPlane& plane) noexcept;

}  // namespace puma
