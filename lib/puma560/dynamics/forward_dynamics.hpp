// Forward dynamics (1.78): qdd = A^-1 (Gamma - H(q, qd) - J^T F_e), with H of (1.83), by a
// Cholesky factorisation of A; and the mechanical energy used to check integrations.
#pragma once

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

// Throws std::invalid_argument on non-finite input, std::domain_error when A(q) is not
// positive definite (physically impossible parameters).
JointVector forward_dynamics(const DynamicModel& dm, const JointVector& q_rad,
                             const JointVector& qd_rad_s, const JointVector& tau_N_m);
JointVector forward_dynamics(const DynamicModel& dm, const JointVector& q_rad,
                             const JointVector& qd_rad_s, const JointVector& tau_N_m,
                             const ToolWrench& F_e_0E);

struct MechanicalEnergy {
  double kinetic_J = 0;    // 1/2 qd^T A qd (links and, when included, rotors)
  double potential_J = 0;  // sum of m_i g z_COM,i, zero at z = 0
  double total_J() const noexcept { return kinetic_J + potential_J; }
};
MechanicalEnergy mechanical_energy(const DynamicModel& dm, const JointVector& q_rad,
                                   const JointVector& qd_rad_s);

}  // namespace puma
