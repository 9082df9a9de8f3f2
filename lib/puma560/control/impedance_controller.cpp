#include "puma560/control/impedance_controller.hpp"

#include <stdexcept>

#include "puma560/control/compliance_jacobian.hpp"
#include "puma560/control/gain_matrix.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma {

namespace {
// The reference is there (ModelBasedController checked it); the free joints must be its space's.
void check_space(const std::shared_ptr<const TaskReference>& r, const std::vector<int>& f,
                 const char* who) {
  if (!fits_space(f, r->space())) {
    throw std::invalid_argument(std::string(who) + ": free joints do not fit the task space");
  }
}
}  // namespace

CompliancePositionVector compliance_force(ControlSpace space, const Eigen::Matrix3d& R_c0,
                                          const ToolWrench& F) {
  const Eigen::Vector3d f_c = R_c0 * F.head<3>();
  if (space == ControlSpace::planar) return Eigen::Vector2d(f_c.x(), f_c.z());
  return f_c;
}

JointVector decoupled_position_torque(const DynamicModel& est, const JointIndices& free_joints,
                                      ControlSpace space, const ReferenceSample& ref,
                                      const DnlGains& g, const ControllerInput& in) {
  ReferenceSample r = ref;
  r.mode = ControlMode::free_motion;  // S = I
  const TaskCoordinates c =
      task_coordinates(est.kinematics, free_joints, space, r, in.q_rad, in.qd_rad_s, false);
  // Thesis (3.19)-(3.20) with S = I: q_dd* = J_c^-1 (u - J_c_dot q_dot).
  const TaskVector u =
      c.P * c.Xd_ddot + g.Kv.cwiseProduct(c.e_c_dot()) + g.Kp.cwiseProduct(c.e_c());
  const TaskJacobian Jc = c.P * c.J;
  const TaskVector rhs = u - c.P * c.J_dot_qdot;
  const TaskVector qdd_star = Jc.partialPivLu().solve(rhs);
  JointVector qdd = JointVector::Zero();
  qdd(free_joints) = qdd_star;
  JointVector tau = inverse_dynamics(est, in.q_rad, in.qd_rad_s, qdd);
  tau(free_joints) += c.J_0E.transpose() * in.measured_wrench_0E;
  JointVector out = JointVector::Zero();
  out(free_joints) = tau(free_joints);
  return out;
}

ImpedanceController::ImpedanceController(DynamicModel estimate, std::vector<int> free_joints,
                                         std::shared_ptr<const TaskReference> reference,
                                         Eigen::VectorXd K_c, Eigen::VectorXd B_c)
    : ImpedanceController(std::move(estimate), std::move(free_joints), std::move(reference),
                          diagonal_gain(K_c), diagonal_gain(B_c)) {}

ImpedanceController::ImpedanceController(DynamicModel estimate, std::vector<int> free_joints,
                                         std::shared_ptr<const TaskReference> reference,
                                         Eigen::MatrixXd K_c, Eigen::MatrixXd B_c)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "impedance"),
      K_c_(std::move(K_c)),
      B_c_(std::move(B_c)) {
  check_space(reference_, free_joints_, "impedance");
  const Eigen::Index m = task_dimension(reference_->space());
  validate_gain_matrix(K_c_, m, false, "impedance", "K");
  validate_gain_matrix(B_c_, m, false, "impedance", "B");
  free_ = free_joints_of(reference_->space());
  K_ = K_c_;
  B_ = B_c_;
}

JointVector ImpedanceController::torque(const ControllerInput& in) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  const ControlSpace space = reference_->space();
  const TaskJacobian Jc = compliance_jacobian(estimate_.kinematics, space, ref.R_c0, in.q_rad);
  const TaskVector dX = compliance_displacement(
      space, ref.R_c0, forward_kinematics(estimate_.kinematics, in.q_rad), ref.desired.X_0E());
  const TaskVector qd = in.qd_rad_s(free_);
  TaskVector dX_dot = -Jc * qd;
  const Vector6 tw = ref.desired.twist_0E();
  if (space == ControlSpace::planar) {
    dX_dot += Eigen::Vector3d(ref.R_c0.row(0).dot(tw.head<3>()), ref.R_c0.row(2).dot(tw.head<3>()),
                              tw[4]);
  } else {
    dX_dot.head(3) += ref.R_c0 * tw.head<3>();
    dX_dot.tail(3) += ref.R_c0 * tw.tail<3>();
  }
  // Fig. 2.8 with (2.14): the force to exert is K dX + B dX_dot, through J_c^T (2.9).
  const TaskVector F = K_ * dX + B_ * dX_dot;
  JointVector out = JointVector::Zero();
  const JointVector g = gravity_torque(estimate_, in.q_rad);
  out(free_) = Jc.transpose() * F + g(free_);
  return out;
}

