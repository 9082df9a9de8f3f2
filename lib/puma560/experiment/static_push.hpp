// A static push on a plane: the defining experiment of the chapter-2 structures
// (proofs/chapter2_structures.md). The robot starts at rest at a configuration q, the tool
// point E already inside a plane by `penetration_m` (the bilateral environment (1.84) moves
// with it), and the reference holds the pose of E at q in contact mode, with the compliance
// frame of the plane (z_c the inward normal). Planar: joints 2, 3, 5 free, the plane's
// outward normal (-sin b0, 0, cos b0) in the x0-z0 plane (planar_compliance_rotation);
// spatial: all joints free, any outward normal.
#pragma once

#include <memory>

#include "puma560/control/hold_reference.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {

struct StaticPush {
  SimulationModel plant;
  std::shared_ptr<const ContactHoldReference> reference;
  InitialState initial;
  Pose X_0E_desired;     // the pose of E at q
  Eigen::Matrix3d R_c0;  // compliance frame, rows in frame 0
  Eigen::Vector3d outward_normal_0;
};

struct StaticPushOptions {
  double penetration_m = 0.005;                                     // k_e delta = the initial force
  double mass_kg = 0.3, damping_N_s_m = 1.0, stiffness_N_m = 2000;  // M_e, B_e, k_e
  double contact_from_s = 0.0;                                      // contact mode from this time
};

// Throws std::invalid_argument when q is not a planar configuration of the space (planar:
// q1 = q4 = q6 = 0) or the pose is not valid for the space.
StaticPush make_static_push(const DynamicModel& truth, ControlSpace space, const JointVector& q_rad,
                            const Eigen::Vector3d& outward_normal_0,
                            const StaticPushOptions& options = {});

// The planar plane normal of inclination b0: (-sin b0, 0, cos b0).
Eigen::Vector3d planar_plane_normal(double b0_rad) noexcept;

}  // namespace puma
