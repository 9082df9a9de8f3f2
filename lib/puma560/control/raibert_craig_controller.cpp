#include "puma560/control/raibert_craig_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

#include "puma560/control/force_loop.hpp"
#include "puma560/control/gain_matrix.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"

namespace puma {

namespace {

// The map of selection_map() in fixed-capacity storage (at most 6 x 6): the step's form.
TaskMatrix selection_map_fixed(const TaskJacobian& J_c, const TaskVector& selection,
                               SelectionInverse inverse, double min_singular_value) {
  const TaskMatrix S = selection.asDiagonal();
  const TaskJacobian B =
      inverse == SelectionInverse::jacobian_inverse ? J_c : TaskJacobian(S * J_c);
  const Eigen::JacobiSVD<TaskJacobian> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const TaskVector& sv = svd.singularValues();
  const Eigen::Index rank = std::lround(selection.cwiseAbs().sum());  // S is 0/1 diagonal
  const Eigen::Index needed = inverse == SelectionInverse::jacobian_inverse ? sv.size() : rank;
  if (needed > 0 && !(sv[needed - 1] > min_singular_value)) {
    throw std::domain_error(std::string("Raibert-Craig controller: ") +
                            (inverse == SelectionInverse::jacobian_inverse ? "J_c" : "S J_c") +
                            " is singular (sigma = " + std::to_string(sv[needed - 1]) + ")");
  }
  TaskMatrix Binv = TaskMatrix::Zero(B.cols(), B.rows());
  for (Eigen::Index k = 0; k < needed; ++k) {
    Binv += svd.matrixV().col(k) * (svd.matrixU().col(k).transpose() / sv[k]);
  }
  // Fig. 2.11: J_c^-1 S.  (2.20): (S J_c)^+ S = (S J_c)^+ (S^2 = S, and (S J_c)^+ = (S J_c)^+ S).
  return Binv * S;
}

}  // namespace

Eigen::MatrixXd selection_map(const Eigen::MatrixXd& J_c, const Eigen::VectorXd& selection,
                              SelectionInverse inverse, double min_singular_value) {
  if (J_c.rows() > 6 || J_c.cols() > 6 || selection.size() != J_c.rows()) {
    throw std::invalid_argument(
        "selection_map: J_c must be at most 6 x 6 with one selection entry per row");
  }
  return selection_map_fixed(J_c, selection, inverse, min_singular_value);
}

RaibertCraigController::RaibertCraigController(DynamicModel estimate, std::vector<int> free_joints,
                                               std::shared_ptr<const TaskReference> reference,
                                               JointPdGains gains, ForceLoopGains force_gains,
                                               SelectionInverse inverse,
                                               RaibertCraigOptions options)
    : RaibertCraigController(
          std::move(estimate), free_joints, std::move(reference),
          JointPdMatrixGains{diagonal_gain(gains.Kp_N_m_rad), diagonal_gain(gains.Kv_N_m_s_rad)},
          force_gains, inverse, options) {}

RaibertCraigController::RaibertCraigController(DynamicModel estimate, std::vector<int> free_joints,
                                               std::shared_ptr<const TaskReference> reference,
                                               JointPdMatrixGains gains, ForceLoopGains force_gains,
                                               SelectionInverse inverse,
                                               RaibertCraigOptions options)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "Raibert-Craig controller"),
      gains_(std::move(gains)),
      force_(force_gains),
      inverse_(inverse),
      options_(options) {
  const bool planar = reference_->space() == ControlSpace::planar;
  if (!fits_space(free_joints_, planar ? ControlSpace::planar : ControlSpace::spatial)) {
    throw std::invalid_argument("Raibert-Craig controller: free joints do not fit the task space");
  }
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  validate_gain_matrix(gains_.Kp_N_m_rad, n, true, "Raibert-Craig controller", "Kp");
  validate_gain_matrix(gains_.Kv_N_m_s_rad, n, true, "Raibert-Craig controller", "Kv");
  free_ = free_joints_of(reference_->space());
  Kp_ = gains_.Kp_N_m_rad;
  Kv_ = gains_.Kv_N_m_s_rad;
}

Eigen::MatrixXd RaibertCraigController::selection_map(const ControllerInput& in) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  const TaskCoordinates c = task_coordinates(
      estimate_.kinematics, free_joints_, reference_->space(), ref, in.q_rad, in.qd_rad_s, false);
  return puma::selection_map(c.P * c.J, c.selection, inverse_, options_.min_singular_value);
}

JointVector RaibertCraigController::torque(const ControllerInput& in) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  const TaskCoordinates c = task_coordinates(estimate_.kinematics, free_, reference_->space(), ref,
                                             in.q_rad, in.qd_rad_s, false);
  const TaskMatrix M =
      selection_map_fixed(c.P * c.J, c.selection, inverse_, options_.min_singular_value);
  const TaskVector dq = M * c.e_c();  // Fig. 2.11 / (2.20): joint-space error
  const TaskVector dq_dot = M * c.e_c_dot();
  JointVector tau = gravity_torque(estimate_, in.q_rad);  // Q of (2.13): gravity compensation
  tau(free_) += Kp_ * dq + Kv_ * dq_dot;
  if (options_.compensate_measured_force) {
    tau(free_) += c.J_0E.transpose() * in.measured_wrench_0E;
  }
  if (c.mode == ControlMode::contact) {
    const TaskVector Jn = normal_jacobian_transpose(c);
    const double integral = in.state.empty() ? 0.0 : in.state[0];
    const TaskVector qd = in.qd_rad_s(free_);
    tau(free_) += Jn * force_loop_command_N(force_, force_.F_desired_N, in.measured_force_N,
                                            Jn.dot(qd), integral);
  }
  JointVector out = JointVector::Zero();
  out(free_) = tau(free_);
  return out;
}

void RaibertCraigController::state_rate(const ControllerInput& in, std::span<double> rate) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  rate[0] = force_integral_rate_N(force_.F_desired_N, ref.mode == ControlMode::contact,
                                  in.in_contact, in.measured_force_N);
}

}  // namespace puma