AdmittanceImpedanceController::AdmittanceImpedanceController(
    DynamicModel estimate, std::vector<int> free_joints,
    std::shared_ptr<const TaskReference> reference, ImpedanceParameters Z, DnlGains inner)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "impedance (force measured)"),
      Z_(std::move(Z)),
      inner_(std::move(inner)) {
  check_space(reference_, free_joints_, "impedance (force measured)");
  free_ = free_joints_of(reference_->space());
  const Eigen::Index mp = reference_->space() == ControlSpace::planar ? 2 : 3;
  for (const Eigen::VectorXd* v : {&Z_.Lambda_kg, &Z_.B_N_s_m, &Z_.K_N_m}) {
    if (v->size() != mp || !v->allFinite() || v->minCoeff() < 0) {
      throw std::invalid_argument(
          "impedance (force measured): Lambda, B, K need one finite entry >= 0 per position axis "
          "of c");
    }
  }
  if (Z_.Lambda_kg.minCoeff() <= 0)
    throw std::invalid_argument("impedance (force measured): Lambda must be > 0");
}

ReferenceSample AdmittanceImpedanceController::corrected_reference(
    const ControllerInput& in, CompliancePositionVector* d_dd_out) const {
  ReferenceSample ref = reference_->sample(in.t_s);
  const ControlSpace space = reference_->space();
  const Eigen::Index mp = Z_.K_N_m.size();
  CompliancePositionVector d = CompliancePositionVector::Zero(mp),
                           d_d = CompliancePositionVector::Zero(mp);
  for (Eigen::Index k = 0; k < mp && 2 * k + 1 < static_cast<Eigen::Index>(in.state.size()); ++k) {
    d[k] = in.state[static_cast<std::size_t>(k)];
    d_d[k] = in.state[static_cast<std::size_t>(mp + k)];
  }
  const CompliancePositionVector F = compliance_force(space, ref.R_c0, in.measured_wrench_0E);
  // Thesis (2.16): X(s) = F(s) / Z(s), i.e. Lambda d_dd + B d_d + K d = F.
  const CompliancePositionVector d_dd =
      (F - Z_.B_N_s_m.cwiseProduct(d_d) - Z_.K_N_m.cwiseProduct(d)).cwiseQuotient(Z_.Lambda_kg);
  auto to_base = [&](const CompliancePositionVector& v) -> Eigen::Vector3d {
    const Eigen::Vector3d v_c =
        space == ControlSpace::planar ? Eigen::Vector3d(v[0], 0, v[1]) : Eigen::Vector3d(v);
    return ref.R_c0.transpose() * v_c;
  };
  ref.desired.p_0E_m -= to_base(d);
  ref.desired.v_0E_m_s -= to_base(d_d);
  ref.desired.a_0E_m_s2 -= to_base(d_dd);
  if (d_dd_out) *d_dd_out = d_dd;
  return ref;
}

JointVector AdmittanceImpedanceController::torque(const ControllerInput& in) const {
  return decoupled_position_torque(estimate_, free_, reference_->space(),
                                   corrected_reference(in, nullptr), inner_, in);
}

void AdmittanceImpedanceController::state_rate(const ControllerInput& in,
                                               std::span<double> rate) const {
  CompliancePositionVector d_dd;
  corrected_reference(in, &d_dd);
  const Eigen::Index mp = Z_.K_N_m.size();
  for (Eigen::Index k = 0; k < mp; ++k) {
    rate[static_cast<std::size_t>(k)] = in.state[static_cast<std::size_t>(mp + k)];
    rate[static_cast<std::size_t>(mp + k)] = d_dd[k];
  }
}

}  // namespace puma
