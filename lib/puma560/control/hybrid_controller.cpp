#include "puma560/control/hybrid_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/internal/require.hpp"

namespace puma {

double force_ramp(double x) noexcept {
  if (!(x > 0)) return 0;
  if (x >= 1) return 1;
  return x * x * x * (10 + x * (-15 + 6 * x));
}

namespace {

// `size` gains, each finite and > 0 (checked once, at construction).
template <class V>
void require_positive(const V& v, Eigen::Index size, const std::string& what) {
  if (v.size() != size) {
    throw std::invalid_argument("hybrid controller: " + what + " needs " + std::to_string(size) +
                                " entries, got " + std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i)
    require_finite_positive(v[i], "hybrid controller: " + what + "[" + std::to_string(i) + "]");
}

// The rows of S J_c that S keeps (the position-controlled directions) and the Gram matrix
// inverse G = (B B^T)^-1, so that the pseudo-inverse of the full-row-rank B is B^T G.
struct SelectedRows {
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, 6, 1> rows;  // indices of the kept rows
  TaskJacobian B;                                       // m_s x n
  TaskMatrix G;                                         // m_s x m_s
  double sigma_min = 0;
};

SelectedRows select_rows(const TaskCoordinates& c, double min_sigma) {
  SelectedRows s;
  s.rows.resize(c.m);
  Eigen::Index kept = 0;
  for (int i = 0; i < c.m; ++i) {
    if (c.selection[i] != 0) s.rows[kept++] = i;
  }
  s.rows.conservativeResize(kept);
  const TaskJacobian Jc = c.P * c.J;  // J_c of (3.35)/(3.63)
  s.B = Jc(s.rows, Eigen::all);
  const TaskMatrix BBt = s.B * s.B.transpose();
  const Eigen::SelfAdjointEigenSolver<TaskMatrix> eig(BBt);
  const double lambda_min = eig.eigenvalues().minCoeff();
  s.sigma_min = std::sqrt(std::max(lambda_min, 0.0));
  if (!(s.sigma_min > min_sigma)) {
    throw std::domain_error(
        "hybrid controller: S J_c is singular (sigma_min = " + std::to_string(s.sigma_min) + ")");
  }
  s.G = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
        eig.eigenvectors().transpose();
  return s;
}

// The guarded move of ContactEntry::sensed_touch: after the planned arrival T1 and until
// the touch, the desired point moves on along z_c (into the surface): p^d + s z_c. Its speed
// rises smoothly to v over kGuardedStart_s, s_dot = v smoothstep((t - T1) / kGuardedStart_s)
// (so the position loop follows it without a transient: no jump in the desired velocity),
// then stays at v. Rate s_dot z_c + s z_c_dot, acceleration s_ddot z_c + 2 s_dot z_c_dot (the
// s z_c_ddot term is left out: z_c is constant on the planar task; on the moving 3-D frame it
// is of order s |w|^2, micrometres per s^2).
constexpr double kGuardedStart_s = 0.05;

void add_guarded_move(ReferenceSample& ref, double t_s, double T1_s, double v_m_s) {
  if (!(t_s > T1_s)) return;
  const double T = kGuardedStart_s, x = (t_s - T1_s) / T;
  double s = 0, s_dot = v_m_s, s_ddot = 0;
  if (x < 1) {  // s = v T (2.5 x^4 - 3 x^5 + x^6), the integral of the quintic smoothstep
    s = v_m_s * T * x * x * x * x * (2.5 + x * (-3 + x));
    s_dot = v_m_s * force_ramp(x);
    s_ddot = v_m_s / T * 30 * x * x * (1 - x) * (1 - x);
  } else {
    s = v_m_s * T * (0.5 + (x - 1));
  }
  const Eigen::Vector3d z_c = ref.R_c0.row(2).transpose();
  const Eigen::Vector3d z_c_dot = ref.R_c0_dot.row(2).transpose();
  ref.desired.p_0E_m += s * z_c;
  ref.desired.v_0E_m_s += s_dot * z_c + s * z_c_dot;
  ref.desired.a_0E_m_s2 += s_ddot * z_c + 2 * s_dot * z_c_dot;
}

}  // namespace

HybridController::Phase HybridController::phase(const ControllerInput& in,
                                                const ReferenceSample& ref) const {
  const ContactTransition& ce = options_.contact_entry;
  Phase p;
  if (ce.rule == ContactEntry::clock) {
    p.mode = ref.mode;
    if (p.mode == ControlMode::contact)
      p.since_s = std::max(0.0, in.t_s - reference_->planned_contact_time_s());
    return p;
  }
  const double since = in.state.size() > 1 ? in.state[1] : 0.0;
  const bool window = in.t_s >= reference_->planned_contact_time_s() - ce.touch_window_s;
  if (since > 0 || (in.in_contact && window)) {
    p.mode = ControlMode::contact;
    p.since_s = since;
  }
  return p;
}

double HybridController::desired_force_N(const Phase& p) const noexcept {
  return force_.F_desired_N * transition_weight(p);
}

HybridController::HybridController(DynamicModel estimate, std::vector<int> free_joints,
                                   std::shared_ptr<const TaskReference> reference,
                                   PositionLawGains gains, ForceLoopGains force_gains,
                                   HybridControllerOptions options)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "hybrid controller"),
      gains_(std::move(gains)),
      force_(force_gains),
      options_(options) {
  const ControlSpace space = reference_->space();
  if (!fits_space(free_joints_, space)) {
    throw std::invalid_argument(
        space == ControlSpace::planar
            ? "hybrid controller: the planar task needs free joints 2, 3, 5"
            : "hybrid controller: the spatial task needs all six joints free");
  }
  free_ = free_joints_of(space);
  const int m = task_dimension(space);
  const auto n = static_cast<Eigen::Index>(free_joints_.size());
  if (const auto* d = std::get_if<DnlGains>(&gains_)) {
    require_positive(d->Kp, m, "Kp");
    require_positive(d->Kv, m, "Kv");
  } else {
    const auto& p = std::get<PassiveGains>(gains_);
    require_positive(p.Lambda, m, "Lambda");
    require_positive(p.K_D, n, "K_D");
  }
  require_finite_non_negative(force_.K_f, "hybrid controller: K_f");
  require_finite_non_negative(force_.K_fv, "hybrid controller: K_fv");
  require_finite_non_negative(force_.K_fi, "hybrid controller: K_fi");
  require(std::isfinite(force_.F_desired_N), "hybrid controller: F_desired_N must be finite");
  const ContactTransition& ce = options_.contact_entry;
  require_finite_non_negative(ce.approach_speed_m_s,
                              "hybrid controller: contact_entry.approach_speed_m_s");
  require_finite_non_negative(ce.touch_window_s, "hybrid controller: contact_entry.touch_window_s");
  require_finite_non_negative(ce.force_ramp_s, "hybrid controller: contact_entry.force_ramp_s");
}

double HybridController::transition_weight(const Phase& p) const noexcept {
  if (p.mode != ControlMode::contact) return 0;
  const double T_r = options_.contact_entry.force_ramp_s;
  return T_r > 0 ? force_ramp(p.since_s / T_r) : 1.0;
}

HybridEvaluation HybridController::evaluate(const ControllerInput& in) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  const Phase ph = phase(in, ref);
  HybridEvaluation ev = evaluate_law(in, ref, ph);
  // The transition after the switch: Gamma = (1 - w) Gamma_free + w Gamma_contact, so the
  // normal effort of the position loop is handed over to the force loop while F^d rises
  // (proofs/hybrid_control.md §8.1); w = 1 from the end of the ramp on.
  const double w = transition_weight(ph);
  ev.transition_weight = ph.mode == ControlMode::contact ? w : 0.0;
  if (ph.mode == ControlMode::contact && w < 1) {
    const HybridEvaluation free = evaluate_law(in, ref, Phase{});
    ev.tau_position_N_m = (1 - w) * free.tau_position_N_m + w * ev.tau_position_N_m;
    ev.tau_force_N_m *= w;
    ev.tau_N_m = (1 - w) * free.tau_N_m + w * ev.tau_N_m;
  }
  return ev;
}

