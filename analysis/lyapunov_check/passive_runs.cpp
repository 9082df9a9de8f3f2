#include "passive_runs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "slotine_li.hpp"
#include "splitmix.hpp"

namespace puma::lyapunov {

namespace {

// The law with a torque added (a defect injected by a test); the controller state is the law's.
class PerturbedController final : public Controller {
 public:
  PerturbedController(const HybridController& law, TorquePerturbation p)
      : law_(law), p_(std::move(p)) {}
  int state_size() const override { return law_.state_size(); }
  std::vector<double> initial_state() const override { return law_.initial_state(); }
  JointVector torque(const ControllerInput& in) const override {
    const HybridEvaluation ev = law_.evaluate(in);
    return ev.tau_N_m + p_(in, ev);
  }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    law_.state_rate(in, rate);
  }

 private:
  const HybridController& law_;
  TorquePerturbation p_;
};

// What the controller sees at a logged sample (as lib/puma560/experiment builds it).
ControllerInput input_of(const Experiment& e, const TraceSample& s, const JointVector& qd) {
  ControllerInput in;
  in.t_s = s.t_s;
  in.q_rad = s.q_rad;
  in.qd_rad_s = qd;
  in.in_contact = s.in_contact;
  const ContactGeometry g = contact_geometry(e.plant, s.q_rad, qd);
  in.measured_force_N = measured_force_N(e.plant, s.t_s, g, s.in_contact);
  in.outward_normal_0 = g.pen.outward_normal_0;
  in.penetration_m = g.pen.delta_m;
  in.penetration_rate_m_s = g.pen.delta_dot_m_s;
  in.measured_wrench_0E.setZero();
  in.measured_wrench_0E.head<3>() = -in.measured_force_N * g.pen.outward_normal_0;
  in.state = s.controller_state;
  return in;
}

double model_error_fraction(const Scenario& s) {
  return s.model_error.kind == ModelErrorKind::none ? 0.0 : std::abs(s.model_error.percent) / 100.0;
}

// The right-hand side w of A r_dot + C r + K_D r = w at one state, split in its parts.
struct Residual {
  Eigen::VectorXd w_model, w_model_box, tau_F, w_env;  // free joints
  double contact_force_N = 0;
};

Residual residual(const Experiment& e, const ControllerInput& in, const HybridEvaluation& ev,
                  double env_x_m, const JointVector& tau_applied, double epsilon) {
  const std::vector<int>& fj = e.plant.free_joints;
  Residual out;
  JointVector qd_r = JointVector::Zero(), qdd_r = JointVector::Zero();
  qd_r(fj) = ev.qd_reference_rad_s;
  qdd_r(fj) = ev.qdd_reference_rad_s2;
  const Regressor Y = slotine_li_regressor(e.truth, in.q_rad, in.qd_rad_s, qd_r, qdd_r);
  const ParameterVector chi = parameter_vector(e.truth), chi_hat = parameter_vector(e.estimate);
  JointVector fric = JointVector::Zero();
  if (e.estimate.options.include_friction) fric += friction_torque(e.estimate, in.qd_rad_s);
  if (e.truth.options.include_friction) fric -= friction_torque(e.truth, in.qd_rad_s);
  const JointVector wm = Y * (chi_hat - chi) + fric;
  const JointVector box = epsilon * (Y.cwiseAbs() * chi.cwiseAbs()) + fric.cwiseAbs();
  out.w_model = wm(fj);
  out.w_model_box = box(fj);
  out.tau_F = ev.tau_force_N_m;
  out.w_env = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fj.size()));
  if (in.in_contact && e.plant.environment) {
    const ContactGeometry g = contact_geometry(e.plant, in.q_rad, in.qd_rad_s);
    const PlantRates pr =
        plant_rates(e.plant, in.t_s, in.q_rad, in.qd_rad_s, g, env_x_m, 0.0, true, tau_applied);
    out.contact_force_N = pr.contact_force_N;
    const Eigen::VectorXd compensation = ev.coordinates.J_0E.transpose() * in.measured_wrench_0E;
    const Eigen::VectorXd environment =
        g.J_v(Eigen::all, fj).transpose() * g.pen.outward_normal_0 * pr.contact_force_N;
    out.w_env = compensation + environment;
  }
  return out;
}

