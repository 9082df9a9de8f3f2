// First-order kinematics of the planar reduced model, Annex D: the Jacobian (D.10)-(D.12)
// of X_E = (x_E, z_E, phi) (the tool point; (D.11) is printed for the wrist, l6 = 0), its
// time derivative (D.14)-(D.16) (= the J_dot of (3.37) before the compliance rotation,
// corrected: see proofs/errata_planar.md) and its determinant (D.19).
// Row i of J is row (vx, vz, wy) of the 6-DOF base-frame Jacobian J_0E at
// theta1 = theta4 = theta6 = 0, columns 2, 3, 5.
#pragma once

#include "puma560/planar/planar_parameters.hpp"

namespace puma {

// J(q): X_E_dot = J q_dot, (D.12) plus the tool terms l6 (cos phi, -sin phi, 0) in every
// column.
PlanarMatrix planar_jacobian(const PlanarParameters& pp, const PlanarJoints& q_rad) noexcept;

// J_dot(q, q_dot) = d/dt J along q_dot, (D.16) plus the tool terms.
PlanarMatrix planar_jacobian_derivative(const PlanarParameters& pp, const PlanarJoints& q_rad,
                                        const PlanarJoints& qd_rad_s) noexcept;

// J_dot q_dot: the task acceleration at zero joint acceleration, (D.13).
PlanarTask planar_jdot_qdot(const PlanarParameters& pp, const PlanarJoints& q_rad,
                            const PlanarJoints& qd_rad_s) noexcept;

// (D.19): det J = a2 (d4 c3 - a3 s3), independent of theta2, theta5 and of l6 [m^2].
double planar_jacobian_determinant(const PlanarParameters& pp, const PlanarJoints& q_rad) noexcept;

// The two elbow-singular values of theta3 (D.19): tan(theta3) = d4 / a3, i.e.
// theta3 = atan2(d4, a3) and the opposite direction, atan2(d4, a3) -+ pi, in (-pi, pi]
// (the thesis prints only the arctan).
std::array<double, 2> planar_singular_theta3_rad(const PlanarParameters& pp) noexcept;

}  // namespace puma
