#include "puma560/control/adaptive_slotine_li_controller.hpp"

#include "puma560/control/gain_matrix.hpp"

#include <stdexcept>

namespace puma {

Regressor slotine_li_regressor(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                               const JointVector& qd_r, const JointVector& qdd_r) {
  const JointVector zero = JointVector::Zero();
  return regressor(dm, q, zero, qdd_r) +
         0.25 * (regressor(dm, q, qd + qd_r, zero) - regressor(dm, q, qd - qd_r, zero));
}

SlotineLiAdaptiveController::SlotineLiAdaptiveController(
    DynamicModel initial_estimate, std::vector<int> free_joints,
    std::shared_ptr<const JointReference> reference, SlotineLiAdaptiveGains gains)
    : ModelBasedController(std::move(initial_estimate), std::move(free_joints),
                           std::move(reference), "adaptive Slotine-Li"),
      gains_(std::move(gains)) {
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  if (gains_.Lambda_1_s.size() != n || !(gains_.Lambda_1_s.minCoeff() > 0) ||
      !(gains_.Gamma_inverse.minCoeff() >= 0)) {
    throw std::invalid_argument(
        "adaptive Slotine-Li: Lambda needs n entries > 0, Gamma^-1 entries >= 0");
  }
  validate_gain_matrix(gains_.K_D_N_m_s_rad, n, true, "adaptive Slotine-Li", "K_D");
  free_ = joint_indices(free_joints_);
  K_D_ = gains_.K_D_N_m_s_rad;
}

std::vector<double> SlotineLiAdaptiveController::initial_state() const {
  const ParameterVector chi = parameter_vector(estimate_);
  return std::vector<double>(chi.data(), chi.data() + kParameterCount);
}

SlotineLiAdaptiveController::Terms SlotineLiAdaptiveController::terms(
    const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  JointVector qd_r = JointVector::Zero(), qdd_r = JointVector::Zero(), r = JointVector::Zero();
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    const auto i = static_cast<Eigen::Index>(k);
    qd_r[j] = d.qd_rad_s[j] + gains_.Lambda_1_s[i] * (d.q_rad[j] - in.q_rad[j]);
    qdd_r[j] = d.qdd_rad_s2[j] + gains_.Lambda_1_s[i] * (d.qd_rad_s[j] - in.qd_rad_s[j]);
    r[j] = in.qd_rad_s[j] - qd_r[j];
  }
  return {slotine_li_regressor(estimate_, in.q_rad, in.qd_rad_s, qd_r, qdd_r), r};
}

JointVector SlotineLiAdaptiveController::sliding_variable(const ControllerInput& in) const {
  return terms(in).r;
}

JointVector SlotineLiAdaptiveController::torque(const ControllerInput& in) const {
  const Terms t = terms(in);
  const ParameterVector chi_hat =
      in.state.size() == static_cast<std::size_t>(kParameterCount)
          ? ParameterVector(Eigen::Map<const ParameterVector>(in.state.data()))
          : parameter_vector(estimate_);
  const JointVector tau_full = t.Y_r * chi_hat;  // Thesis (2.29)-(2.30), the model part
  JointVector out = JointVector::Zero();
  // Fixed-capacity operands: an expression led by x(free_) would be evaluated into a VectorXd.
  const TaskVector r = t.r(free_), model = tau_full(free_);
  out(free_) = model - K_D_ * r;
  return out;
}

void SlotineLiAdaptiveController::state_rate(const ControllerInput& in,
                                             std::span<double> rate) const {
  const Terms t = terms(in);  // r is zero on locked joints, so their rows do not adapt
  const ParameterVector chi_dot = -gains_.Gamma_inverse.cwiseProduct(t.Y_r.transpose() * t.r);
  for (int k = 0; k < kParameterCount; ++k) rate[static_cast<std::size_t>(k)] = chi_dot[k];
}

}  // namespace puma
