#include "puma560/control/active_stiffness_controller.hpp"

#include <cmath>
#include <stdexcept>

#include "puma560/control/compliance_jacobian.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"

namespace puma {

ActiveStiffnessController::ActiveStiffnessController(
    DynamicModel estimate, std::vector<int> free_joints, ControlSpace space,
    const Eigen::Matrix3d& R_c0, std::shared_ptr<const JointReference> reference,
    Eigen::VectorXd K_c, Eigen::VectorXd K_v)
    : ActiveStiffnessController(std::move(estimate), std::move(free_joints), space, R_c0,
                                std::move(reference), diagonal_gain(K_c), diagonal_gain(K_v)) {}

ActiveStiffnessController::ActiveStiffnessController(
    DynamicModel estimate, std::vector<int> free_joints, ControlSpace space,
    const Eigen::Matrix3d& R_c0, std::shared_ptr<const JointReference> reference,
    Eigen::MatrixXd K_c, Eigen::MatrixXd K_v)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "active stiffness"),
      space_(space),
      R_c0_(R_c0),
      K_c_(std::move(K_c)),
      K_v_(std::move(K_v)) {
  const bool planar = space_ == ControlSpace::planar;
  if (!fits_space(free_joints_, space_)) {
    throw std::invalid_argument("active stiffness: free joints do not fit the space");
  }
  validate_gain_matrix(K_c_, planar ? 3 : 6, false, "active stiffness", "K_c");
  validate_gain_matrix(K_v_, static_cast<Eigen::Index>(free_joints_.size()), false,
                       "active stiffness", "K_v");
  free_ = free_joints_of(space_);
  Kc_ = K_c_;
  Kv_ = K_v_;
}

Eigen::MatrixXd ActiveStiffnessController::joint_stiffness(double t_s) const {
  return joint_stiffness(reference_->sample(t_s));
}

TaskMatrix ActiveStiffnessController::joint_stiffness(const JointReferenceSample& d) const {
  const TaskJacobian J = compliance_jacobian(estimate_.kinematics, space_, R_c0_, d.q_rad);
  return J.transpose() * Kc_ * J;  // Thesis (2.12)
}

JointVector ActiveStiffnessController::torque(const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  const TaskMatrix K_q = joint_stiffness(d);
  const JointVector e_all = d.q_rad - in.q_rad, e_dot_all = d.qd_rad_s - in.qd_rad_s;
  const TaskVector e = e_all(free_), e_dot = e_dot_all(free_);
  const JointVector Q = gravity_torque(estimate_, in.q_rad);
  JointVector out = JointVector::Zero();
  out(free_) = K_q * e + Kv_ * e_dot + Q(free_);  // Thesis (2.13)
  return out;
}

}  // namespace puma
