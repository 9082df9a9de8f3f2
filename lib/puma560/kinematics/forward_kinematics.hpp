// Forward kinematics of the PUMA 560, two independent ways:
//  - the product of the modified-DH link transforms (1.2)-(1.10), and
//  - the closed form (1.11)-(1.13) with the tool of (1.9).
// Poses are X_AB: the pose of frame B in frame A (rotation R_AB, position p_AB, metres).
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

using Pose = Eigen::Isometry3d;

// (1.2): T(i-1,i) = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i), for
// row i of the table (0-based `row`).
Pose dh_link_transform(const KinematicParameters& p, int row, double theta_rad) noexcept;

// X_0i for i = 1..6 (index 0..5) and X_0E (index 6), by the DH product (1.10).
struct LinkFrames {
  std::array<Pose, kDof + 1> X_0i;
  const Pose& X_0E() const noexcept { return X_0i[kDof]; }
  const Pose& X_06() const noexcept { return X_0i[kDof - 1]; }
};
LinkFrames link_frames(const KinematicParameters& p, const JointVector& q_rad) noexcept;

// X_0E by the DH product 0T1 1T2 ... 5T6 6TE (1.10).
Pose forward_kinematics_dh(const KinematicParameters& p, const JointVector& q_rad) noexcept;

// X_0E by the closed form (1.11)-(1.13), including the tool term of P (1.13).
Pose forward_kinematics(const KinematicParameters& p, const JointVector& q_rad) noexcept;

// The cosines and sines the closed form needs: c[i], s[i] of theta_{i+1} for the six joints,
// and c23, s23 of theta2 + theta3.
struct JointTrigonometry {
  std::array<double, kDof> c{}, s{};
  double c23 = 1, s23 = 0;
};
JointTrigonometry joint_trigonometry(const JointVector& q_rad) noexcept;

// The same closed form from precomputed cosines and sines (the inverse kinematics has them
// already and so evaluates its residuals without trigonometric calls).
Pose forward_kinematics(const KinematicParameters& p, const JointTrigonometry& t) noexcept;

// p_0W: the wrist centre (origin of frames 4, 5 and 6), closed form from (1.11)-(1.12).
Eigen::Vector3d wrist_centre(const KinematicParameters& p, const JointVector& q_rad) noexcept;

}  // namespace puma
