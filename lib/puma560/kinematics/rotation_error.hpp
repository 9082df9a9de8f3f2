// Angle between two rotations, accurate near zero (no acos).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace puma {

// The angle (rad, in [0, pi]) of R_a^T R_b.
inline double rotation_angle_between(const Eigen::Matrix3d& R_a,
                                     const Eigen::Matrix3d& R_b) noexcept {
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(v.norm(), R.trace() - 1.0);  // atan2(2 sin, 2 cos)
}

}  // namespace puma
