#include "puma560/dynamics/joint_space_inertia.hpp"

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/spatial.hpp"

namespace puma {

Matrix6 joint_space_inertia(const DynamicModel& dm, const JointVector& q) {
  require_finite(q, "q");
  const spatial::ChainState c = spatial::chain_state(dm, q);
  Matrix6 A;
  for (int l = 0; l < kDof; ++l) {
    // A_jl = S_j . (I^c_l S_l) for j <= l: joint l moves links l..6 as one composite body.
    const spatial::Force F = c.composite[l] * c.S[l];
    for (int j = 0; j <= l; ++j) A(j, l) = A(l, j) = spatial::dot(c.S[j], F);
  }
  if (dm.options.include_rotor_inertia) A.diagonal() += dm.rotor_inertia_kg_m2;
  return A;
}

}  // namespace puma
