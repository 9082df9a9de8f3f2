#include "puma560/dynamics/operational_space.hpp"

#include <Eigen/Cholesky>

#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma {

OperationalSpace operational_space(const DynamicModel& dm, const JointVector& q_rad,
                                   double singular_sigma_tolerance) {
  OperationalSpace out;
  const Matrix6 J =
      geometric_jacobian(dm.kinematics, q_rad, JacobianPoint::tool, JacobianFrame::base);
  out.sigma_min = singular_value_measures(J).sigma_min;
  if (out.sigma_min < singular_sigma_tolerance) {
    out.singular = true;
    return out;
  }
  const Eigen::LLT<Matrix6> A(joint_space_inertia(dm, q_rad));
  const Matrix6 Ainv_Jt = A.solve(J.transpose());
  out.Lambda = (J * Ainv_Jt).ldlt().solve(Matrix6::Identity());
  out.Lambda = 0.5 * (out.Lambda + out.Lambda.transpose());
  out.J_bar = Ainv_Jt * out.Lambda;
  return out;
}

}  // namespace puma
