// Adaptive passive control of Slotine and Li, (2.29)-(2.30) (§2.3.1.6.2), in joint space:
//   e = q^d - q,  q_dot_r = q_dot^d + Lambda e,  q_dd_r = q_dd^d + Lambda e_dot,  r = q_dot -
//   q_dot_r Gamma = A(q, chi_hat) q_dd_r + C(q, q_dot, chi_hat) q_dot_r + g(q, chi_hat) - K_D r
//         = Y_r(q, q_dot, q_dot_r, q_dd_r) chi_hat - K_D r                      (2.29)-(2.30)
//   chi_hat_dot = -Gamma_a^-1 Y_r^T r                                          (update law)
// ((2.30)'s "+ K_v e_dot_r" with e_r = q_r - q is -K_D r.) chi are the 66 standard parameters
// of lib/puma560/dynamics/regressor; Y_r is built from the Newton-Euler regressor with the
// Christoffel C by polarisation (C(q, v) w is the symmetric bilinear form of the Coriolis /
// centrifugal vector b(q, v) = C(q, v) v):
//   Y_r = Y(q, 0, q_dd_r) + 1/4 [Y(q, q_dot + q_dot_r, 0) - Y(q, q_dot - q_dot_r, 0)]
// With an exact regressor (plant = Y chi, no friction), V = 1/2 r^T A r + 1/2 chi~^T Gamma_a chi~
// has V_dot = -r^T K_D r <= 0 (proofs/adaptive_control.md).
// State: chi_hat (66), initialised from the estimate model.
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/regressor.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct SlotineLiAdaptiveGains {
  Eigen::VectorXd Lambda_1_s;     // per free joint
  Eigen::MatrixXd K_D_N_m_s_rad;  // n x n, symmetric positive definite (diagonal: per joint)
  ParameterVector Gamma_inverse = ParameterVector::Constant(1.0);  // diagonal of Gamma_a^-1
};

// Y_r of the header, all six joints (rows of locked joints included).
Regressor slotine_li_regressor(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                               const JointVector& qd_r, const JointVector& qdd_r);

class SlotineLiAdaptiveController final : public ModelBasedController<JointReference> {
 public:
  SlotineLiAdaptiveController(DynamicModel initial_estimate, std::vector<int> free_joints,
                              std::shared_ptr<const JointReference> reference,
                              SlotineLiAdaptiveGains gains);
  int state_size() const override { return kParameterCount; }
  std::vector<double> initial_state() const override;
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

  // r = q_dot - q_dot_r (free joints; zero elsewhere) at the input's state.
  JointVector sliding_variable(const ControllerInput& in) const;

 private:
  struct Terms {
    Regressor Y_r;
    JointVector r;
  };
  Terms terms(const ControllerInput& in) const;
  SlotineLiAdaptiveGains gains_;
  TaskMatrix K_D_;  // gains_.K_D_N_m_s_rad in fixed-capacity storage
};

}  // namespace puma
