// Inverse first- and second-order kinematics of the planar reduced model, Annex D
// (D.17)-(D.19), corrected (proofs/errata_planar.md): the closed-form inverse of J,
// q_dot = J^-1 X_dot, and q_ddot = J^-1 (X_ddot - J_dot q_dot).
#pragma once

#include "puma560/planar/planar_jacobian.hpp"

namespace puma {

// |det J| at or below this [m^2] counts as singular (the elbow singularity (D.19)).
inline constexpr double kPlanarSingularDeterminant_m2 = 1e-12;

struct PlanarJacobianInverse {
  bool singular = false;  // |det J| <= tolerance: J_inv left zero
  double determinant_m2 = 0;
  PlanarMatrix J_inv = PlanarMatrix::Zero();
};

// (D.17), with the sign of entry (3,2) corrected and the tool length included:
// J_E^-1 = J_w^-1 (I - u e3^T), u = l6 (cos phi, -sin phi, 0).
PlanarJacobianInverse planar_jacobian_inverse(
    const PlanarParameters& pp, const PlanarJoints& q_rad,
    double singular_determinant_m2 = kPlanarSingularDeterminant_m2) noexcept;

struct PlanarJointMotion {
  bool singular = false;  // at the elbow singularity: rates left zero
  PlanarJoints qd_rad_s = PlanarJoints::Zero();
  PlanarJoints qdd_rad_s2 = PlanarJoints::Zero();
};

// (D.18) corrected: q_ddot = J^-1 (X_ddot - J_dot(q, q_dot) q_dot), given the joint rates.
PlanarJointMotion planar_joint_acceleration(
    const PlanarParameters& pp, const PlanarJoints& q_rad, const PlanarJoints& qd_rad_s,
    const PlanarTask& Xdd, double singular_determinant_m2 = kPlanarSingularDeterminant_m2) noexcept;

// (D.17) then (D.19) corrected: q_dot = J^-1 X_dot,
// q_ddot = J^-1 (X_ddot - J_dot(q, J^-1 X_dot) J^-1 X_dot): joint motion from task motion only.
PlanarJointMotion planar_joint_motion(
    const PlanarParameters& pp, const PlanarJoints& q_rad, const PlanarTask& Xd,
    const PlanarTask& Xdd, double singular_determinant_m2 = kPlanarSingularDeterminant_m2) noexcept;

}  // namespace puma
