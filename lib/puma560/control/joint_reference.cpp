#include "puma560/control/joint_reference.hpp"

#include <cmath>

namespace puma {

CosineJointReference::CosineJointReference(const JointVector& q0_rad,
                                           const JointVector& amplitude_rad,
                                           const JointVector& omega_rad_s)
    : q0_(q0_rad), amplitude_(amplitude_rad), omega_(omega_rad_s) {}

JointReferenceSample CosineJointReference::sample(double t) const {
  JointReferenceSample s;
  for (int j = 0; j < kDof; ++j) {
    const double c = std::cos(omega_[j] * t), sn = std::sin(omega_[j] * t);
    s.q_rad[j] = q0_[j] + amplitude_[j] * (1 - c);
    s.qd_rad_s[j] = amplitude_[j] * omega_[j] * sn;
    s.qdd_rad_s2[j] = amplitude_[j] * omega_[j] * omega_[j] * c;
  }
  return s;
}

}  // namespace puma
