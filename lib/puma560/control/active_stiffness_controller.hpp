// Active stiffness control (Salisbury), (2.8)-(2.13) (§2.2.3.1.2):
//   F_e,c = K_c dX_c                      (2.8)  K_c diagonal in the compliance frame c
//   Gamma = J^T F,  dX = J dq             (2.9), (2.10)
//   K_q = J^T K_c J                       (2.12)
//   Gamma = K_q (q^d - q) + K_v (q_dot^d - q_dot) + Q      (2.13), Q = g_hat(q)
// J = J_c(q^d) is the compliance-frame Jacobian (compliance_jacobian.hpp) at the desired
// configuration (K_q constant for a held pose, the law linear in q as (2.13) reads).
// K_c [N/m, N m/rad] per compliance coordinate; K_v [N m s/rad] per free joint; or, as
// symmetric positive semi-definite matrices (gain_matrix.hpp), K_c (m x m) in c and K_v (n x n).
// At a static equilibrium with an exact gravity model the tool exerts F_e = J^-T K_q dq,
// i.e. F_e,c = K_c J dq = K_c dX_c to first order in dX: the programmed Cartesian stiffness.
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/gain_matrix.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

class ActiveStiffnessController final : public ModelBasedController<JointReference> {
 public:
  // Throws std::invalid_argument: sizes, non-finite or negative entries, a singular J_c(q^d)
  // is not checked (K_q is then only semi-definite, as (2.12) allows).
  ActiveStiffnessController(DynamicModel estimate, std::vector<int> free_joints, ControlSpace space,
                            const Eigen::Matrix3d& R_c0,
                            std::shared_ptr<const JointReference> reference, Eigen::VectorXd K_c,
                            Eigen::VectorXd K_v_N_m_s_rad);
  // The same with full matrices; throws std::invalid_argument unless K_c is m x m, K_v n x n,
  // both symmetric positive semi-definite.
  ActiveStiffnessController(DynamicModel estimate, std::vector<int> free_joints, ControlSpace space,
                            const Eigen::Matrix3d& R_c0,
                            std::shared_ptr<const JointReference> reference, Eigen::MatrixXd K_c,
                            Eigen::MatrixXd K_v_N_m_s_rad);
  JointVector torque(const ControllerInput& in) const override;
  // K_q of (2.12) at time t (n x n, free joints).
  Eigen::MatrixXd joint_stiffness(double t_s) const;

 private:
  TaskMatrix joint_stiffness(const JointReferenceSample& d) const;  // no heap
  ControlSpace space_;
  Eigen::Matrix3d R_c0_;
  Eigen::MatrixXd K_c_, K_v_;
  TaskMatrix Kc_, Kv_;  // K_c_, K_v_ in fixed-capacity storage
};

}  // namespace puma
