// The planar reduced model of the PUMA 560 (thesis §3.3, Annex D): joints 2, 3 and 5 move,
// joints 1, 4 and 6 are held at zero. With theta1 = theta4 = theta6 = 0 the three moving
// axes are all parallel to y0, so the arm and the tool point E move in the vertical plane
// y0 = d2 + d3 (the x0-z0 plane shifted by the shoulder offset).
//
// Task coordinates (the library's decision, see proofs/errata_planar.md):
//   X = (x_E, z_E, phi): the position of E in that plane (frame-0 x and z, metres) and
//   phi = theta2 + theta3 + theta5 (rad), the angle of (D.3): R_0E = RotY(phi), so the
//   angular velocity of the tool is phi_dot y0 and the tool axis is
//   z_E = (sin phi, 0, cos phi). (The thesis' chapter-3 "beta" is the polar angle of z_E in
//   the (x0, z0) plane, pi/2 - phi; lib/puma560/trajectory converts.)
// Joint vectors are q = (theta2, theta3, theta5) in rad.
#pragma once

#include <array>

#include <Eigen/Core>

#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

using PlanarJoints = Eigen::Vector3d;  // (theta2, theta3, theta5) [rad] or their rates
using PlanarTask = Eigen::Vector3d;    // (x_E [m], z_E [m], phi [rad]) or their rates
using PlanarMatrix = Eigen::Matrix3d;

// 0-based indices of the planar joints 2, 3, 5 in a 6-joint vector, and of the locked
// joints 1, 4, 6.
inline constexpr std::array<int, 3> kPlanarJointIndex = {1, 2, 4};
inline constexpr std::array<int, 3> kLockedJointIndex = {0, 3, 5};

struct PlanarParameters {
  double a2_m = 0, a3_m = 0, d4_m = 0;                          // Table 1.1
  double tool_length_m = 0;                                     // l6 of (1.9)
  double plane_y_m = 0;                                         // d2 + d3: the y0 of the arm plane
  PlanarJoints lower_limit_rad = PlanarJoints::Constant(-1e9);  // joints 2, 3, 5
  PlanarJoints upper_limit_rad = PlanarJoints::Constant(1e9);
};

// From the 6-DOF kinematic parameters (lengths, tool length and the limits of joints 2,
// 3, 5).
PlanarParameters planar_parameters(const KinematicParameters& p) noexcept;

// (theta1..theta6) = (0, theta2, theta3, 0, theta5, 0).
JointVector embed_planar_joints(const PlanarJoints& q) noexcept;
// (theta2, theta3, theta5) of a 6-joint vector.
PlanarJoints planar_joints_of(const JointVector& q) noexcept;

}  // namespace puma
