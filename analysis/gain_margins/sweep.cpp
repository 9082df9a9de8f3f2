#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include <Eigen/Eigenvalues>

#include "force_gain_scaling.hpp"
#include "parallel.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/scenario/scenario.hpp"
#include "robot_linearisation.hpp"
#include "routh.hpp"

namespace puma::gain_margins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ForceLoopGains thesis_force_gains(const Experiment& e) {
  const ControllerGains& g = e.scenario.controller.gains;
  return ForceLoopGains{g.K_f, g.K_fv, g.K_fi, g.F_desired_N};
}

OpenLoop open_loop(const ForceLoopModel& m, double T) {
  return T > 0 ? sampled_open_loop(m, T) : continuous_open_loop(m);
}

double margin_omega_max(double T) { return T > 0 ? kInf : 1e5; }

// Stability of the full linearised loop at k_e for every timing; empty when no equilibrium.
std::optional<std::vector<bool>> stable_at(const Experiment& e, double t0, double k_e,
                                           const ForceLoopGains& fg, const DynamicModel& est,
                                           const std::vector<double>& timings) {
  try {
    const RobotLinearisation L = linearise(make_operating_setup(e, t0, k_e, fg, est));
    std::vector<bool> out;
    out.reserve(timings.size());
    for (double T : timings) out.push_back(stability(open_loop(L.loop, T)).stable);
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Bisection in log k_e between a stable a and a b that is not (unstable or no equilibrium).
double bisect_k_e(const Experiment& e, double t0, const ForceLoopGains& fg, const DynamicModel& est,
                  double T, double a, double b, int steps) {
  for (int i = 0; i < steps; ++i) {
    const double m = std::sqrt(a * b);
    const auto s = stable_at(e, t0, m, fg, est, {T});
    if (s && (*s)[0])
      a = m;
    else
      b = m;
  }
  return std::sqrt(a * b);
}

// Scan a gain by factors of 2 from the thesis' value (down or up) until the loop is unstable,
// then bisect; returns the boundary, or `none` when the loop stays stable over 2^20.
template <class MakeModel>
double gain_boundary(const MakeModel& make, double thesis, bool downward, double none) {
  auto stable = [&](double g) { return stability(continuous_open_loop(make(g))).stable; };
  if (!stable(thesis)) return std::numeric_limits<double>::quiet_NaN();
  double a = thesis;
  for (int i = 1; i <= 20; ++i) {
    double b = downward ? thesis / std::pow(2.0, i) : thesis * std::pow(2.0, i);
    if (!stable(b)) {
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (a + b);
        if (stable(m))
          a = m;
        else
          b = m;
      }
      return 0.5 * (a + b);
    }
    a = b;
  }
  return none;
}

PositionLoopResult position_loop(const Experiment& e, double t0, const DynamicModel& est,
                                 const JointVector& q, const std::vector<double>& periods) {
  PositionLoopResult r;
  const PositionLoopLinearisation P = linearise_position_loop(e, t0, est, q);
  const Stability c = stability_of_matrix(P.closed_loop(0), 0);
  r.slowest_rate_s = -c.growth_rate_s;
  r.min_damping = 1;
  for (const auto& l : c.eigenvalues) {
    if (std::abs(l.imag()) < 1e-9 * std::abs(l)) continue;
    const double zeta = -l.real() / std::abs(l);
    if (zeta < r.min_damping) {
      r.min_damping = zeta;
      r.natural_frequency_rad_s = std::abs(l);
    }
  }
  for (double T : periods)
    r.growth_per_sample_period.push_back(stability_of_matrix(P.closed_loop(T), T).growth_rate_s);
  auto stable = [&](double T) { return stability_of_matrix(P.closed_loop(T), T).stable; };
  double a = 1e-5, b = 0.2;
  if (!stable(a)) {
    r.max_stable_sample_period_s = 0;
  } else if (stable(b)) {
    r.max_stable_sample_period_s = kInf;
  } else {
    for (int i = 0; i < 50; ++i) {
      const double m = std::sqrt(a * b);
      if (stable(m))
        a = m;
      else
        b = m;
    }
    r.max_stable_sample_period_s = std::sqrt(a * b);
  }
  return r;
}

double worst_mismatch(const std::vector<std::complex<double>>& roots,
                      const std::vector<std::complex<double>>& eig) {
  double worst = 0;
  for (const auto& r : roots) {
    double best = kInf;
    for (const auto& l : eig) best = std::min(best, std::abs(r - l) / std::abs(r));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

CaseResult analyse_case(const Experiment& e, const SweepSettings& s,
                        const std::vector<double>& scan, int point, double err) {
  CaseResult c;
  c.scenario = e.scenario.name;
  c.reading = reading_of(*e.plant.environment);
  c.controller = e.scenario.controller.type;
  c.pseudo_inverse = e.scenario.controller.pseudo_inverse == PseudoInverse::euclidean
                         ? "euclidean"
                         : "inertia_weighted";
  c.point = point;
  c.t0_s = task_point_time_s(e, point);
  c.model_error_percent = err;
  const DynamicModel est = estimate_with_error(e, err);
  const ForceLoopGains fg = thesis_force_gains(e);
  RobotLinearisation L;
  try {
    L = linearise(make_operating_setup(e, c.t0_s, s.thesis_k_e_N_m, fg, est));
  } catch (const std::exception& ex) {
    c.failure = ex.what();
    return c;
  }
  c.equilibrium_found = true;
  c.q_rad = L.equilibrium.q_rad;
  c.z_N_s = L.equilibrium.z_N_s;
  c.bracket_N = L.equilibrium.bracket_N;
  c.Lambda_nn_kg = L.Lambda_nn_kg;
  c.mobility_per_kg = L.mobility_per_kg;
  c.mobility_weighted_per_kg = L.mobility_weighted_per_kg;

  std::vector<double> timings = {0.0};
  timings.insert(timings.end(), s.sample_periods_s.begin(), s.sample_periods_s.end());
  for (double T : timings) {
    LoopResult lr;
    lr.sample_period_s = T;
    const OpenLoop ol = open_loop(L.loop, T);
    lr.stability = stability(ol);
    lr.margins = margins(ol, 1e-2, margin_omega_max(T));
    lr.kappa = kappa_boundaries(ol);
    c.loops.push_back(lr);
  }
  c.eigenvalues = c.loops.front().stability.eigenvalues;

  // Reduced point-mass loops.
  const EnvironmentParameters& env = *e.plant.environment;
  std::vector<std::pair<std::string, double>> masses = {{"Lambda_nn", L.Lambda_nn_kg}};
  if (!e.controller->is_passive()) {
    const double mu =
        c.pseudo_inverse == "euclidean" ? L.mobility_per_kg : L.mobility_weighted_per_kg;
    masses.emplace_back("mobility", 1.0 / mu);
  }
  for (const auto& [name, mass] : masses) {
    ReducedModel rm;
    rm.name = name;
    rm.mass_kg = mass;
    rm.reading = c.reading;
    const PointMassLoop p{.mass_kg = mass,
                          .M_e_kg = env.mass_kg,
                          .B_e_N_s_m = env.damping_N_s_m,
                          .k_e_N_m = s.thesis_k_e_N_m,
                          .K_f = fg.K_f,
                          .K_fv = fg.K_fv,
                          .K_fi = fg.K_fi,
                          .compensate_measured_force = true,
                          .reading = c.reading};
    rm.routh = point_mass_routh(p);
    rm.polynomial = point_mass_polynomial(p);
    if (rm.polynomial.front() != 0) rm.roots = polynomial_roots(rm.polynomial);
    rm.worst_root_mismatch = worst_mismatch(rm.roots, c.eigenvalues);
    c.reduced.push_back(rm);
  }

  // Routh region of the full model (continuous) along K_fv and K_fi.
  c.min_stable_K_fv = gain_boundary(
      [&](double g) {
        ForceLoopGains x = fg;
        x.K_fv = g;
        return with_force_gains(L.loop, L.J_n, x);
      },
      fg.K_fv, true, 0.0);
  c.max_stable_K_fi = gain_boundary(
      [&](double g) {
        ForceLoopGains x = fg;
        x.K_fi = g;
        return with_force_gains(L.loop, L.J_n, x);
      },
      fg.K_fi, false, kInf);

  // k_e scan and the stable interval around the thesis' k_e, per timing.
  std::vector<std::optional<std::vector<bool>>> at;
  at.reserve(scan.size());
  for (double k : scan) at.push_back(stable_at(e, c.t0_s, k, fg, est, timings));
  for (std::size_t ti = 0; ti < timings.size(); ++ti) {
    KeInterval ki;
    ki.sample_period_s = timings[ti];
    ki.thesis_stable = c.loops[ti].stability.stable;
    for (const auto& a : at) ki.scan_stable.push_back(a ? ((*a)[ti] ? 1 : 0) : -1);
    if (ki.thesis_stable) {
      const double T = timings[ti];
      // Upward: the first scan point above the thesis' k_e that is not stable.
      ki.upper_N_m = s.k_e_max_N_m;
      double last = s.thesis_k_e_N_m;
      for (std::size_t i = 0; i < scan.size(); ++i) {
        if (scan[i] <= s.thesis_k_e_N_m) continue;
        if (ki.scan_stable[i] != 1) {
          ki.upper_N_m = bisect_k_e(e, c.t0_s, fg, est, T, last, scan[i], s.bisection_steps);
          ki.upper_bounded = true;
          break;
        }
        last = scan[i];
      }
      ki.lower_N_m = s.k_e_min_N_m;
      last = s.thesis_k_e_N_m;
      for (std::size_t i = scan.size(); i-- > 0;) {
        if (scan[i] >= s.thesis_k_e_N_m) continue;
        if (ki.scan_stable[i] != 1) {
          ki.lower_N_m = bisect_k_e(e, c.t0_s, fg, est, T, last, scan[i], s.bisection_steps);
          ki.lower_bounded = true;
          break;
        }
        last = scan[i];
      }
    }
    c.k_e.push_back(ki);
  }
  c.position = position_loop(e, c.t0_s, est, L.equilibrium.q_rad, s.sample_periods_s);
  return c;
}

Experiment with_sensor_reading(const Experiment& e, SensorReading r) {
  Scenario sc = e.scenario;
  sc.environment = with_reading(sc.environment, r);
  return make_experiment(sc);
}

double task_point_time_s(const Experiment& e, int index) {
  double onset = 0, start = 0, end = 0;
  if (const auto* p = dynamic_cast<const PlanarTaskReference*>(e.reference.get())) {
    onset = p->trajectory().contact_time_s;
    start = p->trajectory().sliding_start_s;
    end = p->trajectory().end_time_s;
  } else if (const auto* q = dynamic_cast<const SphereTaskReference*>(e.reference.get())) {
    onset = q->trajectory().contact_time_s;
    start = q->trajectory().path_start_s;
    end = q->trajectory().end_time_s;
  } else {
    throw std::invalid_argument("task_point_time_s: not a thesis task reference");
  }
  switch (index) {
    case 0: return onset + 1e-3;
    case 1: return 0.5 * (start + end);
    default: return end;
  }
}

DynamicModel estimate_with_error(const Experiment& e, double percent) {
  DynamicModel est = percent == 0 ? e.truth : scaled_model(e.truth, percent / 100.0);
  est.options.include_friction = e.estimate.options.include_friction;
  return est;
}

SweepResult run_sweep(const SweepSettings& s, int threads, const ProgressFn& progress) {
  SweepResult r;
  r.settings = s;
  const int per_decade = std::max(1, s.k_e_points_per_decade);
  const double decades = std::log10(s.k_e_max_N_m / s.k_e_min_N_m);
  const int steps = static_cast<int>(std::lround(decades * per_decade));
  for (int i = 0; i <= steps; ++i)
    r.k_e_scan_N_m.push_back(s.k_e_min_N_m * std::pow(10.0, i * decades / steps));

  std::vector<std::shared_ptr<const Experiment>> experiments;
  for (const auto& f : s.scenario_files)
    experiments.push_back(
        std::make_shared<const Experiment>(make_experiment(load_scenario_file(f))));
  struct Job {
    std::size_t experiment;
    int point;
    double err;
    std::optional<std::size_t> comparison;  // index in reading_comparison
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < experiments.size(); ++i)
    for (int p : s.points_per_task)
      for (double err : s.model_error_percent) jobs.push_back({i, p, err, std::nullopt});
  const std::size_t main_jobs = jobs.size();
  // The side-by-side readings: the scenario's own one is its main case (copied below when the
  // sweep has it), the two others are new experiments.
  const bool compare =
      s.compare_readings && !s.points_per_task.empty() && !s.model_error_percent.empty();
  if (compare) {
    const std::size_t scenarios = experiments.size();
    r.reading_comparison.resize(scenarios * kAllSensorReadings.size());
    for (std::size_t i = 0; i < scenarios; ++i) {
      const SensorReading own = reading_of(*experiments[i]->plant.environment);
      for (std::size_t k = 0; k < kAllSensorReadings.size(); ++k) {
        const std::size_t slot = i * kAllSensorReadings.size() + k;
        std::size_t ex = i;
        if (kAllSensorReadings[k] != own) {
          ex = experiments.size();
          experiments.push_back(std::make_shared<const Experiment>(
              with_sensor_reading(*experiments[i], kAllSensorReadings[k])));
        }
        jobs.push_back({ex, s.points_per_task.front(), s.model_error_percent.front(), slot});
      }
    }
  }
  r.cases.resize(main_jobs);
  // One case a thread at a time; the progress calls are serialised by analysis::parallel_for.
  analysis::ParallelProgress on_done;
  if (progress)
    on_done = [&](std::size_t d, std::size_t n) {
      progress(static_cast<int>(d), static_cast<int>(n));
    };
  analysis::parallel_for(
      jobs.size(), threads,
      [&](std::size_t j) {
        const Job& jb = jobs[j];
        // The scenario's own reading in the comparison is its first main case.
        const bool copy = jb.comparison && jb.experiment < s.scenario_files.size();
        if (copy) return;
        CaseResult c =
            analyse_case(*experiments[jb.experiment], s, r.k_e_scan_N_m, jb.point, jb.err);
        if (jb.comparison) {
          c.scenario_reading = false;
          r.reading_comparison[*jb.comparison] = std::move(c);
        } else {
          r.cases[j] = std::move(c);
        }
      },
      1, on_done);
  for (std::size_t j = main_jobs; j < jobs.size(); ++j) {
    const Job& jb = jobs[j];
    if (jb.experiment >= s.scenario_files.size()) continue;
    // The first main case of scenario jb.experiment: point_per_task[0], model error [0].
    const std::size_t per_scenario = s.points_per_task.size() * s.model_error_percent.size();
    r.reading_comparison[*jb.comparison] = r.cases[jb.experiment * per_scenario];
  }
  return r;
}

}  // namespace puma::gain_margins
