// Adaptive nonlinear decoupling (adaptive computed torque of Craig, Hsu and Sastry 1987),
// (2.27)-(2.28) (§2.3.1.6.1), in joint space on the free joints q:
//   e = q^d - q,  u = q_dd^d + K_v e_dot + K_p e
//   Gamma = A(q, chi_hat) u + H(q, q_dot, chi_hat) [+ F_hat(q_dot)] = Y(q, q_dot, u) chi_hat [+
//   F_hat]   (2.27) chi_hat_dot = Gamma_a^-1 Phi^T E_1,  Phi = A_hat^-1 Y(q, q_dot, q_dd),  E_1 =
//   e_dot + Psi e     (2.28)
// (F_hat: the estimate's friction when its option is on; not adapted.) With the exact
// regressor plant (A q_dd + H = Y(q, q_dot, q_dd) chi) the error obeys
//   e_dd + K_v e_dot + K_p e = Phi chi~,   chi~ = chi - chi_hat,
// and with 0 < Psi_j < K_v,j, per joint P_j = [[K_p + Psi K_v, Psi], [Psi, 1]] (> 0), so that
// B^T P x = E_1 and A_c^T P + P A_c = -diag(2 Psi K_p, 2 (K_v - Psi)):
//   V = sum_j x_j^T P_j x_j + chi~^T Gamma_a chi~,   V_dot = -sum_j (2 Psi K_p e^2 + 2 (K_v - Psi)
//   e_dot^2) <= 0
// (proofs/adaptive_control.md §2). Gains are in acceleration units (K_p [1/s^2], K_v, Psi [1/s]).
//
// The update law needs the joint accelerations q_dd, which the controller input does not
// carry. Two sources:
//  - `acceleration_sensor` (a function of the input and of the torque being applied; the
//    torque does not depend on q_dd, so there is no algebraic loop): an ideal accelerometer,
//    used by the test of the Lyapunov property with the simulator's own plant;
//  - otherwise the estimate q_dd ~ (q_dot - w) / tau of a first-order filter
//    w_dot = (q_dot - w) / tau (state), i.e. q_dot through s / (tau s + 1): the realistic
//    form of the comparison; V is then non-increasing only up to the filter's lag.
// State: chi_hat (66), then w (n, filter form only; w(0) = 0: the robot starts at rest).
// A_hat(chi_hat) must stay positive definite: std::domain_error otherwise (the simulator
// reports the run as failed).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/dynamics/regressor.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct AdaptiveComputedTorqueGains {
  Eigen::VectorXd Kp, Kv, Psi;                                     // per free joint
  ParameterVector Gamma_inverse = ParameterVector::Constant(1.0);  // diagonal of Gamma_a^-1
  double acceleration_filter_s = 0.005;  // tau of the q_dd estimate (no sensor)
  // q_dd of all six joints given the input and the torque applied; empty: the filter.
  std::function<JointVector(const ControllerInput&, const JointVector& tau)> acceleration_sensor;
};

class AdaptiveComputedTorqueController final : public ModelBasedController<JointReference> {
 public:
  // Throws std::invalid_argument: gains of the wrong size, Kp, Kv <= 0, Psi not in (0, Kv),
  // Gamma^-1 < 0, tau <= 0 without a sensor, no reference.
  AdaptiveComputedTorqueController(DynamicModel initial_estimate, std::vector<int> free_joints,
                                   std::shared_ptr<const JointReference> reference,
                                   AdaptiveComputedTorqueGains gains);
  int state_size() const override;
  std::vector<double> initial_state() const override;
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

  // sum_j x_j^T P_j x_j of the header at the input's state (the tracking part of V).
  double tracking_lyapunov(const ControllerInput& in) const;

 private:
  ParameterVector chi_hat(const ControllerInput& in) const;
  AdaptiveComputedTorqueGains gains_;
};

}  // namespace puma
