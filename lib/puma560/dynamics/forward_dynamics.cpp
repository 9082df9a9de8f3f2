#include "puma560/dynamics/forward_dynamics.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>

#include "puma560/dynamics/spatial.hpp"

namespace puma {

namespace {
JointVector solve_spd(const Matrix6& A, const JointVector& rhs) {
  const Eigen::LLT<Matrix6> llt(A);
  if (llt.info() != Eigen::Success)
    throw std::domain_error("forward dynamics: A(q) is not positive definite");
  return llt.solve(rhs);
}
}  // namespace

JointVector forward_dynamics(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                             const JointVector& tau) {
  require_finite(tau, "tau");
  // H(q, qd) = RNE(q, qd, 0): Coriolis, centrifugal, gravity and friction (1.83).
  const JointVector H = inverse_dynamics(dm, q, qd, JointVector::Zero());
  return solve_spd(joint_space_inertia(dm, q), tau - H);
}

JointVector forward_dynamics(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                             const JointVector& tau, const ToolWrench& F_e) {
  require_finite(tau, "tau");
  const JointVector H = inverse_dynamics(dm, q, qd, JointVector::Zero(), F_e);  // + J^T F_e
  return solve_spd(joint_space_inertia(dm, q), tau - H);
}

MechanicalEnergy mechanical_energy(const DynamicModel& dm, const JointVector& q,
                                   const JointVector& qd) {
  require_finite(qd, "qd");
  MechanicalEnergy e;
  e.kinetic_J = 0.5 * qd.dot(joint_space_inertia(dm, q) * qd);
  const spatial::ChainState c = spatial::chain_state(dm, q);
  for (int i = 0; i < kDof; ++i) e.potential_J += dm.gravity_m_s2 * c.body[i].h.z();  // m g z_c
  return e;
}

}  // namespace puma
