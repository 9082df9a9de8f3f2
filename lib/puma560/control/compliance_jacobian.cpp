#include "puma560/control/compliance_jacobian.hpp"

#include <Eigen/Geometry>

#include "puma560/kinematics/jacobian.hpp"

namespace puma {

TaskJacobian compliance_jacobian(const KinematicParameters& kp, ControlSpace space,
                                 const Eigen::Matrix3d& R_c0, const JointVector& q) {
  const Matrix6 J = geometric_jacobian(kp, q, JacobianPoint::tool, JacobianFrame::base);
  if (space == ControlSpace::planar) {
    const JointIndices f = free_joints_of(ControlSpace::planar);
    TaskJacobian Jc(3, 3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = J.block<3, 1>(0, f[k]);
      Jc(0, k) = R_c0.row(0).dot(v);
      Jc(1, k) = R_c0.row(2).dot(v);
      Jc(2, k) = J(4, f[k]);  // w_y: d phi
    }
    return Jc;
  }
  TaskJacobian Jc(6, 6);
  Jc.topRows(3) = R_c0 * J.topRows<3>();
  Jc.bottomRows(3) = R_c0 * J.bottomRows<3>();
  return Jc;
}

TaskVector compliance_displacement(ControlSpace space, const Eigen::Matrix3d& R_c0, const Pose& X,
                                   const Pose& Xd) {
  const Eigen::Vector3d dp = Xd.translation() - X.translation();
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(Xd.linear() * X.linear().transpose()));
  const Eigen::Vector3d dth = aa.angle() * aa.axis();
  if (space == ControlSpace::planar) {
    return Eigen::Vector3d(R_c0.row(0).dot(dp), R_c0.row(2).dot(dp), dth.y());
  }
  TaskVector d(6);
  d << R_c0 * dp, R_c0 * dth;
  return d;
}

}  // namespace puma
