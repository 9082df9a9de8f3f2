// Impedance control (Hogan), (2.14)-(2.16) (§2.2.3.1.3): the robot behaves as
//   F(s) = Z(s) dX(s),  Z(s) = Lambda s^2 + B s + K                       (2.14), (2.15)
// with dX the displacement of E from its nominal pose X^d, in the compliance frame c
// (compliance_jacobian.hpp), F the force the tool exerts on the environment, in c.
//
// Without force measurement (Fig. 2.8): the force follows from the position through (2.14):
//   Gamma = J_c^T (K dX_c + B dX_c_dot) + g_hat(q)
// (stiffness and damping programmed; the inertia is the robot's own, as no force is measured).
//
// With force measurement (Fig. 2.9): the measured force is turned into a position correction
// through 1/Z(s) (2.16), on the position coordinates of c:
//   Lambda d_dd + B d_d + K d = F_c,   X_ref = X^d - R_c0^T d   (d: yield, away from the push)
// and X_ref is tracked by the nonlinear-decoupling position loop of (3.19)-(3.20) with S = I
// (Gamma = A_hat J_c^-1 (X_dd_ref + K_v e_dot + K_p e - J_c_dot q_dot) + H_hat + J^T F_e).
// With a perfect inner loop the tool's displacement is d: the programmed Z(s).
// Lambda [kg], B [N s/m], K [N/m] per position coordinate of c (2 planar, 3 spatial);
// the orientation is held by the inner loop (no rotational impedance).
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

// A vector on the position axes of c: 2 entries (planar: x_c, z_c) or 3 (spatial).
using CompliancePositionVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

struct ImpedanceParameters {
  Eigen::VectorXd Lambda_kg, B_N_s_m, K_N_m;  // per position coordinate of c
};

// Fig. 2.8. K_c, B_c per compliance coordinate (3 planar, 6 spatial: translations then
// rotations), or as symmetric positive semi-definite m x m matrices in c (gain_matrix.hpp);
// the nominal pose from the reference (its compliance frame at time t).
class ImpedanceController final : public ModelBasedController<TaskReference> {
 public:
  ImpedanceController(DynamicModel estimate, std::vector<int> free_joints,
                      std::shared_ptr<const TaskReference> reference, Eigen::VectorXd K_c,
                      Eigen::VectorXd B_c);
  // Throws std::invalid_argument unless K_c, B_c are m x m symmetric positive semi-definite.
  ImpedanceController(DynamicModel estimate, std::vector<int> free_joints,
                      std::shared_ptr<const TaskReference> reference, Eigen::MatrixXd K_c,
                      Eigen::MatrixXd B_c);
  JointVector torque(const ControllerInput& in) const override;

 private:
  Eigen::MatrixXd K_c_, B_c_;
  TaskMatrix K_, B_;  // K_c_, B_c_ in fixed-capacity storage
};

// Fig. 2.9. State: (d, d_dot) per position coordinate of c.
class AdmittanceImpedanceController final : public ModelBasedController<TaskReference> {
 public:
  AdmittanceImpedanceController(DynamicModel estimate, std::vector<int> free_joints,
                                std::shared_ptr<const TaskReference> reference,
                                ImpedanceParameters Z, DnlGains inner);
  int state_size() const override { return 2 * static_cast<int>(Z_.K_N_m.size()); }
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

 private:
  ReferenceSample corrected_reference(const ControllerInput& in,
                                      CompliancePositionVector* d_dd) const;
  ImpedanceParameters Z_;
  DnlGains inner_;
};

// The measured force the tool exerts, in the position axes of c (2 planar: x_c, z_c;
// 3 spatial), from the sensor's wrench.
CompliancePositionVector compliance_force(ControlSpace space, const Eigen::Matrix3d& R_c0,
                                          const ToolWrench& F_e_0E);

// The nonlinear-decoupling position loop with S = I, (3.19)-(3.20) in free-motion form, on
// a reference sample: Gamma = A_hat J_c^-1 (u - J_c_dot q_dot) + H_hat + J^T F_e. Shared by
// the Fig. 2.9 impedance and the external hybrid loop (Fig. 2.15).
// free_joints: those of the space (free_joints_of(space)).
JointVector decoupled_position_torque(const DynamicModel& estimate, const JointIndices& free_joints,
                                      ControlSpace space, const ReferenceSample& ref,
                                      const DnlGains& gains, const ControllerInput& in);

}  // namespace puma
