#include "puma560/control/computed_torque_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "puma560/control/gain_matrix.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

void validate_joint_pid_gains(const JointPidGains& g, Eigen::Index n, const char* who) {
  auto check = [&](const Eigen::VectorXd& v, const char* name, bool strictly) {
    if (v.size() != n) {
      throw std::invalid_argument(std::string(who) + ": " + name + " needs " + std::to_string(n) +
                                  " entries");
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!std::isfinite(v[i]) || v[i] < 0 || (strictly && v[i] == 0)) {
        throw std::invalid_argument(
            std::string(who) + ": " + name + "[" + std::to_string(i) +
            (strictly ? "] must be finite and > 0" : "] must be finite and >= 0"));
      }
    }
  };
  check(g.Kp, "Kp", true);
  check(g.Kv, "Kv", true);
  check(g.Ki, "Ki", false);
}

ComputedTorqueController::ComputedTorqueController(DynamicModel estimate,
                                                   std::vector<int> free_joints,
                                                   std::shared_ptr<const JointReference> reference,
                                                   JointPidGains gains, ModelPoint model_point)
    : ComputedTorqueController(std::move(estimate), free_joints, std::move(reference),
                               JointPidMatrixGains{diagonal_gain(gains.Kp), diagonal_gain(gains.Kv),
                                                   diagonal_gain(gains.Ki)},
                               model_point) {}

ComputedTorqueController::ComputedTorqueController(DynamicModel estimate,
                                                   std::vector<int> free_joints,
                                                   std::shared_ptr<const JointReference> reference,
                                                   JointPidMatrixGains gains,
                                                   ModelPoint model_point)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "computed torque"),
      gains_(std::move(gains)),
      model_point_(model_point) {
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  validate_gain_matrix(gains_.Kp, n, true, "computed torque", "Kp");
  validate_gain_matrix(gains_.Kv, n, true, "computed torque", "Kv");
  validate_gain_matrix(gains_.Ki, n, false, "computed torque", "Ki");
  free_ = joint_indices(free_joints_);
  Kp_ = gains_.Kp;
  Kv_ = gains_.Kv;
  Ki_ = gains_.Ki;
}

JointVector ComputedTorqueController::torque(const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  const JointVector e_all = d.q_rad - in.q_rad, e_dot_all = d.qd_rad_s - in.qd_rad_s;
  const TaskVector e = e_all(free_), e_dot = e_dot_all(free_);
  TaskVector z = TaskVector::Zero(e.size());
  for (Eigen::Index k = 0; k < z.size() && k < static_cast<Eigen::Index>(in.state.size()); ++k)
    z[k] = in.state[static_cast<std::size_t>(k)];
  const TaskVector pid = Kp_ * e + Kv_ * e_dot + Ki_ * z;
  JointVector tau = JointVector::Zero();
  if (model_point_ == ModelPoint::desired_state) {
    tau = inverse_dynamics(estimate_, d.q_rad, d.qd_rad_s, d.qdd_rad_s2);  // Gamma^d, Thesis (2.22)
    tau(free_) += pid;                                                     // Thesis (2.21)
  } else {
    JointVector u = d.qdd_rad_s2;  // Thesis (2.23)-(2.24): u = q_dd^d + PID
    u(free_) += pid;
    for (int j = 0; j < kDof; ++j) {
      if (std::find(free_joints_.begin(), free_joints_.end(), j) == free_joints_.end()) u[j] = 0;
    }
    tau = inverse_dynamics(estimate_, in.q_rad, in.qd_rad_s, u);  // A_hat(q) u + H_hat(q, q_dot)
  }
  JointVector out = JointVector::Zero();
  out(free_) = tau(free_);
  return out;
}

void ComputedTorqueController::state_rate(const ControllerInput& in, std::span<double> rate) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    rate[k] = d.q_rad[j] - in.q_rad[j];
  }
}

}  // namespace puma
