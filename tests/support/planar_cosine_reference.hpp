// The joint trajectory the adaptive-law tests track: joints 2, 3, 5 of the planar task on
// independent cosines q_i(t) = q0_i + a_i cos(w_i t) (rad, rad/s), incommensurate
// frequencies so the regressor is persistently exciting.
#pragma once

#include <memory>

#include "puma560/control/joint_reference.hpp"

namespace puma::testing {

// q0: the centre of the cosines (the tests start the robot there, an error a from q(0)).
inline JointVector planar_cosine_centre() {
  JointVector q0 = JointVector::Zero();
  q0[1] = -0.8;
  q0[2] = 0.9;
  q0[4] = 0.3;
  return q0;
}

inline std::shared_ptr<CosineJointReference> planar_cosine_reference() {
  const JointVector q0 = planar_cosine_centre();
  JointVector a = JointVector::Zero(), w = JointVector::Zero();
  a[1] = 0.4;
  a[2] = -0.5;
  a[4] = 0.6;
  w[1] = 2.0;
  w[2] = 2.7;
  w[4] = 3.3;
  return std::make_shared<CosineJointReference>(q0, a, w);
}

}  // namespace puma::testing
