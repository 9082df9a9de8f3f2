#include "puma560/control/hold_reference.hpp"

#include <cmath>
#include <stdexcept>

namespace puma {

ContactHoldReference::ContactHoldReference(ControlSpace space, const Pose& X_0E,
                                           const Eigen::Matrix3d& R_c0, double contact_from_s)
    : space_(space), R_c0_(R_c0), contact_from_s_(contact_from_s) {
  if ((R_c0 * R_c0.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      R_c0.determinant() < 0) {
    throw std::invalid_argument("ContactHoldReference: R_c0 is not a rotation");
  }
  const ConstantPoseReference check(space, X_0E);  // validates the pose for the space
  sample_ = check.sample(0).desired;
  sample_.phase = TaskPhase::contact;
  sample_.surface_normal_0 = -R_c0.row(2).transpose();
}

ReferenceSample ContactHoldReference::sample(double t_s) const {
  ReferenceSample s;
  s.desired = sample_;
  s.desired.t_s = t_s;
  s.mode = t_s < contact_from_s_ ? ControlMode::free_motion : ControlMode::contact;
  s.R_c0 = R_c0_;
  s.R_c0_dot.setZero();
  return s;
}

}  // namespace puma