HybridEvaluation HybridController::evaluate_law(const ControllerInput& in, ReferenceSample ref,
                                                const Phase& ph) const {
  HybridEvaluation ev;
  ref.mode = ph.mode;
  if (options_.contact_entry.rule == ContactEntry::sensed_touch && ph.mode != ControlMode::contact)
    add_guarded_move(ref, in.t_s, reference_->planned_contact_time_s(),
                     options_.contact_entry.approach_speed_m_s);
  ev.mode = ph.mode;
  ev.time_since_switch_s = ph.since_s;
  ev.force_desired_N = desired_force_N(ph);
  ev.desired = ref.desired;
  const bool passive = is_passive();
  ev.coordinates = task_coordinates(estimate_.kinematics, free_, reference_->space(), ref, in.q_rad,
                                    in.qd_rad_s, /*with_J_dot=*/passive, options_.min_sin_beta);
  const TaskCoordinates& c = ev.coordinates;
  const SelectedRows sel = select_rows(c, options_.min_singular_value);
  ev.sigma_min = sel.sigma_min;
  const TaskVector qd = in.qd_rad_s(free_);
  const TaskVector e_c = c.P * c.e_X;          // X^d - X, control coordinates
  const TaskVector e_c_dot = c.P * c.e_X_dot;  // rotated rate error

  JointVector tau_p = JointVector::Zero();
  if (const auto* dnl = std::get_if<DnlGains>(&gains_)) {
    // (3.19)-(3.20): u = X_dd^d + K_v e_dot + K_p e, all in the control coordinates, and
    // q_dd* = (S J_c)^+ (u - J_c_dot q_dot), J_c_dot q_dot = P J_dot q_dot (3.37).
    const TaskVector u =
        c.P * c.Xd_ddot + dnl->Kv.cwiseProduct(e_c_dot) + dnl->Kp.cwiseProduct(e_c);
    const TaskVector y = (u - c.P * c.J_dot_qdot)(sel.rows);
    if (options_.dnl_inverse == PseudoInverse::euclidean) {
      ev.qdd_command_rad_s2 = sel.B.transpose() * (sel.G * y);
    } else {
      const TaskMatrix A_hat = joint_space_inertia(estimate_, in.q_rad)(free_, free_);
      const TaskMatrix AinvBt = A_hat.ldlt().solve(sel.B.transpose());
      const TaskMatrix BAinvBt = sel.B * AinvBt;
      ev.qdd_command_rad_s2 = AinvBt * BAinvBt.ldlt().solve(y);
    }
    JointVector qdd = JointVector::Zero();
    qdd(free_) = ev.qdd_command_rad_s2;
    tau_p = inverse_dynamics(estimate_, in.q_rad, in.qd_rad_s, qdd);  // A_hat q_dd* + H_hat
  } else {
    const auto& g = std::get<PassiveGains>(gains_);
    // v_x = S (P X_dot^d + Lambda P e); q_dot_r = B^+ v_x with B = S J_c; its exact
    // derivative q_dd_r = B^+ v_x_dot + (d/dt B^+) v_x, with
    // d/dt B^+ = B_dot^T G - B^T G (B_dot B^T + B B_dot^T) G for B^+ = B^T G.
    const TaskVector v_full = c.P * c.Xd_dot + g.Lambda.cwiseProduct(e_c);
    const TaskVector e_c_rate = c.P_dot * c.e_X + c.P * c.e_X_dot;  // d/dt (P e)
    const TaskVector vdot_full =
        c.P_dot * c.Xd_dot + c.P * c.Xd_ddot + g.Lambda.cwiseProduct(e_c_rate);
    const TaskVector v = v_full(sel.rows);
    const TaskVector vdot = vdot_full(sel.rows);
    const TaskJacobian Jc_dot = c.P_dot * c.J + c.P * c.J_dot;
    const TaskJacobian B_dot = Jc_dot(sel.rows, Eigen::all);
    const TaskMatrix Gram_dot = B_dot * sel.B.transpose() + sel.B * B_dot.transpose();
    const TaskVector Gv = sel.G * v;
    ev.qd_reference_rad_s = sel.B.transpose() * Gv;
    ev.qdd_reference_rad_s2 = sel.B.transpose() * (sel.G * vdot) + B_dot.transpose() * Gv -
                              sel.B.transpose() * (sel.G * (Gram_dot * Gv));
    ev.r_rad_s = qd - ev.qd_reference_rad_s;  // (3.42)

    JointVector qd_r = JointVector::Zero(), qdd_r = JointVector::Zero();
    qd_r(free_) = ev.qd_reference_rad_s;
    qdd_r(free_) = ev.qdd_reference_rad_s2;
    const Matrix6 A_hat = joint_space_inertia(estimate_, in.q_rad);
    const Matrix6 C_hat = coriolis_matrix(estimate_, in.q_rad, in.qd_rad_s);
    tau_p = A_hat * qdd_r + C_hat * qd_r + gravity_torque(estimate_, in.q_rad);
    if (estimate_.options.include_friction) tau_p += friction_torque(estimate_, in.qd_rad_s);
    JointVector damping = JointVector::Zero();
    if (options_.passive_damping == PassiveDamping::joint) {
      damping(free_) = g.K_D.cwiseProduct(ev.r_rad_s);
    } else {  // (3.53): K_D [S J_c]^+ (S J_c q_dot - v_x) = K_D B^+ B r, B^+ = B^T G
      const TaskVector Br = sel.B * ev.r_rad_s;
      damping(free_) = g.K_D.cwiseProduct(sel.B.transpose() * (sel.G * Br));
    }
    tau_p -= damping;
  }
  if (options_.compensate_measured_force) {
    tau_p(free_) += c.J_0E.transpose() * in.measured_wrench_0E;  // + J^T F_e (3.18)
  }
  ev.tau_position_N_m = tau_p(free_);

  // (3.28) along z_c: the bracket times the z_c row of J_c.
  ev.tau_force_N_m = TaskVector::Zero(c.n);
  ev.force_integrating = c.mode == ControlMode::contact && in.in_contact;
  if (c.mode == ControlMode::contact) {
    const TaskVector Jn = normal_jacobian_transpose(c);  // n_in^T J_v
    const double integral = in.state.empty() ? 0.0 : in.state[0];
    ev.force_command_N =
        force_loop_command_N(force_, ev.force_desired_N, in.measured_force_N, Jn.dot(qd), integral);
    ev.tau_force_N_m = Jn * ev.force_command_N;
  }
  ev.tau_N_m.setZero();
  ev.tau_N_m(free_) = ev.tau_position_N_m + ev.tau_force_N_m;  // (3.29)
  return ev;
}

JointVector HybridController::torque(const ControllerInput& in) const {
  return evaluate(in).tau_N_m;
}

void HybridController::state_rate(const ControllerInput& in, std::span<double> rate) const {
  // The sensed-touch phase is a function of the input alone: no reference sample needed.
  const bool clock = options_.contact_entry.rule == ContactEntry::clock;
  const Phase ph = phase(in, clock ? reference_->sample(in.t_s) : ReferenceSample{});
  rate[0] = force_integral_rate_N(desired_force_N(ph), ph.mode == ControlMode::contact,
                                  in.in_contact, in.measured_force_N);
  if (rate.size() > 1) rate[1] = ph.mode == ControlMode::contact ? 1.0 : 0.0;  // since the touch
}

}  // namespace puma
