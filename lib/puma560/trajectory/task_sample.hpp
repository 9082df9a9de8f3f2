// One sample of a desired task trajectory: X, X_dot, X_ddot of the tool frame E in the base
// frame 0. Position p_0E [m] with its velocity and acceleration; orientation R_0E with the
// angular velocity w_0E and angular acceleration (both in frame 0, rad/s, rad/s^2); and,
// where the representation is regular, the Z-Y-Z Euler angles of (1.15) with their first
// and second time derivatives (the X of the analytic Jacobian (1.67)).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/types.hpp"

namespace puma {

enum class TaskPhase : std::uint8_t {
  free_motion,  // phase 1: no contact intended
  contact,      // phase 2: on the surface (dwell and sliding)
};

struct TaskSample {
  double t_s = 0;
  TaskPhase phase = TaskPhase::free_motion;
  Eigen::Vector3d p_0E_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_0E_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_0E_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_0E = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w_0E_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d wd_0E_rad_s2 = Eigen::Vector3d::Zero();
  // Outward unit normal of the environment surface at the (intended) contact point, frame 0.
  Eigen::Vector3d surface_normal_0 = Eigen::Vector3d::Zero();

  // Z-Y-Z Euler angles (1.15) of R_0E in the library's canonical range (beta in (0, pi),
  // alpha and gamma in (-pi, pi]) and their derivatives, from
  // w = E_zyz e_dot (1.63) and w_dot = E_zyz e_ddot + E_zyz_dot e_dot.
  // Left zero when !euler_defined (sin beta <= the threshold of fill_euler_zyz).
  bool euler_defined = false;
  EulerZyz euler;
  Eigen::Vector3d euler_rate_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_acceleration_rad_s2 = Eigen::Vector3d::Zero();

  Pose X_0E() const;
  Vector6 twist_0E() const;       // (v, w), the row order of the Jacobians
  Vector6 twist_rate_0E() const;  // (a, w_dot)
};

// sin(beta) at or below this leaves the Euler angles undefined in a sample.
inline constexpr double kTrajectoryEulerMinSinBeta = 1e-6;

// Fills the Euler fields of `s` from R_0E, w_0E and wd_0E.
void fill_euler_zyz(TaskSample& s, double min_sin_beta = kTrajectoryEulerMinSinBeta) noexcept;

}  // namespace puma
