#include "puma560/planar/reduced_dynamics.hpp"

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

PlanarDynamicTerms reduced_dynamic_terms(const DynamicModel& dm, const PlanarJoints& q,
                                         const PlanarJoints& qd) {
  const JointVector q6 = embed_planar_joints(q), qd6 = embed_planar_joints(qd);
  const Matrix6 A = joint_space_inertia(dm, q6);
  const Matrix6 C = coriolis_matrix(dm, q6, qd6);
  const JointVector g = gravity_torque(dm, q6);
  PlanarDynamicTerms out;
  for (int r = 0; r < 3; ++r) {
    out.g[r] = g[kPlanarJointIndex[r]];
    for (int c = 0; c < 3; ++c) {
      out.A(r, c) = A(kPlanarJointIndex[r], kPlanarJointIndex[c]);
      out.C(r, c) = C(kPlanarJointIndex[r], kPlanarJointIndex[c]);
    }
  }
  return out;
}

Eigen::Vector3d locked_joint_torques(const DynamicModel& dm, const PlanarJoints& q,
                                     const PlanarJoints& qd, const PlanarJoints& qdd) {
  const JointVector tau = inverse_dynamics(dm, embed_planar_joints(q), embed_planar_joints(qd),
                                           embed_planar_joints(qdd));
  return {tau[kLockedJointIndex[0]], tau[kLockedJointIndex[1]], tau[kLockedJointIndex[2]]};
}

}  // namespace puma