struct Sample {
  bool ok = false;
  double t = 0;
  int mode = 0;
  bool contact = false;
  double V = 0, rA = 0, r = 0;
  double diss = 0, pF = 0, pEnv = 0, pModel = 0;
  double w = 0, w_model = 0, w_box = 0, w_fe = 0;
  double lmin = 0, lmax = 0;
  JointVector q, qd;
  Eigen::VectorXd qdd_r;
  double predicted() const { return diss + pF + pEnv + pModel; }
  double scale() const { return std::abs(diss) + std::abs(pF) + std::abs(pEnv) + std::abs(pModel); }
};

void add_violation(RunCheck& rc, const RunCheckSettings& s, Violation v) {
  ++rc.violations_total;
  if (rc.violations.size() < s.max_violations_listed) rc.violations.push_back(std::move(v));
}

// Per logged sample: V, r, the predicted V_dot's terms, |w|.
std::vector<Sample> sample_trace(const Experiment& e, const SimulationResult& sim,
                                 const Eigen::VectorXd& K_D, double eps) {
  const std::vector<int>& fj = e.plant.free_joints;
  std::vector<Sample> S(sim.trace.size());
  for (std::size_t k = 0; k < sim.trace.size(); ++k) {
    const TraceSample& ts = sim.trace[k];
    Sample& x = S[k];
    x.t = ts.t_s;
    x.q = ts.q_rad;
    x.qd = ts.qd_rad_s;
    x.contact = ts.in_contact;
    x.mode = e.reference->sample(ts.t_s).mode == ControlMode::contact ? 1 : 0;
    try {
      const ControllerInput in = input_of(e, ts, ts.qd_rad_s);
      const HybridEvaluation ev = e.controller->evaluate(in);
      const Eigen::MatrixXd A = joint_space_inertia(e.truth, ts.q_rad)(fj, fj);
      const Eigen::VectorXd& r = ev.r_rad_s;
      x.V = 0.5 * r.dot(A * r);
      x.rA = std::sqrt(2 * x.V);
      x.r = r.norm();
      x.qdd_r = ev.qdd_reference_rad_s2;
      const Residual w = residual(e, in, ev, ts.environment_displacement_m, ts.tau_N_m, eps);
      x.diss = -r.dot(K_D.cwiseProduct(r));
      x.pF = r.dot(w.tau_F);
      x.pEnv = r.dot(w.w_env);
      x.pModel = r.dot(w.w_model);
      x.w = (w.w_model + w.tau_F + w.w_env).norm();
      x.w_model = w.w_model.norm();
      x.w_box = w.w_model_box.norm();
      x.w_fe = (w.tau_F + w.w_env).norm();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
      x.lmin = es.eigenvalues().minCoeff();
      x.lmax = es.eigenvalues().maxCoeff();
      x.ok = true;
    } catch (const std::exception&) {
      x.ok = false;  // the law is undefined here (singular S J_c): excluded
    }
  }
  return S;
}

// Whether r may jump in (t_a, t_b]: a contact event, a mode switch (S changes), a change of the
// contact flag, or a sample where the law is undefined.
bool discontinuity_between(const std::vector<Sample>& S, const SimulationResult& sim, std::size_t a,
                           std::size_t b) {
  for (std::size_t j = a + 1; j <= b; ++j) {
    if (!S[j].ok || !S[j - 1].ok || S[j].mode != S[j - 1].mode || S[j].contact != S[j - 1].contact)
      return true;
  }
  for (const ContactEvent& ev : sim.summary.contact_events)
    if (ev.t_s > S[a].t - 1e-12 && ev.t_s <= S[b].t + 1e-12) return true;
  return false;
}

