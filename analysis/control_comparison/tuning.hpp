// The tuning rule of control_comparison: every chapter-2 structure gets the gains with which
// its position loop, linearised at rest at the contact pose q_c of the task (the planned
// contact, where the force task starts), has the closed-loop dynamics of the thesis'
// nonlinear-decoupling loop  e_dd + K_v e_dot + K_p e = 0,  K_p = 25000, K_v = 158 (Ch. 3):
//   omega_n = sqrt(K_p) = 158.1 rad/s,  zeta = K_v / (2 omega_n) = 0.4997,
// in every mode. The inertia the loop sees sets the gains: 1 for the model-based laws
// (acceleration units), the joint-space inertia A_hat(q_c) for joint-space laws, the
// operational-space inertia Lambda_c(q_c) for Cartesian ones. Force loops keep the thesis'
// K_f, K_fv, K_fi; the external loop's integral and the Fig. 2.9 filter follow from the same
// omega_n, zeta. One function per structure family below; the derivation of each (the
// characteristic polynomial) is proofs/chapter2_structures.md §6, checked against the
// eigenvalues of the linearised closed loop by tests/analysis/control_comparison/test_tuning.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/external_hybrid_controller.hpp"
#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/impedance_controller.hpp"
#include "puma560/control/raibert_craig_controller.hpp"
#include "puma560/dynamics/dynamic_model.hpp"

