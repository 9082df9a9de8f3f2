#include "puma560/control/adaptive_computed_torque_controller.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

AdaptiveComputedTorqueController::AdaptiveComputedTorqueController(
    DynamicModel initial_estimate, std::vector<int> free_joints,
    std::shared_ptr<const JointReference> reference, AdaptiveComputedTorqueGains gains)
    : ModelBasedController(std::move(initial_estimate), std::move(free_joints),
                           std::move(reference), "adaptive computed torque"),
      gains_(std::move(gains)) {
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  const auto& g = gains_;
  if (g.Kp.size() != n || g.Kv.size() != n || g.Psi.size() != n || !(g.Kp.minCoeff() > 0) ||
      !(g.Kv.minCoeff() > 0) || !(g.Psi.minCoeff() > 0) || !((g.Kv - g.Psi).minCoeff() > 0) ||
      !(g.Gamma_inverse.minCoeff() >= 0) || !g.Gamma_inverse.allFinite()) {
    throw std::invalid_argument(
        "adaptive computed torque: Kp, Kv, Psi need n entries, Kp, Kv > 0, 0 < Psi < Kv, Gamma^-1 "
        ">= 0");
  }
  free_ = joint_indices(free_joints_);
  if (!g.acceleration_sensor && !(g.acceleration_filter_s > 0)) {
    throw std::invalid_argument(
        "adaptive computed torque: the acceleration filter time must be > 0");
  }
}

int AdaptiveComputedTorqueController::state_size() const {
  return kParameterCount + (gains_.acceleration_sensor ? 0 : static_cast<int>(free_joints_.size()));
}

std::vector<double> AdaptiveComputedTorqueController::initial_state() const {
  const ParameterVector chi = parameter_vector(estimate_);
  std::vector<double> s(chi.data(), chi.data() + kParameterCount);
  s.resize(static_cast<std::size_t>(state_size()), 0.0);
  return s;
}

ParameterVector AdaptiveComputedTorqueController::chi_hat(const ControllerInput& in) const {
  if (in.state.size() >= static_cast<std::size_t>(kParameterCount)) {
    return Eigen::Map<const ParameterVector>(in.state.data());
  }
  return parameter_vector(estimate_);
}

JointVector AdaptiveComputedTorqueController::torque(const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  JointVector u = JointVector::Zero();
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    const auto i = static_cast<Eigen::Index>(k);
    u[j] = d.qdd_rad_s2[j] + gains_.Kv[i] * (d.qd_rad_s[j] - in.qd_rad_s[j]) +
           gains_.Kp[i] * (d.q_rad[j] - in.q_rad[j]);
  }
  // Thesis (2.27): A_hat u + H_hat = Y(q, q_dot, u) chi_hat.
  JointVector tau = regressor(estimate_, in.q_rad, in.qd_rad_s, u) * chi_hat(in);
  if (estimate_.options.include_friction) tau += friction_torque(estimate_, in.qd_rad_s);
  JointVector out = JointVector::Zero();
  for (const int j : free_joints_) out[j] = tau[j];
  return out;
}

void AdaptiveComputedTorqueController::state_rate(const ControllerInput& in,
                                                  std::span<double> rate) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  JointVector qdd = JointVector::Zero();
  if (gains_.acceleration_sensor) {
    qdd = gains_.acceleration_sensor(in, torque(in));
  } else {
    for (std::size_t k = 0; k < free_joints_.size(); ++k) {
      const int j = free_joints_[k];
      const double w = in.state.size() == static_cast<std::size_t>(state_size())
                           ? in.state[kParameterCount + k]
                           : 0.0;
      qdd[j] = (in.qd_rad_s[j] - w) / gains_.acceleration_filter_s;
      rate[kParameterCount + k] = qdd[j];  // w_dot = (q_dot - w) / tau
    }
  }
  const ParameterVector chi = chi_hat(in);
  const Matrix6 A_hat_full = joint_space_inertia(with_parameters(estimate_, chi), in.q_rad);
  const TaskMatrix A_hat = A_hat_full(free_, free_);
  const Eigen::LLT<TaskMatrix> llt(A_hat);
  if (llt.info() != Eigen::Success) {
    throw std::domain_error(
        "adaptive computed torque: the estimated inertia is not positive definite");
  }
  const Regressor Y = regressor(estimate_, in.q_rad, in.qd_rad_s, qdd);
  TaskVector E1(n);
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    const auto i = static_cast<Eigen::Index>(k);
    E1[i] = (d.qd_rad_s[j] - in.qd_rad_s[j]) + gains_.Psi[i] * (d.q_rad[j] - in.q_rad[j]);
  }
  // Thesis (2.28): chi_hat_dot = Gamma^-1 (A_hat^-1 Y)^T E_1 = Gamma^-1 Y^T (A_hat^-1 E_1) (A_hat
  // symmetric).
  const TaskVector w = llt.solve(E1);
  const Eigen::Matrix<double, Eigen::Dynamic, kParameterCount, 0, kDof, kParameterCount> Y_f =
      Y(free_, Eigen::all);
  const ParameterVector chi_dot =
      gains_.Gamma_inverse.cwiseProduct(ParameterVector(Y_f.transpose() * w));
  for (int k = 0; k < kParameterCount; ++k) rate[static_cast<std::size_t>(k)] = chi_dot[k];
}

double AdaptiveComputedTorqueController::tracking_lyapunov(const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  double V = 0;
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    const auto i = static_cast<Eigen::Index>(k);
    const double e = d.q_rad[j] - in.q_rad[j], ed = d.qd_rad_s[j] - in.qd_rad_s[j];
    const double kp = gains_.Kp[i], kv = gains_.Kv[i], psi = gains_.Psi[i];
    V += (kp + psi * kv) * e * e + 2 * psi * e * ed + ed * ed;
  }
  return V;
}

}  // namespace puma