// Kinks of the reference: q_dd_r jumps (bang-bang switches). An RK4 step that straddles one
// is only first-order accurate there, so r may jump by the integrator's error: the envelope
// restarts after a kink and the jump is reported (it is the simulator's, not the law's).
std::vector<char> reference_kinks(const std::vector<Sample>& S) {
  std::vector<char> kink(S.size(), 0);
  for (std::size_t k = 1; k + 1 < S.size(); ++k) {
    if (!S[k - 1].ok || !S[k].ok || !S[k + 1].ok) continue;
    const double d1 = (S[k + 1].qdd_r - S[k].qdd_r).norm(),
                 d0 = (S[k].qdd_r - S[k - 1].qdd_r).norm();
    const double d2 = (S[k + 1].qdd_r - 2 * S[k].qdd_r + S[k - 1].qdd_r).norm();
    if (d2 > 0.2 * std::max(d0, d1) && d2 > 1e-9) kink[k] = kink[k + 1] = 1;
  }
  return kink;
}

// 2. Numerical V_dot against the prediction.
void check_vdot(RunCheck& rc, const std::vector<Sample>& S, const SimulationResult& sim,
                const RunCheckSettings& settings) {
  const auto break_between = [&](std::size_t a, std::size_t b) {
    return discontinuity_between(S, sim, a, b);
  };
  for (std::size_t k = 2; k + 2 < S.size(); ++k) {
    const double h = S[k + 1].t - S[k].t;
    bool uniform = true;
    for (std::size_t j = k - 2; j < k + 2; ++j)
      uniform = uniform && std::abs((S[j + 1].t - S[j].t) - h) <= 1e-9 * h;
    if (!uniform || break_between(k - 2, k + 2)) {
      ++rc.vdot_excluded;
      continue;
    }
    ++rc.vdot_checked;
    const double Dh = (S[k + 1].V - S[k - 1].V) / (2 * h);
    const double D2h = (S[k + 2].V - S[k - 2].V) / (4 * h);
    const double D = (4 * Dh - D2h) / 3;  // Richardson, O(h^4)
    double kink = 0;
    for (std::size_t j = k - 1; j <= k + 1; ++j)
      kink = std::max(kink,
                      std::abs(S[j + 1].predicted() - 2 * S[j].predicted() + S[j - 1].predicted()));
    const double P = S[k].predicted();
    const double tol = settings.vdot_relative_tolerance * S[k].scale() + 10 * std::abs(Dh - D2h) +
                       10 * kink + settings.vdot_absolute_tolerance;
    const double relv = std::abs(D - P) / (S[k].scale() + settings.vdot_absolute_tolerance);
    if (relv > rc.vdot_worst_relative) {
      rc.vdot_worst_relative = relv;
      rc.vdot_worst_t_s = S[k].t;
    }
    if (std::abs(D - P) > tol) {
      ++rc.vdot_violations;
      add_violation(rc, settings,
                    {"vdot", S[k].t, S[k].mode ? "contact" : "free", S[k].q, S[k].qd, D, P, tol});
    }
  }
}

