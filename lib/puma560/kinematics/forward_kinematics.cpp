#include "puma560/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace puma {

Pose dh_link_transform(const KinematicParameters& p, int row, double theta_rad) noexcept {
  // Thesis (1.2), written out.
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double ca = p.cos_alpha_prev[row], sa = p.sin_alpha_prev[row];
  const double a = p.a_prev_m[row], d = p.d_m[row];
  Pose T;
  // clang-format off
  T.matrix() << ct, -st, 0, a,
                st * ca, ct * ca, -sa, -sa * d,
                st * sa, ct * sa, ca, ca * d,
                0, 0, 0, 1;
  // clang-format on
  return T;
}

LinkFrames link_frames(const KinematicParameters& p, const JointVector& q_rad) noexcept {
  LinkFrames f;
  Pose X = Pose::Identity();
  for (int i = 0; i < kDof; ++i) {
    X = X * dh_link_transform(p, i, q_rad[i]);
    f.X_0i[i] = X;
  }
  // (1.9): frame E is frame 6 translated by l6 along z6.
  f.X_0i[kDof] = X * Eigen::Translation3d(0, 0, p.tool_length_m);
  return f;
}

Pose forward_kinematics_dh(const KinematicParameters& p, const JointVector& q_rad) noexcept {
  Pose X = Pose::Identity();
  for (int i = 0; i < kDof; ++i) X = X * dh_link_transform(p, i, q_rad[i]);
  return X * Eigen::Translation3d(0, 0, p.tool_length_m);
}

JointTrigonometry joint_trigonometry(const JointVector& q) noexcept {
  JointTrigonometry t;
  for (int i = 0; i < kDof; ++i) {
    t.c[i] = std::cos(q[i]);
    t.s[i] = std::sin(q[i]);
  }
  t.c23 = std::cos(q[1] + q[2]);
  t.s23 = std::sin(q[1] + q[2]);
  return t;
}

Pose forward_kinematics(const KinematicParameters& p, const JointVector& q) noexcept {
  return forward_kinematics(p, joint_trigonometry(q));
}

Pose forward_kinematics(const KinematicParameters& p, const JointTrigonometry& t) noexcept {
  const double c1 = t.c[0], s1 = t.s[0], c2 = t.c[1], s2 = t.s[1];
  const double c23 = t.c23, s23 = t.s23;
  const double c4 = t.c[3], s4 = t.s[3], c5 = t.c[4], s5 = t.s[4], c6 = t.c[5], s6 = t.s[5];
  const double a2 = p.a2_m, a3 = p.a3_m, d4 = p.d4_m, d23 = p.shoulder_offset_m();
  const double l6 = p.tool_length_m;

  // Entries of 3T6 (1.12) shared by several r_ij.
  const double t11 = c4 * c5 * c6 - s4 * s6;
  const double t12 = -c4 * c5 * s6 - s4 * c6;
  const double t31 = s4 * c5 * c6 + c4 * s6;
  const double t32 = -s4 * c5 * s6 + c4 * c6;

  Pose X;
  auto& m = X.matrix();
  // (1.13) r_ij.
  m(0, 0) = c1 * c23 * t11 - c1 * s23 * s5 * c6 - s1 * t31;
  m(0, 1) = c1 * c23 * t12 + c1 * s23 * s5 * s6 - s1 * t32;
  m(0, 2) = c1 * c23 * c4 * s5 + c1 * s23 * c5 - s1 * s4 * s5;
  m(1, 0) = s1 * c23 * t11 - s1 * s23 * s5 * c6 + c1 * t31;
  m(1, 1) = s1 * c23 * t12 + s1 * s23 * s5 * s6 + c1 * t32;
  m(1, 2) = s1 * c23 * c4 * s5 + s1 * s23 * c5 + c1 * s4 * s5;
  m(2, 0) = -s23 * t11 - c23 * s5 * c6;
  m(2, 1) = -s23 * t12 + c23 * s5 * s6;
  m(2, 2) = -s23 * c4 * s5 + c23 * c5;
  // (1.13) P, with the tool term l6.
  const double reach = a3 + c4 * s5 * l6;  // along x3
  const double up = d4 + c5 * l6;          // along -y3
  m(0, 3) = -s1 * d23 + c1 * c2 * a2 + c1 * c23 * reach + c1 * s23 * up - s1 * s4 * s5 * l6;
  m(1, 3) = c1 * d23 + s1 * c2 * a2 + s1 * c23 * reach + s1 * s23 * up + c1 * s4 * s5 * l6;
  m(2, 3) = -s2 * a2 - s23 * reach + c23 * up;
  m.row(3) << 0, 0, 0, 1;
  return X;
}

Eigen::Vector3d wrist_centre(const KinematicParameters& p, const JointVector& q) noexcept {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  // (1.26) column 4: the wrist centre in frame 1, then rotated by 0R1.
  const double x1 = c23 * p.a3_m + s23 * p.d4_m + c2 * p.a2_m;
  const double z1 = -s23 * p.a3_m + c23 * p.d4_m - p.a2_m * s2;
  const double d23 = p.shoulder_offset_m();
  return {c1 * x1 - s1 * d23, s1 * x1 + c1 * d23, z1};
}

}  // namespace puma
