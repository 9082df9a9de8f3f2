// The dynamic model of the planar reduced arm (thesis §3.3: joints 2, 3, 5 with joints 1, 4
// and 6 held at zero) in closed form, from a Lagrangian of three rigid segments turning
// about parallel axes (derivation in proofs/errata_planar.md, "Reduced dynamics"):
//   Gamma = A(q) q_ddot + C(q, q_dot) q_dot + g(q) + tau_f(q_dot) + J^T F_e.
// The thesis gives no closed form (Annex D stops at the kinematics; §3.3 takes the
// chapter-1 model with theta1 = theta4 = theta6 = 0): reduced_dynamics.hpp extracts that
// subsystem from the 6-DOF library, and the tests check that both agree.
#pragma once

#include <array>

#include <Eigen/Core>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/planar/planar_parameters.hpp"

namespace puma {

// One rigid segment of the planar chain: segment 1 is link 2, segment 2 links 3 and 4
// (theta4 = 0), segment 3 links 5 and 6 (theta6 = 0). Its axes are those of frame 0 turned
// by RotY(phi_k), phi_1 = theta2, phi_2 = theta2 + theta3, phi_3 = theta2 + theta3 + theta5;
// its origin is the point of the plane on its joint axis. Planar vectors are (x, z).
struct PlanarSegment {
  double mass_kg = 0;
  Eigen::Vector2d first_moment_kg_m = Eigen::Vector2d::Zero();  // sum m c, c the COM
  double inertia_kg_m2 = 0;                                // about the joint axis (parallel to y0)
  Eigen::Vector2d next_joint_m = Eigen::Vector2d::Zero();  // origin of the next segment:
                                                           // (a2, 0), (a3, d4), (0, 0)
};

struct PlanarDynamicParameters {
  PlanarParameters kinematics;
  std::array<PlanarSegment, 3> segments{};
  PlanarJoints rotor_inertia_kg_m2 = PlanarJoints::Zero();  // Jm G^2 of joints 2, 3, 5
  std::array<JointFriction, 3> friction{};                  // joints 2, 3, 5
  double gravity_m_s2 = 9.81;
  DynamicsOptions options;  // rotor inertia and friction switches, as in the 6-DOF model
};

// The segment parameters of the 6-DOF model's links (their out-of-plane offsets and
// products of inertia do not enter the planar dynamics), its rotor inertias, friction,
// gravity and options. Throws std::invalid_argument when a link parameter is not finite.
PlanarDynamicParameters planar_dynamic_parameters(const DynamicModel& dm);

struct PlanarDynamicTerms {
  PlanarMatrix A = PlanarMatrix::Zero();  // inertia [kg m^2] (rotor inertias included per option)
  PlanarMatrix C = PlanarMatrix::Zero();  // Christoffel-consistent Coriolis/centrifugal matrix:
                                          // A_dot - 2 C is skew-symmetric
  PlanarJoints g = PlanarJoints::Zero();  // gravity torque dV/dq [N m]
};

// Closed form of A(q), C(q, q_dot) and g(q). Throws std::invalid_argument on non-finite input.
PlanarDynamicTerms planar_dynamic_terms(const PlanarDynamicParameters& dp,
                                        const PlanarJoints& q_rad, const PlanarJoints& qd_rad_s);

// Friction of joints 2, 3, 5 (1.80), zero when the option is off.
PlanarJoints planar_friction_torque(const PlanarDynamicParameters& dp,
                                    const PlanarJoints& qd_rad_s) noexcept;

// The planar wrench the tool exerts on the environment at E, in frame 0:
// (f_x [N], f_z [N], m_y [N m]); it enters as + J^T F_e (its power is F_e . X_dot).
using PlanarWrench = Eigen::Vector3d;

// Gamma = A q_ddot + C q_dot + g + tau_f + J^T F_e [N m].
// Throws std::invalid_argument on non-finite input.
PlanarJoints planar_inverse_dynamics(const PlanarDynamicParameters& dp, const PlanarJoints& q_rad,
                                     const PlanarJoints& qd_rad_s, const PlanarJoints& qdd_rad_s2,
                                     const PlanarWrench& F_e = PlanarWrench::Zero());

// q_ddot = A^-1 (Gamma - C q_dot - g - tau_f - J^T F_e). Throws std::invalid_argument on
// non-finite input, std::domain_error when A is not positive definite.
PlanarJoints planar_forward_dynamics(const PlanarDynamicParameters& dp, const PlanarJoints& q_rad,
                                     const PlanarJoints& qd_rad_s, const PlanarJoints& tau_N_m,
                                     const PlanarWrench& F_e = PlanarWrench::Zero());

}  // namespace puma