// 3. Envelope of |r|_A, restarted at every discontinuity; 4. phase statistics.
void check_envelope_and_phases(RunCheck& rc, const std::vector<Sample>& S,
                               const std::vector<char>& kink, const SimulationResult& sim,
                               const RunCheckSettings& settings) {
  const double L = rc.lambda_max_A, l = rc.lambda_min_A, kD = rc.k_D_min;
  const double eps = rc.model_error_fraction;
  const auto break_between = [&](std::size_t a, std::size_t b) {
    return discontinuity_between(S, sim, a, b);
  };
  double start_rA = 0, wmax = 0;
  double phase_start_t[2] = {-1, -1};
  for (std::size_t k = 0; k < S.size(); ++k) {
    const Sample& x = S[k];
    if (!x.ok) continue;
    if (k == 0 || break_between(k - 1, k) || kink[k]) {
      if (k > 0 && kink[k] && S[k - 1].ok && !break_between(k - 1, k)) {
        ++rc.kink_restarts;
        rc.max_rA_jump_at_kink = std::max(rc.max_rA_jump_at_kink, x.rA - S[k - 1].rA);
      }
      start_rA = x.rA;
      wmax = 0;
    }
    wmax = std::max(wmax, x.w);
    if (k + 1 < S.size() && S[k + 1].ok && !break_between(k, k + 1))
      wmax = std::max(wmax, S[k + 1].w);
    const double envelope = std::max(start_rA, std::sqrt(L) * wmax / kD);
    ++rc.envelope_checked;
    const double ratio = x.rA / std::max(envelope, 1e-300);
    if (x.rA > 1e-12) rc.envelope_worst_ratio = std::max(rc.envelope_worst_ratio, ratio);
    if (x.rA > envelope * (1 + settings.envelope_relative_tolerance) +
                   settings.envelope_absolute_tolerance) {
      ++rc.envelope_violations;
      add_violation(
          rc, settings,
          {"envelope", x.t, x.mode ? "contact" : "free", x.q, x.qd, x.rA, envelope,
           envelope * settings.envelope_relative_tolerance + settings.envelope_absolute_tolerance});
    }
    PhaseCheck& p = x.mode ? rc.contact : rc.free;
    if (phase_start_t[x.mode] < 0) phase_start_t[x.mode] = x.t;
    p.present = true;
    ++p.samples;
    p.max_r = std::max(p.max_r, x.r);
    if (x.t >= phase_start_t[x.mode] + 0.5) p.max_r_settled = std::max(p.max_r_settled, x.r);
    p.max_V = std::max(p.max_V, x.V);
    p.max_w = std::max(p.max_w, x.w);
    p.max_w_model = std::max(p.max_w_model, x.w_model);
    p.max_w_model_box = std::max(p.max_w_model_box, x.w_box);
    p.max_w_force_env = std::max(p.max_w_force_env, x.w_fe);
    p.max_abs_dissipation = std::max(p.max_abs_dissipation, std::abs(x.diss));
    p.max_abs_force_power = std::max(p.max_abs_force_power, std::abs(x.pF));
    p.max_abs_env_power = std::max(p.max_abs_env_power, std::abs(x.pEnv));
    p.max_abs_model_power = std::max(p.max_abs_model_power, std::abs(x.pModel));
    if (x.mode == 0 && eps == 0 && k + 1 < S.size() && S[k + 1].ok && !break_between(k, k + 1))
      rc.max_V_increase_free_exact = std::max(rc.max_V_increase_free_exact, S[k + 1].V - x.V);
  }
  for (PhaseCheck* p : {&rc.free, &rc.contact}) {
    if (!p->present) continue;
    p->ultimate_bound_actual = std::sqrt(L / l) * p->max_w / kD;
    p->ultimate_bound_box = std::sqrt(L / l) * (p->max_w_model_box + p->max_w_force_env) / kD;
  }
}

