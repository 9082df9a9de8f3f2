// Simulation cross-check of a worst case against a rigorous bound along the run (cross_check.hpp).
#include "cross_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/sim/plant.hpp"
#include "states.hpp"

namespace puma::worst_case {
namespace {

// h(t) of 1 / (s^2 + Kv s + Kp) in closed form.
double impulse_response(double Kp, double Kv, double t) {
  const double sigma = 0.5 * Kv, d = Kp - sigma * sigma;
  if (d > 0) {
    const double w = std::sqrt(d);
    return std::exp(-sigma * t) * std::sin(w * t) / w;
  }
  if (d == 0) return t * std::exp(-sigma * t);
  const double g = std::sqrt(-d);
  return (std::exp(-(sigma - g) * t) - std::exp(-(sigma + g) * t)) / (2 * g);
}

}  // namespace

double second_order_impulse_l1(double Kp, double Kv) {
  const double sigma = 0.5 * Kv, wd2 = Kp - sigma * sigma;
  if (wd2 <= 0) return 1.0 / Kp;  // h >= 0: its integral, 1 / Kp
  // Sum of the geometric series of the half-period lobes.
  const double q = std::exp(-sigma * M_PI / std::sqrt(wd2));
  return (1 + q) / ((1 - q) * Kp);
}

double second_order_impulse_moment(double Kp, double Kv) {
  const double sigma = 0.5 * Kv, d = Kp - sigma * sigma;
  const double slowest = d >= 0 ? sigma : sigma - std::sqrt(-d);
  const double fastest = d >= 0 ? std::sqrt(Kp) : sigma + std::sqrt(-d);
  const double t_end = 60.0 / slowest, dt = 2e-3 / fastest;
  const auto n = static_cast<long>(std::ceil(t_end / dt));
  double sum = 0;  // midpoint rule
  for (long k = 0; k < n; ++k) {
    const double t = (static_cast<double>(k) + 0.5) * dt;
    sum += t * std::abs(impulse_response(Kp, Kv, t));
  }
  return sum * dt;
}

void second_order_homogeneous_peaks(double Kp, double Kv, double& from_position,
                                    double& from_rate) {
  // e_hom = e(0) (h_dot + Kv h) + e_d(0) h.
  const double sigma = 0.5 * Kv, d = Kp - sigma * sigma;
  if (d > 0) {  // e^{-sigma t}(cos wt + sigma/w sin wt), e^{-sigma t} sin(wt)/w
    const double w = std::sqrt(d);
    from_position = std::sqrt(1 + sigma * sigma / d);
    from_rate = 1.0 / w;
  } else if (d == 0) {  // (1 + sigma t) e^{-sigma t} <= 1, t e^{-sigma t} <= 1/(e sigma)
    from_position = 1.0;
    from_rate = 1.0 / (std::exp(1.0) * sigma);
  } else {  // (b e^{-at} - a e^{-bt}) / (b - a) decreases from 1; h <= 1 / (b - a)
    from_position = 1.0;
    from_rate = 1.0 / (2 * std::sqrt(-d));
  }
}

namespace {

TaskVector to_task(const std::vector<double>& v) {
  return TaskVector(
      Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

// The scenario's hybrid law (its gains, its force loop) on the perturbed model `estimate`.
HybridController worst_case_controller(const Experiment& e, const DynamicModel& estimate,
                                       const std::vector<int>& fj, bool passive) {
  const ControllerGains& g = e.scenario.controller.gains;
  PositionLawGains law;
  if (passive) {
    law = PassiveGains{
        to_task(g.Lambda),
        Eigen::Map<const Eigen::VectorXd>(g.K_D.data(), static_cast<Eigen::Index>(g.K_D.size()))};
  } else {
    law = DnlGains{to_task(g.Kp), to_task(g.Kv)};
  }
  HybridControllerOptions co;
  co.dnl_inverse = e.scenario.controller.pseudo_inverse;
  return HybridController(estimate, fj, e.reference, law,
                          ForceLoopGains{g.K_f, g.K_fv, g.K_fi, g.F_desired_N}, co);
}

// The rigorous bound on each task row's error along the run: the homogeneous response to the
// initial error |e(0)|, |e_d(0)| plus the residual's (sup f) contribution, and on the position
// rows of a turning compliance frame the frame-rate term (sup_f_pos: DNL, sup_u_pos: passive).
void add_rigorous_bounds(CrossCheck& out, const ControllerGains& g, bool passive,
                         ControlSpace space, const std::vector<int>& position_rows,
                         const std::vector<double>& e0, const std::vector<double>& ed0,
                         double sup_f_pos, double sup_u_pos, bool completed) {
  const std::size_t mz = e0.size();
  // The gains must be equal on the rotating block for the base-frame argument.
  const std::vector<double>& gain = passive ? g.Lambda : g.Kp;
  const bool rotating = out.frame_rate_max > 0;
  if (rotating)
    for (int i : position_rows) {
      if (gain[static_cast<std::size_t>(i)] != gain[static_cast<std::size_t>(position_rows[0])])
        out.rigorous = false;
      if (!passive &&
          g.Kv[static_cast<std::size_t>(i)] != g.Kv[static_cast<std::size_t>(position_rows[0])])
        out.rigorous = false;
    }
  double e0_pos = 0, ed0_pos = 0;
  for (int i : position_rows) {
    e0_pos = std::hypot(e0_pos, e0[static_cast<std::size_t>(i)]);
    ed0_pos = std::hypot(ed0_pos, ed0[static_cast<std::size_t>(i)]);
  }
  out.rigorous_bound.assign(mz, 0.0);
  out.ratio_to_bound.assign(mz, 0.0);
  out.within_rigorous_bound = completed && out.rigorous && out.comparison_holds;
  for (std::size_t i = 0; i < mz; ++i) {
    const bool rot_row = rotating && !is_orientation(space, static_cast<int>(i));
    const double a0 = rot_row ? e0_pos : e0[i], a1 = rot_row ? ed0_pos : ed0[i];
    double bound = 0, c0 = 0;
    if (passive) {
      const double L = g.Lambda[i];
      c0 = a0;  // e^{-Lambda t} |e(0)|
      bound = c0 + out.sup_residual_actual[i] / L +
              (rot_row ? out.frame_rate_max * sup_u_pos / (L * L) : 0.0);
    } else {
      double p0 = 0, p1 = 0;
      second_order_homogeneous_peaks(g.Kp[i], g.Kv[i], p0, p1);
      c0 = p0 * a0 + p1 * a1;
      bound =
          c0 + second_order_impulse_l1(g.Kp[i], g.Kv[i]) * out.sup_residual_actual[i] +
          (rot_row ? out.frame_rate_max * second_order_impulse_moment(g.Kp[i], g.Kv[i]) * sup_f_pos
                   : 0.0);
    }
    out.initial_term = std::max(out.initial_term, c0);
    out.rigorous_bound[i] = bound;
    out.ratio_to_bound[i] = bound > 0 ? out.max_abs_error[i] / bound : 0.0;
    if (out.max_abs_error[i] > bound * (1 + kBoundMargin)) out.within_rigorous_bound = false;
  }
}

// The prediction from the desired trajectory (free_samples up to end_time_s), with this delta.
void add_prediction_from_desired(CrossCheck& out, const ResidualSetup& setup,
                                 const Eigen::VectorXd& delta,
                                 const std::vector<ArmState>& free_samples, double end_time_s,
                                 const ControllerGains& g, bool passive) {
  const std::size_t mz = out.max_abs_error.size();
  const auto m = static_cast<Eigen::Index>(mz);
  out.sup_residual_desired.assign(mz, 0.0);
  for (const ArmState& s : free_samples) {
    if (s.t_s > end_time_s + 1e-12) continue;
    const Eigen::VectorXd f = ResidualAtState(setup, s).residual(delta);
    for (Eigen::Index i = 0; i < m; ++i)
      out.sup_residual_desired[static_cast<std::size_t>(i)] =
          std::max(out.sup_residual_desired[static_cast<std::size_t>(i)], std::abs(f(i)));
  }
  out.predicted_from_desired.assign(mz, 0.0);
  out.actual_over_desired.assign(mz, 0.0);
  for (std::size_t i = 0; i < mz; ++i) {
    const double factor = passive ? 1.0 / g.Lambda[i] : second_order_impulse_l1(g.Kp[i], g.Kv[i]);
    out.predicted_from_desired[i] = factor * out.sup_residual_desired[i];
    const double actual = passive ? out.sup_quasi_static_actual[i] : out.sup_residual_actual[i];
    out.actual_over_desired[i] =
        out.sup_residual_desired[i] > 0 ? actual / out.sup_residual_desired[i] : 0.0;
  }
}

}  // namespace

CrossCheck simulate_worst_case(const Experiment& e, const ResidualSetup& setup,
                               const ParameterVector& delta_full,
                               const std::vector<ArmState>& free_samples, int direction,
                               double end_time_s, const CrossCheckOptions& options) {
  CrossCheck out;
  out.direction = direction;
  DynamicModel estimate = perturbed_model(e.truth, delta_full);
  estimate.options.include_friction = e.scenario.controller.friction_compensation;
  const ControllerGains& g = e.scenario.controller.gains;
  const bool passive = setup.law == PositionLaw::passive;
  const ControlSpace space = e.reference->space();
  const auto m = static_cast<Eigen::Index>(e.scenario.task_dimension());
  const auto mz = static_cast<std::size_t>(m);
  const std::vector<int>& fj = setup.free_joints;
  const auto n = static_cast<Eigen::Index>(fj.size());
  const HybridController ctl = worst_case_controller(e, estimate, fj, passive);
  SimulationOptions so = e.scenario.simulation;
  so.end_time_s = end_time_s;
  so.log_interval_s = options.log_interval_s;
  // Free space: the planar semicircle starts on the plane, and with the bilateral contact of
  // the scenarios a touch of a few micrometres at t = 0 would glue the environment to the tool.
  SimulationModel plant = e.plant;
  plant.environment.reset();
  const SimulationResult run = simulate(plant, ctl, e.initial_state, so);
  out.ran = true;
  out.status = to_string(run.summary.status);
  if (run.summary.status != SimulationStatus::completed) out.status += ": " + run.summary.message;
  out.end_time_s = run.summary.end_time_s;

  Eigen::VectorXd delta(static_cast<Eigen::Index>(setup.active.size()));
  for (std::size_t j = 0; j < setup.active.size(); ++j)
    delta(static_cast<Eigen::Index>(j)) = delta_full(setup.active[j]);
  const Eigen::VectorXd K_D = passive ? setup.K_D : Eigen::VectorXd();

  std::vector<int> position_rows;
  for (int i = 0; i < static_cast<int>(m); ++i)
    if (!is_orientation(space, i)) position_rows.push_back(i);

  out.max_abs_error.assign(mz, 0.0);
  out.sup_residual_actual.assign(mz, 0.0);
  if (passive) out.sup_quasi_static_actual.assign(mz, 0.0);
  std::vector<double> e0(mz, 0.0), ed0(mz, 0.0);
  double sup_f_pos = 0, max_identity = 0, max_f = 0;
  // Passive: the comparison ODE for rho.
  double rho_bar = 0, prev_t = 0, prev_mu = 0, prev_s = 0;
  out.mu_min = std::numeric_limits<double>::infinity();
  double sup_u_pos = 0;
  for (std::size_t k = 0; k < run.trace.size(); ++k) {
    const TraceSample& ts = run.trace[k];
    ControllerInput in;
    in.t_s = ts.t_s;
    in.q_rad = ts.q_rad;
    in.qd_rad_s = ts.qd_rad_s;
    in.state = ts.controller_state;
    const HybridEvaluation ev = ctl.evaluate(in);
    const TaskCoordinates& c = ev.coordinates;
    const TaskVector ec = c.e_c(), ecd = c.e_c_dot();
    if (k == 0)
      for (std::size_t i = 0; i < mz; ++i) {
        e0[i] = std::abs(ec(static_cast<Eigen::Index>(i)));
        ed0[i] = std::abs(ecd(static_cast<Eigen::Index>(i)));
      }
    for (Eigen::Index i = 0; i < m; ++i)
      out.max_abs_error[static_cast<std::size_t>(i)] =
          std::max(out.max_abs_error[static_cast<std::size_t>(i)], std::abs(ec(i)));
    // The sample at the end of the free phase is evaluated by the contact-mode law (S != I);
    // the state there was reached under the free law, whose residual just before is the
    // previous samples' (f is continuous).
    if (c.mode != ControlMode::free_motion) continue;
    // The plant's own acceleration under the controller's torque (free space).
    const JointVector qdd =
        plant_rates(plant, ts.t_s, ts.q_rad, ts.qd_rad_s, 0, 0, false, ev.tau_N_m).qdd_rad_s2;
    ArmState actual;
    actual.t_s = ts.t_s;
    actual.q_rad = ts.q_rad;
    actual.qd_rad_s = ts.qd_rad_s;
    actual.qdd_rad_s2 = qdd;
    actual.PJ = c.P * c.J;
    const ResidualAtState r(setup, actual);
    const Eigen::VectorXd f = r.residual(delta);  // DNL: (3.25); passive: quasi-static
    // ||R_c0_dot||_2 on the position block.
    const Eigen::MatrixXd Pd = c.P_dot(position_rows, position_rows);
    out.frame_rate_max =
        std::max(out.frame_rate_max,
                 Pd.size() ? Eigen::JacobiSVD<Eigen::MatrixXd>(Pd).singularValues()(0) : 0.0);
    if (!passive) {
      for (Eigen::Index i = 0; i < m; ++i)
        out.sup_residual_actual[static_cast<std::size_t>(i)] =
            std::max(out.sup_residual_actual[static_cast<std::size_t>(i)], std::abs(f(i)));
      sup_f_pos = std::max(sup_f_pos, f(position_rows).norm());
      // The exact identity P e_dd + K_v P e_d + K_p P e = f at this sample.
      const TaskCoordinates cj =
          task_coordinates(estimate.kinematics, fj, space, ctl.reference().sample(ts.t_s), ts.q_rad,
                           ts.qd_rad_s, true);
      const Eigen::VectorXd qdd_f = qdd(fj);
      const TaskVector e_dd = cj.Xd_ddot - (cj.J * qdd_f + cj.J_dot_qdot);
      const TaskVector lhs = cj.P * e_dd + to_task(g.Kv).cwiseProduct(cj.P * cj.e_X_dot) +
                             to_task(g.Kp).cwiseProduct(cj.P * cj.e_X);
      max_identity = std::max(max_identity, (lhs - f).cwiseAbs().maxCoeff());
      max_f = std::max(max_f, f.cwiseAbs().maxCoeff());
    } else {
      for (Eigen::Index i = 0; i < m; ++i)
        out.sup_quasi_static_actual[static_cast<std::size_t>(i)] =
            std::max(out.sup_quasi_static_actual[static_cast<std::size_t>(i)], std::abs(f(i)));
      const Eigen::MatrixXd A_hat = joint_space_inertia(estimate, ts.q_rad)(fj, fj);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A_hat);
      const Eigen::MatrixXd A_mhalf = es.eigenvectors() *
                                      es.eigenvalues().cwiseInverse().cwiseSqrt().asDiagonal() *
                                      es.eigenvectors().transpose();
      const Eigen::MatrixXd KD_in_A = A_mhalf * K_D.asDiagonal() * A_mhalf;
      const double mu =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (KD_in_A + KD_in_A.transpose()))
              .eigenvalues()(0);
      const double s = (A_mhalf * (r.W() * delta)).norm();
      const double rho = std::sqrt(std::max(0.0, ev.r_rad_s.dot(A_hat * ev.r_rad_s)));
      if (k == 0) {
        rho_bar = rho;
      } else {
        // rho_bar_d = -mu rho_bar + s on [t_prev, t] with the worse endpoint values.
        const double h = ts.t_s - prev_t, mu_k = std::min(mu, prev_mu), s_k = std::max(s, prev_s);
        const double decay = std::exp(-mu_k * h);
        rho_bar = rho_bar * decay + s_k * (1 - decay) / mu_k;
      }
      prev_t = ts.t_s;
      prev_mu = mu;
      prev_s = s;
      out.mu_min = std::min(out.mu_min, mu);
      out.rho_max = std::max(out.rho_max, rho);
      out.rho_bar_max = std::max(out.rho_bar_max, rho_bar);
      if (rho > rho_bar * (1 + kBoundMargin) + 1e-15) out.comparison_holds = false;
      const Eigen::MatrixXd G = actual.PJ * A_mhalf;  // |(P J r)_i| <= ||G_i|| rho
      for (Eigen::Index i = 0; i < m; ++i)
        out.sup_residual_actual[static_cast<std::size_t>(i)] = std::max(
            out.sup_residual_actual[static_cast<std::size_t>(i)], G.row(i).norm() * rho_bar);
      const Eigen::MatrixXd Gp = G(position_rows, Eigen::all);
      sup_u_pos =
          std::max(sup_u_pos, Eigen::JacobiSVD<Eigen::MatrixXd>(Gp).singularValues()(0) * rho_bar);
    }
    (void)n;
  }
  out.samples = static_cast<int>(run.trace.size());
  out.identity_residual = max_f > 0 ? max_identity / max_f : 0.0;
  if (!passive) out.mu_min = 0;

  add_rigorous_bounds(out, g, passive, space, position_rows, e0, ed0, sup_f_pos, sup_u_pos,
                      run.summary.status == SimulationStatus::completed);

  add_prediction_from_desired(out, setup, delta, free_samples, end_time_s, g, passive);
  return out;
}

}  // namespace puma::worst_case
