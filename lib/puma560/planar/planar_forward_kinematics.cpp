#include "puma560/planar/planar_forward_kinematics.hpp"

#include <cmath>

namespace puma {

Eigen::Vector2d planar_wrist_centre(const PlanarParameters& pp, const PlanarJoints& q) noexcept {
  const double c2 = std::cos(q[0]), s2 = std::sin(q[0]);
  const double c23 = std::cos(q[0] + q[1]), s23 = std::sin(q[0] + q[1]);
  // Thesis (D.2).
  return {pp.a2_m * c2 + pp.a3_m * c23 + pp.d4_m * s23,
          -pp.a2_m * s2 - pp.a3_m * s23 + pp.d4_m * c23};
}

PlanarTask planar_forward_kinematics(const PlanarParameters& pp, const PlanarJoints& q) noexcept {
  const Eigen::Vector2d w = planar_wrist_centre(pp, q);
  const double phi = q[0] + q[1] + q[2];  // (D.3)
  // Tool offset l6 z6 with z6 = (s235, 0, c235), the third column of (D.1).
  return {w.x() + pp.tool_length_m * std::sin(phi), w.y() + pp.tool_length_m * std::cos(phi), phi};
}

Pose planar_task_pose_0E(const PlanarParameters& pp, const PlanarTask& X) noexcept {
  const double c = std::cos(X[2]), s = std::sin(X[2]);
  Pose T = Pose::Identity();
  // Thesis (D.1): the rotation block is RotY(theta2 + theta3 + theta5).
  T.linear() << c, 0, s, 0, 1, 0, -s, 0, c;
  T.translation() << X[0], pp.plane_y_m, X[1];
  return T;
}

Pose planar_pose_0E(const PlanarParameters& pp, const PlanarJoints& q) noexcept {
  return planar_task_pose_0E(pp, planar_forward_kinematics(pp, q));
}

}  // namespace puma
