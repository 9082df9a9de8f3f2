// The parallel hybrid scheme of Raibert and Craig with a joint-space position law (Fig. 2.11,
// "somme de couples articulaires"), in the two forms chapter 2 compares:
//   jacobian_inverse  dq = J_c^-1 S dX                (Fig. 2.11, Raibert-Craig 1981)
//   pseudo_inverse    dq = (S J_c)^+ S dX             ((2.18)-(2.20), Fisher-Mujtaba 1992)
// with dX = e_c = P (X^d - X) the error in the control coordinates (position rows in the
// compliance frame, orientation in the base frame: task_coordinates.hpp), and the joint PD
// "L.C.P.A." plus gravity compensation on it:
//   Gamma_p = K_p dq + K_v dq_dot + g_hat(q) [+ J^T F_e],  dq_dot = M S e_c_dot
// Gamma_F = J_n^T b, the PID force loop (3.28) (force_loop.hpp), Gamma = Gamma_p + Gamma_F.
// K_p [N m/rad], K_v [N m s/rad] are joint-space gains: diagonal (one per free joint, the
// printed "L.C.P.A.") or full symmetric positive definite matrices (gain_matrix.hpp).
//
// Why the two differ (proofs/chapter2_structures.md §1): with the J^-1 form the position
// stiffness K_p J_c^-1 S J_c is not symmetric (J_c^-1 S J_c is an oblique projector), a
// circulatory force field that can destabilise the arm in non-singular configurations
// (An & Hollerbach 1987); with (S J_c)^+ S J_c the orthogonal projector, K_p = k I gives a
// symmetric positive semi-definite stiffness, and the minimum-norm form is stable.
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/force_loop.hpp"
#include "puma560/control/free_joints.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

enum class SelectionInverse {
  jacobian_inverse,  // J_c^-1 S  (Fig. 2.11)
  pseudo_inverse,    // (S J_c)^+ (2.20)
};

struct JointPdGains {
  Eigen::VectorXd Kp_N_m_rad;    // diagonal, per free joint
  Eigen::VectorXd Kv_N_m_s_rad;  // diagonal, per free joint
};

// The same gains as n x n matrices (symmetric positive definite).
struct JointPdMatrixGains {
  Eigen::MatrixXd Kp_N_m_rad;
  Eigen::MatrixXd Kv_N_m_s_rad;
};

struct RaibertCraigOptions {
  bool compensate_measured_force = true;  // + J^T F_e with the measured wrench
  double min_singular_value = 1e-6;       // of J_c (J^-1 form) or S J_c
  double initial_force_integral_N_s = 0;  // the integrator's initial state
};

class RaibertCraigController final : public ModelBasedController<TaskReference> {
 public:
  // Throws std::invalid_argument: gains of the wrong size or not finite and > 0, free
  // joints that do not fit the reference's space, no reference.
  RaibertCraigController(DynamicModel estimate, std::vector<int> free_joints,
                         std::shared_ptr<const TaskReference> reference, JointPdGains gains,
                         ForceLoopGains force_gains, SelectionInverse inverse,
                         RaibertCraigOptions options = {});
  // The same with full gain matrices; throws as above (gains not n x n, not symmetric
  // positive definite).
  RaibertCraigController(DynamicModel estimate, std::vector<int> free_joints,
                         std::shared_ptr<const TaskReference> reference, JointPdMatrixGains gains,
                         ForceLoopGains force_gains, SelectionInverse inverse,
                         RaibertCraigOptions options = {});

  int state_size() const override { return 1; }  // int (F^d - F) dt [N s]
  std::vector<double> initial_state() const override {
    return {options_.initial_force_integral_N_s};
  }
  // Throws std::domain_error where J_c (or S J_c) is singular.
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

  // The joint-space map M of the selected error: J_c^-1 S (n x m) or (S J_c)^+ S (n x m),
  // at the state of `in` (tests, the eigenvalue explanation).
  Eigen::MatrixXd selection_map(const ControllerInput& in) const;

  SelectionInverse inverse() const noexcept { return inverse_; }

 private:
  JointPdMatrixGains gains_;
  TaskMatrix Kp_, Kv_;  // gains_ in fixed-capacity storage
  ForceLoopGains force_;
  SelectionInverse inverse_;
  RaibertCraigOptions options_;
};

// The map M from the control coordinates to joint space for a given J_c (m x n, square for
// the J^-1 form) and selection diagonal S: J_c^-1 S or (S J_c)^+ S. Throws std::domain_error
// when the matrix to invert has a singular value <= min_singular_value.
Eigen::MatrixXd selection_map(const Eigen::MatrixXd& J_c, const Eigen::VectorXd& selection,
                              SelectionInverse inverse, double min_singular_value = 1e-9);

}  // namespace puma
