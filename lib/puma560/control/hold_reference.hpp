// A fixed pose held in contact mode: the reference of a static push (the defining tests of
// the chapter-2 structures: stiffness measured as force / displacement, the Raibert-Craig
// instability, the steady force of the external loop). X^d is constant, the compliance frame
// R_c0 is given (rows x_c, y_c, z_c in frame 0, z_c the inward normal), and the mode is
// free motion before `contact_from_s`, contact from then on.
#pragma once

#include "puma560/control/task_reference.hpp"

namespace puma {

class ContactHoldReference final : public TaskReference {
 public:
  // Throws std::invalid_argument when R_c0 is not a rotation, or (as ConstantPoseReference)
  // when a planar pose is not a rotation about y0 or a spatial one is Euler-singular.
  ContactHoldReference(ControlSpace space, const Pose& X_0E, const Eigen::Matrix3d& R_c0,
                       double contact_from_s = 0.0);
  ControlSpace space() const noexcept override { return space_; }
  ReferenceSample sample(double t_s) const override;

 private:
  ControlSpace space_;
  TaskSample sample_;
  Eigen::Matrix3d R_c0_;
  double contact_from_s_;
};

}  // namespace puma