namespace puma::analysis {

struct TuningTarget {
  double omega_n_rad_s = 0;
  double zeta = 0;
};

// omega_n = sqrt(K_p), zeta = K_v / (2 sqrt(K_p)) of a decoupled loop s^2 + K_v s + K_p.
// Throws std::invalid_argument unless K_p, K_v > 0.
TuningTarget target_of(double Kp_1_s2, double Kv_1_s);
// The thesis' DNL gains: K_p = 25000 1/s^2, K_v = 158 1/s.
TuningTarget thesis_dnl_target();

// The inertias at the tuning pose, free joints only (n of them), for the compliance frame
// R_c0 (m = 3 planar, 6 spatial coordinates, compliance_jacobian.hpp).
struct TuningPose {
  JointVector q_rad = JointVector::Zero();  // q_c
  Eigen::Matrix3d R_c0 = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd A_kg_m2;   // n x n: A_hat(q_c)
  Eigen::MatrixXd J_c;       // m x n: compliance Jacobian at q_c
  Eigen::MatrixXd Lambda_c;  // m x m: (J_c A^-1 J_c^T)^-1, operational-space inertia in c
  // Effective mass along each translational axis of c: 1 / (e_i^T Lambda_c^-1 e_i) [kg]
  // (2 planar: x_c, z_c; 3 spatial); the last one is the normal z_c.
  Eigen::VectorXd axis_mass_kg;
  double normal_mass_kg() const { return axis_mass_kg[axis_mass_kg.size() - 1]; }
};

// Throws std::invalid_argument when J_c(q_c) is singular (sigma_min < 1e-6).
TuningPose tuning_pose(const DynamicModel& estimate, const std::vector<int>& free_joints,
                       ControlSpace space, const JointVector& q_c_rad, const Eigen::Matrix3d& R_c0);

// Model-based decoupling (inner loops of Fig. 2.9 and Fig. 2.15, adaptive computed torque,
// the thesis' DNL): error dynamics s^2 + K_v s + K_p per coordinate, so
// K_p = omega_n^2, K_v = 2 zeta omega_n [1/s^2, 1/s], m coordinates.
DnlGains decoupled_pd_gains(const TuningTarget& t, Eigen::Index m);

// Joint PD on the plant (Raibert-Craig, Fig. 2.11 / (2.20); the damping of active
// stiffness): A s^2 + K_v s + K_p = A (s^2 + 2 zeta omega_n s + omega_n^2) with
// K_p = omega_n^2 A, K_v = 2 zeta omega_n A [N m/rad, N m s/rad].
JointPdMatrixGains joint_pd_gains(const TuningTarget& t, const Eigen::MatrixXd& A);

// Joint PID (computed torque (2.21)-(2.22); decentralised PID (2.25) with A = diag(a_j)):
// A s^3 + K_v s^2 + K_p s + K_I = A (s^2 + 2 zeta omega_n s + omega_n^2)(s + zeta omega_n),
// the integral pole on the pair's real part (every pole decays at zeta omega_n):
// K_p = (1 + 2 zeta^2) omega_n^2 A, K_v = 3 zeta omega_n A, K_I = zeta omega_n^3 A.
JointPidMatrixGains joint_pid_gains(const TuningTarget& t, const Eigen::MatrixXd& A);

// Cartesian PD in the compliance frame (impedance Fig. 2.8 K, B; active stiffness K_c
// (2.8)): K = omega_n^2 Lambda_c, B = 2 zeta omega_n Lambda_c. With J_c square,
// J_c^T Lambda_c J_c = A: the joint-space loop of joint_pd_gains.
struct CartesianPdGains {
  Eigen::MatrixXd K, B;  // m x m [N/m, N m/rad; N s/m, N m s/rad]
};
CartesianPdGains cartesian_pd_gains(const TuningTarget& t, const Eigen::MatrixXd& Lambda_c);

// Passivity-based (adaptive Slotine-Li (2.29)-(2.30)): the loop is (s + Lambda)(A s + K_D)
// per mode, real poles only; Lambda = omega_n I and K_D = omega_n A put both at -omega_n:
// the target's omega_n and stiffness Lambda K_D = omega_n^2 A, zeta = 1 (the nearest the
// structure reaches).
struct PassivityGains {
  Eigen::VectorXd Lambda_1_s;     // n
  Eigen::MatrixXd K_D_N_m_s_rad;  // n x n
};
PassivityGains passivity_gains(const TuningTarget& t, const Eigen::MatrixXd& A);

// External hybrid (Fig. 2.15) integral compliance, C_p = 0: with the decoupled inner loop and
// the nominal spring k_e, the normal loop is s^3 + 2 zeta omega_n s^2 + omega_n^2 s +
// omega_n^2 k_e C_i; the C_i that maximises its decay rate puts the three roots on one
// vertical, Re s = -sigma, sigma = 2 zeta omega_n / 3:
// C_i = sigma (omega_n^2 - 2 sigma^2) / (omega_n^2 k_e)  [m/(N s)].
ExternalForceLoopGains external_force_gains(const TuningTarget& t, double k_e_N_m,
                                            double F_desired_N);

// Fig. 2.9 filter Lambda d_dd + B d_dot + K d = F_c, per translational axis of c: the
// robot's own effective mass along the axis (TuningPose::axis_mass_kg) with the target's
// omega_n, zeta: K = omega_n^2 m_i, B = 2 zeta omega_n m_i (the impedance Fig. 2.8 programs
// along that axis).
ImpedanceParameters impedance_filter(const TuningTarget& t, const Eigen::VectorXd& axis_mass_kg);

// One line each, for the JSON/Markdown: which rule produced a structure's gains.
inline constexpr const char* kRuleThesis = "thesis";  // the scenario file's printed gains
inline constexpr const char* kRuleDecoupled = "decoupled_pd";
inline constexpr const char* kRuleJointPd = "joint_pd";
inline constexpr const char* kRuleJointPid = "joint_pid";
inline constexpr const char* kRuleDecentralised = "decentralised_pid";
inline constexpr const char* kRuleCartesian = "cartesian_pd";
inline constexpr const char* kRulePassivity = "passivity";
inline constexpr const char* kRuleExternal = "external_force";
inline constexpr const char* kRuleFilter = "impedance_filter";
// The statement of a rule id above (the formulas of this header). Throws
// std::invalid_argument for an unknown id.
std::string rule_statement(const std::string& rule);

}  // namespace puma::analysis