// 1. The closed-loop identity at trace states with perturbed joint rates.
void check_identity(RunCheck& rc, const Experiment& e, const SimulationResult& sim,
                    const Eigen::VectorXd& K_D, const RunCheckSettings& settings) {
  const std::vector<int>& fj = e.plant.free_joints;
  const double eps = rc.model_error_fraction;
  for (int i = 0; i < settings.identity_samples && !sim.trace.empty(); ++i) {
    SplitMix64 rs = stream_generator(settings.seed, 3, static_cast<std::uint64_t>(i));
    const std::size_t k =
        std::min(sim.trace.size() - 1,
                 static_cast<std::size_t>(rs.uniform() * static_cast<double>(sim.trace.size())));
    const TraceSample& ts = sim.trace[k];
    JointVector qd = ts.qd_rad_s;
    for (int j : fj) qd[j] += 0.2 * (2 * rs.uniform() - 1);
    try {
      const ControllerInput in = input_of(e, ts, qd);
      const HybridEvaluation ev = e.controller->evaluate(in);
      const ContactGeometry g = contact_geometry(e.plant, ts.q_rad, qd);
      const PlantRates pr =
          plant_rates(e.plant, ts.t_s, ts.q_rad, qd, g, ts.environment_displacement_m, 0.0,
                      ts.in_contact, ev.tau_N_m);
      const Eigen::MatrixXd A = joint_space_inertia(e.truth, ts.q_rad)(fj, fj);
      const Eigen::MatrixXd C = coriolis_matrix(e.truth, ts.q_rad, qd)(fj, fj);
      const Eigen::VectorXd& r = ev.r_rad_s;
      const Eigen::VectorXd rdot = pr.qdd_rad_s2(fj) - ev.qdd_reference_rad_s2;
      const Eigen::VectorXd lhs = A * rdot + C * r + K_D.cwiseProduct(r);
      const Residual w = residual(e, in, ev, ts.environment_displacement_m, ev.tau_N_m, eps);
      const Eigen::VectorXd rhs = w.w_model + w.tau_F + w.w_env;
      const double scale = ev.tau_N_m.norm() + (K_D.cwiseProduct(r)).norm() + 1e-9;
      const double relv = (lhs - rhs).norm() / scale;
      ++rc.identity_samples;
      rc.identity_worst_relative = std::max(rc.identity_worst_relative, relv);
      if (relv > 1e-8) {
        ++rc.identity_violations;
        add_violation(
            rc, settings,
            {"identity", ts.t_s,
             e.reference->sample(ts.t_s).mode == ControlMode::contact ? "contact" : "free",
             ts.q_rad, qd, (lhs - rhs).norm(), 0.0, 1e-8 * scale});
      }
    } catch (const std::exception&) {
      // law undefined at this state: not counted
    }
  }
}

}  // namespace

RunCheck check_passive_run(const Experiment& e, const RunCheckSettings& settings) {
  if (!e.controller->is_passive())
    throw std::invalid_argument(origin_of(e.scenario) + ": not a passive_pid experiment");
  const Eigen::VectorXd K_D = Eigen::Map<const Eigen::VectorXd>(
      e.scenario.controller.gains.K_D.data(),
      static_cast<Eigen::Index>(e.scenario.controller.gains.K_D.size()));
  RunCheck rc;
  rc.name = e.scenario.name;
  rc.k_D_min = K_D.minCoeff();
  rc.model_error_fraction = model_error_fraction(e.scenario);
  const double eps = rc.model_error_fraction;

  SimulationOptions so = e.scenario.simulation;
  if (settings.end_time_s > 0) so.end_time_s = settings.end_time_s;
  const SimulationResult sim =
      settings.perturbation
          ? simulate(e.plant, PerturbedController(*e.controller, settings.perturbation),
                     e.initial_state, so)
          : simulate(e.plant, *e.controller, e.initial_state, so);
  rc.status = to_string(sim.summary.status);
  rc.end_time_s = sim.summary.end_time_s;

  const std::vector<Sample> S = sample_trace(e, sim, K_D, eps);
  rc.lambda_min_A = INFINITY;
  rc.lambda_max_A = 0;
  for (const Sample& x : S)
    if (x.ok) {
      rc.lambda_min_A = std::min(rc.lambda_min_A, x.lmin);
      rc.lambda_max_A = std::max(rc.lambda_max_A, x.lmax);
    }

  const std::vector<char> kink = reference_kinks(S);
  check_vdot(rc, S, sim, settings);
  check_envelope_and_phases(rc, S, kink, sim, settings);
  check_identity(rc, e, sim, K_D, settings);
  return rc;
}

}  // namespace puma::lyapunov
