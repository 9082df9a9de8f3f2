#include "tuning.hpp"

#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "puma560/control/compliance_jacobian.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma::analysis {

TuningTarget target_of(double Kp, double Kv) {
  if (!(Kp > 0) || !(Kv > 0)) throw std::invalid_argument("tuning target: K_p, K_v must be > 0");
  const double w = std::sqrt(Kp);
  return {.omega_n_rad_s = w, .zeta = Kv / (2 * w)};
}

TuningTarget thesis_dnl_target() { return target_of(25000, 158); }

TuningPose tuning_pose(const DynamicModel& estimate, const std::vector<int>& free_joints,
                       ControlSpace space, const JointVector& q_c, const Eigen::Matrix3d& R_c0) {
  TuningPose p;
  p.q_rad = q_c;
  p.R_c0 = R_c0;
  p.A_kg_m2 = joint_space_inertia(estimate, q_c)(free_joints, free_joints);
  p.J_c = compliance_jacobian(estimate.kinematics, space, R_c0, q_c);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(p.J_c);
  if (!(svd.singularValues().minCoeff() > 1e-6)) {
    throw std::invalid_argument("tuning pose: J_c is singular at q_c");
  }
  // Lambda_c^-1 = J_c A^-1 J_c^T (Khatib); A is symmetric positive definite.
  const Eigen::MatrixXd Lambda_inv = p.J_c * p.A_kg_m2.llt().solve(p.J_c.transpose());
  p.Lambda_c = Lambda_inv.inverse();
  const Eigen::Index axes = space == ControlSpace::planar ? 2 : 3;
  p.axis_mass_kg.resize(axes);
  for (Eigen::Index i = 0; i < axes; ++i) p.axis_mass_kg[i] = 1.0 / Lambda_inv(i, i);
  return p;
}

DnlGains decoupled_pd_gains(const TuningTarget& t, Eigen::Index m) {
  const double w = t.omega_n_rad_s;
  return {TaskVector::Constant(m, w * w), TaskVector::Constant(m, 2 * t.zeta * w)};
}

JointPdMatrixGains joint_pd_gains(const TuningTarget& t, const Eigen::MatrixXd& A) {
  const double w = t.omega_n_rad_s;
  return {.Kp_N_m_rad = w * w * A, .Kv_N_m_s_rad = 2 * t.zeta * w * A};
}

JointPidMatrixGains joint_pid_gains(const TuningTarget& t, const Eigen::MatrixXd& A) {
  const double w = t.omega_n_rad_s, z = t.zeta;
  return {.Kp = (1 + 2 * z * z) * w * w * A, .Kv = 3 * z * w * A, .Ki = z * w * w * w * A};
}

CartesianPdGains cartesian_pd_gains(const TuningTarget& t, const Eigen::MatrixXd& Lambda_c) {
  const double w = t.omega_n_rad_s;
  // Symmetrised: Lambda_c is symmetric up to the rounding of its inverse.
  const Eigen::MatrixXd L = 0.5 * (Lambda_c + Lambda_c.transpose());
  return {.K = w * w * L, .B = 2 * t.zeta * w * L};
}

PassivityGains passivity_gains(const TuningTarget& t, const Eigen::MatrixXd& A) {
  const double w = t.omega_n_rad_s;
  return {.Lambda_1_s = Eigen::VectorXd::Constant(A.rows(), w), .K_D_N_m_s_rad = w * A};
}

ExternalForceLoopGains external_force_gains(const TuningTarget& t, double k_e, double F_d) {
  if (!(k_e > 0)) throw std::invalid_argument("external force gains: k_e must be > 0");
  const double w = t.omega_n_rad_s, sigma = 2 * t.zeta * w / 3;
  return {.C_p_m_N = 0,
          .C_i_m_N_s = sigma * (w * w - 2 * sigma * sigma) / (w * w * k_e),
          .F_desired_N = F_d};
}

ImpedanceParameters impedance_filter(const TuningTarget& t, const Eigen::VectorXd& m) {
  const double w = t.omega_n_rad_s;
  return {.Lambda_kg = m, .B_N_s_m = 2 * t.zeta * w * m, .K_N_m = w * w * m};
}

std::string rule_statement(const std::string& r) {
  // Each rule and how it sets the gains, as the report states it.
  static constexpr std::pair<std::string_view, std::string_view> kStatements[] = {
      {kRuleThesis, "the gains printed in the thesis (scenario file)"},
      {kRuleDecoupled, "K_p = w^2, K_v = 2 z w (acceleration units)"},
      {kRuleJointPd, "K_p = w^2 A(q_c), K_v = 2 z w A(q_c)"},
      {kRuleJointPid,
       "A(q_c) (s^2 + 2 z w s + w^2)(s + z w): K_p = (1 + 2 z^2) w^2 A, K_v = 3 z w A, "
       "K_I = z w^3 A"},
      {kRuleDecentralised, "joint_pid on a_j = A_jj(q_c), per joint (the structure is diagonal)"},
      {kRuleCartesian, "K = w^2 Lambda_c(q_c), B = 2 z w Lambda_c(q_c) (J_c^T K J_c = w^2 A)"},
      {kRulePassivity, "Lambda = w, K_D = w A(q_c): double pole at -w (zeta 1)"},
      {kRuleExternal,
       "C_p = 0, C_i = s (w^2 - 2 s^2) / (w^2 k_e), s = 2 z w / 3: the cascade's three poles at "
       "Re = -s"},
      {kRuleFilter,
       "per axis of c: Lambda = m_i (effective mass at q_c), B = 2 z w m_i, K = w^2 m_i"},
  };
  for (const auto& [rule, statement] : kStatements)
    if (r == rule) return std::string(statement);
  throw std::invalid_argument("unknown tuning rule '" + r + "'");
}

}  // namespace puma::analysis
