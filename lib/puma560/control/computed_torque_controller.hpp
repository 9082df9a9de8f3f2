// Joint-space computed torque with a PID secondary loop, (2.21)-(2.22) (§2.3.1.1):
//   Gamma = Gamma^d + K_p (q^d - q) + K_v (q_dot^d - q_dot) + K_I int (q^d - q) dt      (2.21)
//   Gamma^d = A_hat(q^d) q_dd^d + H_hat(q^d, q_dot^d)  [+ J^T F_e^d, zero in free motion] (2.22)
// the model evaluated at the *desired* state (a feed-forward: it can be computed off line),
// gains in torque units (K_p [N m/rad], K_v [N m s/rad], K_I [N m/(rad s)]).
// With an exact model and the robot on the trajectory, the error stays zero; off it, the
// error dynamics are A(q) e_dd + K_v e_d + K_p e + K_I int e = (A(q) - A(q^d)) q_dd^d +
// H(q, q_dot) - H(q^d, q_dot^d), linear only to first order.
//
// For comparison, ModelPoint::actual_state is the feedback form of §2.3.1.4 (2.23)-(2.24)
// with the same PID as the outer law, gains then in acceleration units:
//   Gamma = A_hat(q) (q_dd^d + K_v e_dot + K_p e + K_I int e) + H_hat(q, q_dot)
// which, with an exact model, gives exactly e_dd + K_v e_d + K_p e + K_I int e = 0.
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct JointPidGains {
  Eigen::VectorXd Kp, Kv, Ki;  // diagonals, one per free joint
};

// The same as n x n matrices (gain_matrix.hpp): Kp, Kv symmetric positive definite, Ki
// positive semi-definite.
struct JointPidMatrixGains {
  Eigen::MatrixXd Kp, Kv, Ki;
};

enum class ModelPoint {
  desired_state,  // (2.22): A_hat(q^d), H_hat(q^d, q_dot^d), PID gains in torque units
  actual_state,   // (2.23) with u = q_dd^d + PID: gains in acceleration units
};

class ComputedTorqueController final : public ModelBasedController<JointReference> {
 public:
  // Throws std::invalid_argument: gains of the wrong size, negative or not finite.
  ComputedTorqueController(DynamicModel estimate, std::vector<int> free_joints,
                           std::shared_ptr<const JointReference> reference, JointPidGains gains,
                           ModelPoint model_point = ModelPoint::desired_state);
  // The same with full gain matrices; throws std::invalid_argument as validate_gain_matrix.
  ComputedTorqueController(DynamicModel estimate, std::vector<int> free_joints,
                           std::shared_ptr<const JointReference> reference,
                           JointPidMatrixGains gains,
                           ModelPoint model_point = ModelPoint::desired_state);
  int state_size() const override {
    return static_cast<int>(free_joints_.size());
  }  // int e dt [rad s]
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

 private:
  JointPidMatrixGains gains_;
  TaskMatrix Kp_, Kv_, Ki_;  // gains_ in fixed-capacity storage
  ModelPoint model_point_;
};

// Checks a PID gain set: sizes n, entries finite and >= 0 (Kp, Kv > 0). Throws
// std::invalid_argument naming `who` and the gain.
void validate_joint_pid_gains(const JointPidGains& g, Eigen::Index n, const char* who);

}  // namespace puma
