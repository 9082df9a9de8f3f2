#include "report.hpp"

#include "sensor_reading.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "markdown_table.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::gain_margins {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: +inf is written as the string "inf", NaN as null.
Json num(double x) {
  if (std::isnan(x)) return nullptr;
  if (std::isinf(x)) return x > 0 ? Json("inf") : Json("-inf");
  return x;
}

Json complex_list(const std::vector<std::complex<double>>& v) {
  Json a = Json::array();
  for (const auto& c : v) a.push_back(Json::array({num(c.real()), num(c.imag())}));
  return a;
}

// A value of the tables: `x` in the format `f`, or "inf", "-inf" or "n/a" (no result) alone.
std::string shown(fmt::format_string<double> f, double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "n/a";
  return fmt::format(f, double{x});  // an rvalue, as format_string<double> expects
}

std::string timing_name(double T) { return T > 0 ? shown("{:g} ms", T * 1e3) : "continuous"; }

double db(double factor) { return 20 * std::log10(factor); }

Json run_json(const ConfirmationRun& r) {
  return Json{{"k_e_N_m", num(r.k_e_N_m)},
              {"sample_period_s", num(r.sample_period_s)},
              {"predicted_stable", r.predicted_stable},
              {"predicted_growth_rate_per_s", num(r.predicted_growth_rate_s)},
              {"simulated_stable", r.simulated_stable},
              {"fitted_growth_rate_per_s", num(r.fitted_growth_rate_s)},
              {"status", r.status},
              {"end_time_s", num(r.end_time_s)},
              {"max_force_error_N", num(r.max_force_error_N)},
              {"final_window_force_error_N", num(r.final_force_error_N)}};
}

const CaseResult* nominal_case(const SweepResult& s, const std::string& scenario, int point) {
  for (const auto& c : s.cases)
    if (c.scenario == scenario && c.point == point && c.model_error_percent == 0) return &c;
  return nullptr;
}

Json case_json(const CaseResult& c) {
  Json o;
  o["scenario"] = c.scenario;
  o["controller"] = c.controller;
  o["pseudo_inverse"] = c.pseudo_inverse;
  o["sensor_reading"] = to_string(c.reading);
  o["scenario_reading"] = c.scenario_reading;
  o["task_point"] = c.point;
  o["t0_s"] = num(c.t0_s);
  o["model_error_percent"] = num(c.model_error_percent);
  o["equilibrium_found"] = c.equilibrium_found;
  if (!c.equilibrium_found) {
    o["failure"] = c.failure;
    return o;
  }
  o["q_rad"] = std::vector<double>(c.q_rad.data(), c.q_rad.data() + 6);
  o["force_integral_N_s"] = num(c.z_N_s);
  o["bracket_N"] = num(c.bracket_N);
  o["Lambda_nn_kg"] = num(c.Lambda_nn_kg);
  o["mobility_per_kg"] = num(c.mobility_per_kg);
  o["mobility_inertia_weighted_per_kg"] = num(c.mobility_weighted_per_kg);
  o["eigenvalues_continuous"] = complex_list(c.eigenvalues);
  Json loops = Json::array();
  for (const LoopResult& l : c.loops) {
    loops.push_back(Json{{"sample_period_s", num(l.sample_period_s)},
                         {"stable", l.stability.stable},
                         {"growth_rate_per_s", num(l.stability.growth_rate_s)},
                         {"dominant_frequency_rad_s", num(l.stability.dominant_frequency_rad_s)},
                         {"gain_margin_upper", num(l.margins.gain_margin_upper)},
                         {"gain_margin_upper_rad_s", num(l.margins.phase_crossover_upper_rad_s)},
                         {"gain_margin_lower", num(l.margins.gain_margin_lower)},
                         {"gain_margin_lower_rad_s", num(l.margins.phase_crossover_lower_rad_s)},
                         {"phase_margin_deg", num(l.margins.phase_margin_deg)},
                         {"gain_crossover_rad_s", num(l.margins.gain_crossover_rad_s)},
                         {"kappa_boundary_upper", num(l.kappa.upper)},
                         {"kappa_boundary_lower", num(l.kappa.lower)}});
  }
  o["force_loop"] = loops;
  Json red = Json::array();
  for (const ReducedModel& m : c.reduced) {
    Json poly = Json::array();
    for (double a : m.polynomial) poly.push_back(num(a));
    red.push_back(Json{{"model", m.name},
                       {"mass_kg", num(m.mass_kg)},
                       {"sensor_reading", to_string(m.reading)},
                       {"polynomial_s3_s2_s1_s0", poly},
                       {"routh_stable", m.routh.stable},
                       {"hurwitz_margin", num(m.routh.hurwitz_margin)},
                       {"max_stable_K_fi", num(m.routh.max_stable_K_fi)},
                       {"min_stable_K_fv", num(m.routh.min_stable_K_fv)},
                       {"min_stable_K_f", num(m.routh.min_stable_K_f)},
                       {"max_stable_mass_kg", num(m.routh.max_stable_mass_kg)},
                       {"min_stable_k_e_N_m", num(m.routh.min_stable_k_e_N_m)},
                       {"max_stable_k_e_N_m", num(m.routh.max_stable_k_e_N_m)},
                       {"kappa_lower", num(m.routh.kappa_lower)},
                       {"kappa_upper", num(m.routh.kappa_upper)},
                       {"roots", complex_list(m.roots)},
                       {"worst_relative_root_mismatch_to_full", num(m.worst_root_mismatch)}});
  }
  o["reduced_point_mass"] = red;
  o["full_model_min_stable_K_fv"] = num(c.min_stable_K_fv);
  o["full_model_max_stable_K_fi"] = num(c.max_stable_K_fi);
  Json ke = Json::array();
  for (const KeInterval& k : c.k_e) {
    ke.push_back(Json{{"sample_period_s", num(k.sample_period_s)},
                      {"thesis_k_e_stable", k.thesis_stable},
                      {"lower_N_m", num(k.lower_N_m)},
                      {"lower_bounded", k.lower_bounded},
                      {"upper_N_m", num(k.upper_N_m)},
                      {"upper_bounded", k.upper_bounded},
                      {"scan_stable", k.scan_stable}});
  }
  o["k_e_stable_interval"] = ke;
  o["position_loop"] =
      Json{{"slowest_rate_per_s", num(c.position.slowest_rate_s)},
           {"min_damping", num(c.position.min_damping)},
           {"least_damped_natural_frequency_rad_s", num(c.position.natural_frequency_rad_s)},
           {"max_stable_sample_period_s", num(c.position.max_stable_sample_period_s)},
           {"growth_rate_per_sample_period_per_s", c.position.growth_per_sample_period}};
  return o;
}

// The cases in their order, each as case_json writes it.
Json cases_json(const std::vector<CaseResult>& cases) {
  Json out = Json::array();
  for (const CaseResult& c : cases) out.push_back(case_json(c));
  return out;
}

const char* const kReadingPolynomials =
    "p(s) per sensor reading (J^T F_e compensated): rigid_surface m s^3 + K_fv s^2 + K_f k_e s + "
    "K_fi k_e; moving_mass_penetration (m + M_e) s^3 + (K_fv + B_e) s^2 + K_f k_e s + K_fi k_e; "
    "moving_mass_interaction_force ((1.85)) (m + K_f M_e) s^3 + (K_fv + K_f B_e + K_fi M_e) s^2 + "
    "(K_f k_e + K_fi B_e) s + K_fi k_e. Routh: a1 a2 > a0 a3 (all a_i > 0); `max m` is the "
    "largest stable robot-side mass, `kappa low` the gain factor on (K_f, K_fv, K_fi) at the "
    "boundary.\n\n";

std::string interval_text(const KeInterval& k) {
  if (!k.thesis_stable) return "unstable at thesis k_e";
  return (k.lower_bounded ? shown("{:.4g}", k.lower_N_m)
                          : std::string("<") + shown("{:.0e}", k.lower_N_m)) +
         " … " +
         (k.upper_bounded ? shown("{:.4g}", k.upper_N_m)
                          : std::string(">") + shown("{:.0e}", k.upper_N_m));
}

// The first case of every scenario under each reading: the full model (continuous, and the first
// T_s of at least 1 ms) and its point mass (1/mu for DNL, Lambda_nn for Passive).
void reading_comparison_markdown(std::ostringstream& o, const SweepResult& s) {
  if (s.reading_comparison.empty()) return;
  std::size_t t1 = 0;  // index in loops / k_e of the first T_s >= 1 ms (0: none)
  for (std::size_t i = 0; i < s.settings.sample_periods_s.size(); ++i) {
    if (s.settings.sample_periods_s[i] >= 1e-3 - 1e-12) {
      t1 = i + 1;
      break;
    }
  }
  const std::string t1_name =
      t1 > 0 ? timing_name(s.settings.sample_periods_s[t1 - 1]) : std::string("sampled");
  o << "\n## Sensor readings side by side (thesis gains, task point "
    << s.reading_comparison.front().point << ", model error "
    << significant(s.reading_comparison.front().model_error_percent, 6) << " %)\n\n"
    << "Each scenario under the three readings lib/puma560/sim simulates, its other settings "
       "unchanged; "
       "`*` marks the reading the scenario file uses. Full model: continuous stability, "
       "gain-reduction margin, phase margin and the stable k_e interval, then the same at "
    << t1_name << "; point mass: m = 1/mu (DNL) or Lambda_nn (Passive).\n\n"
    << "| scenario | reading | stable | growth 1/s | GM low (dB) | PM deg | stable k_e | "
    << t1_name << ": stable k_e | point mass m kg | p(s) | max m kg | kappa low |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseResult& c : s.reading_comparison) {
    const std::string reading = to_string(c.reading) + (c.scenario_reading ? " *" : "");
    if (!c.equilibrium_found) {
      o << "| " << c.scenario << " | " << reading << " | no equilibrium: " << c.failure
        << " ||||||||||\n";
      continue;
    }
    const LoopResult& l = c.loops.front();
    o << "| " << c.scenario << " | " << reading << " | " << (l.stability.stable ? "yes" : "**no**")
      << " | " << shown("{:.3g}", l.stability.growth_rate_s) << " | "
      << (l.margins.gain_margin_lower > 0 ? shown("{:.1f}", db(l.margins.gain_margin_lower))
                                          : std::string("none"))
      << " | " << shown("{:.1f}", l.margins.phase_margin_deg) << " | "
      << (c.k_e.empty() ? std::string("n/a") : interval_text(c.k_e.front())) << " | "
      << (t1 > 0 && t1 < c.k_e.size() ? interval_text(c.k_e[t1]) : std::string("n/a")) << " | ";
    const ReducedModel* m = nullptr;
    for (const ReducedModel& r : c.reduced)
      if (r.name == (c.controller == "passive_pid" ? "Lambda_nn" : "mobility")) m = &r;
    if (m == nullptr) {
      o << "n/a |||\n";
      continue;
    }
    std::string poly;
    for (std::size_t i = 0; i < m->polynomial.size(); ++i)
      poly += (i ? ", " : "") + shown("{:.4g}", m->polynomial[i]);
    o << shown("{:.4g}", m->mass_kg) << " | " << poly << " | "
      << shown("{:.4g}", m->routh.max_stable_mass_kg) << " | "
      << shown("{:.4g}", m->routh.kappa_lower) << " |\n";
  }
}

}  // namespace

std::string report_json(const Report& r) {
  const SweepResult& s = r.sweep;
  Json j;
  j["format"] = "puma560-gain-margins/1";
  Json st;
  st["scenarios"] = s.settings.scenario_files.size();
  st["task_points"] = s.settings.points_per_task;
  st["model_error_percent"] = s.settings.model_error_percent;
  st["sample_periods_s"] = s.settings.sample_periods_s;
  st["k_e_scan_N_m"] = s.k_e_scan_N_m;
  st["thesis_k_e_N_m"] = s.settings.thesis_k_e_N_m;
  st["bisection_steps"] = s.settings.bisection_steps;
  st["assumptions"] =
      "linearisation of lib/puma560/control/hybrid_controller and lib/puma560/sim/plant about the "
      "contact "
      "equilibrium "
      "(frozen reference, bilateral contact, q_dot = 0), under the sensor reading the scenario "
      "simulates (rigid surface, moving mass read as k_e delta, or moving mass read by (1.85), "
      "whose acceleration-dependent reading is solved with the law as lib/puma560/sim does); "
      "sampled: "
      "controller torque and integrator "
      "rate "
      "from the state at t_k, held (ZOH, no delay), forward-Euler integral, measured force and "
      "velocity "
      "at t_k; gain margins multiply the whole bracket (3.28) (K_f, K_fv, K_fi together)";
  j["settings"] = st;
  j["dnl_position_loop_zoh_limit_closed_form_s"] = num(r.dnl_zoh_limit_closed_form_s);
  j["cases"] = cases_json(s.cases);
  // The first case of every scenario under each of the three sensor readings (the scenario's
  // own one flagged scenario_reading).
  j["sensor_reading_comparison"] = cases_json(s.reading_comparison);
  Json conf = Json::array();
  for (const BoundaryConfirmation& b : r.confirmations) {
    conf.push_back(Json{{"scenario", b.scenario},
                        {"task_point", b.point},
                        {"t0_s", num(b.t0_s)},
                        {"model_error_percent", num(b.model_error_percent)},
                        {"sample_period_s", num(b.sample_period_s)},
                        {"end", b.end},
                        {"boundary_k_e_N_m", num(b.boundary_k_e_N_m)},
                        {"inside", run_json(b.inside)},
                        {"outside", run_json(b.outside)},
                        {"confirmed", b.confirmed}});
  }
  j["boundary_confirmations"] = conf;
  Json mc = Json::array();
  for (const ModelCheck& m : r.model_checks)
    mc.push_back(Json{{"scenario", m.scenario},
                      {"task_point", m.point},
                      {"t0_s", num(m.t0_s)},
                      {"run", run_json(m.run)}});
  j["model_checks"] = mc;
  return j.dump(1) + "\n";
}

std::string report_markdown(const Report& r) {
  const SweepResult& s = r.sweep;
  std::ostringstream o;
  o << "# gain_margins: the force loop's stability boundary\n\n"
    << "Thesis gains K_f = 100, K_fv = 500, K_fi = 100, k_e = "
    << significant(s.settings.thesis_k_e_N_m, 6)
    << " N/m. Gain margins multiply the whole bracket (3.28); `upper` = factor that can be added, "
       "`lower` = factor the gain "
       "can be reduced to (dB). Sampled = ZOH, controller sampled every T_s. Derivation: "
       "proofs/gain_margins.md.\n\n";
  o << "## Thesis gains, per case\n\n"
    << "| scenario | reading | point | error % | Lambda_nn kg | mu 1/kg | timing | stable | growth "
       "1/s | GM up (dB) | GM low (dB) | PM deg | kappa up/low (eig) | stable k_e [N/m] |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseResult& c : s.cases) {
    if (!c.equilibrium_found) {
      o << "| " << c.scenario << " | " << to_string(c.reading) << " | " << c.point << " | "
        << significant(c.model_error_percent, 6) << " | no equilibrium: " << c.failure
        << " |||||||||\n";
      continue;
    }
    for (std::size_t i = 0; i < c.loops.size(); ++i) {
      const LoopResult& l = c.loops[i];
      const KeInterval& k = c.k_e[i];
      const std::string interval = interval_text(k);
      o << "| " << c.scenario << " | " << to_string(c.reading) << " | " << c.point << " | "
        << significant(c.model_error_percent, 6) << " | " << shown("{:.3g}", c.Lambda_nn_kg)
        << " | "
        << shown("{:.3g}",
                 c.pseudo_inverse == "euclidean" ? c.mobility_per_kg : c.mobility_weighted_per_kg)
        << " | " << timing_name(l.sample_period_s) << " | "
        << (l.stability.stable ? "yes" : "**no**") << " | "
        << shown("{:.3g}", l.stability.growth_rate_s) << " | "
        << shown("{:.1f}", db(l.margins.gain_margin_upper)) << " | "
        << (l.margins.gain_margin_lower > 0 ? shown("{:.1f}", db(l.margins.gain_margin_lower))
                                            : std::string("none"))
        << " | " << shown("{:.1f}", l.margins.phase_margin_deg) << " | "
        << shown("{:.4g}", l.kappa.upper) << " / " << shown("{:.4g}", l.kappa.lower) << " | "
        << interval << " |\n";
    }
  }
  o << "\n## Reduced point-mass loops against the full linearisation (model error 0)\n\n"
    << kReadingPolynomials;
  analysis::MarkdownTable reduced({"scenario", "point", "model", "reading", "m kg", "Routh stable",
                                   "max m kg", "max K_fi", "min K_fv", "kappa low",
                                   "full: min K_fv", "full: max K_fi", "worst root mismatch"});
  for (const CaseResult& c : s.cases) {
    if (!c.equilibrium_found || c.model_error_percent != 0) continue;
    for (const ReducedModel& m : c.reduced)
      reduced.add_row({c.scenario, std::to_string(c.point), m.name, to_string(m.reading),
                       shown("{:.4g}", m.mass_kg), m.routh.stable ? "yes" : "no",
                       shown("{:.4g}", m.routh.max_stable_mass_kg),
                       shown("{:.4g}", m.routh.max_stable_K_fi),
                       shown("{:.4g}", m.routh.min_stable_K_fv),
                       shown("{:.4g}", m.routh.kappa_lower), shown("{:.4g}", c.min_stable_K_fv),
                       shown("{:.4g}", c.max_stable_K_fi), shown("{:.2g}", m.worst_root_mismatch)});
  }
  o << reduced.str();
  reading_comparison_markdown(o, s);
  o << "\n## Position loop in free motion at the task points (model error 0)\n\n";
  analysis::MarkdownTable position({"scenario", "point", "slowest rate 1/s", "min damping",
                                    "its omega_n rad/s", "max stable T_s"});
  for (const CaseResult& c : s.cases) {
    if (!c.equilibrium_found || c.model_error_percent != 0) continue;
    position.add_row({c.scenario, std::to_string(c.point),
                      shown("{:.4g}", c.position.slowest_rate_s),
                      shown("{:.4f}", c.position.min_damping),
                      shown("{:.4g}", c.position.natural_frequency_rad_s),
                      shown("{:.4g} ms", c.position.max_stable_sample_period_s * 1e3)});
  }
  o << position.str();
  o << "\nDNL closed form: T_s < 2 K_v / K_p = "
    << shown("{:.4g} ms", r.dnl_zoh_limit_closed_form_s * 1e3) << ".\n";
  o << "\n## Boundary confirmations by the full robot simulation\n\n";
  analysis::MarkdownTable confirmations({"scenario", "point", "timing", "end", "k_e* N/m",
                                         "inside k_e: predicted / fitted growth 1/s, verdict",
                                         "outside k_e: predicted / fitted, verdict", "confirmed"});
  auto run_cell = [](const ConfirmationRun& x) {
    return shown("{:.4g}", x.k_e_N_m) + ": " + shown("{:.3g}", x.predicted_growth_rate_s) + " / " +
           shown("{:.3g}", x.fitted_growth_rate_s) + ", " +
           (x.simulated_stable ? "stable" : "unstable") + " (" + x.status + ")";
  };
  for (const BoundaryConfirmation& b : r.confirmations)
    confirmations.add_row({b.scenario, std::to_string(b.point), timing_name(b.sample_period_s),
                           b.end, shown("{:.4g}", b.boundary_k_e_N_m), run_cell(b.inside),
                           run_cell(b.outside), b.confirmed ? "yes" : "**no**"});
  o << confirmations.str();
  analysis::MarkdownTable checks(
      {"scenario", "point", "timing", "predicted growth 1/s", "fitted growth 1/s", "status"});
  for (const ModelCheck& m : r.model_checks)
    checks.add_row({m.scenario, std::to_string(m.point), timing_name(m.run.sample_period_s),
                    shown("{:.3g}", m.run.predicted_growth_rate_s),
                    shown("{:.3g}", m.run.fitted_growth_rate_s), m.run.status});
  o << "\n## Model checks (thesis gains and k_e, full robot simulation vs linearisation)\n\n"
    << checks.str();
  return o.str();
}

std::string summary_text(const Report& r) {
  const SweepResult& s = r.sweep;
  std::ostringstream o;
  o << "gain_margins: force loop (3.28), K_f 100, K_fv 500, K_fi 100, k_e "
    << significant(s.settings.thesis_k_e_N_m, 6)
    << " N/m, task point 0 (contact onset), exact model\n";
  o << "  scenario                          cont: GM low  PM    | largest stable k_e [N/m] per "
       "T_s:";
  for (double T : s.settings.sample_periods_s) o << " " << shown("{:g}", T * 1e3) << "ms";
  o << "\n";
  for (const CaseResult& c : s.cases) {
    if (c.point != 0 || c.model_error_percent != 0) continue;
    if (!c.equilibrium_found) {
      o << fmt::format("  {:<33} no equilibrium\n", c.scenario);
      continue;
    }
    const LoopResult& l = c.loops.front();
    o << fmt::format("  {:<33} {} {:>7} {:>6} |", c.scenario, l.stability.stable ? "    " : "UNST",
                     l.margins.gain_margin_lower > 0
                         ? shown("{:.1f}dB", db(l.margins.gain_margin_lower))
                         : "none",
                     shown("{:.0f}", l.margins.phase_margin_deg));
    for (std::size_t i = 1; i < c.k_e.size(); ++i) {
      const KeInterval& k = c.k_e[i];
      o << " "
        << (k.thesis_stable ? (k.upper_bounded ? shown("{:.3g}", k.upper_N_m)
                                               : ">" + shown("{:.0e}", k.upper_N_m))
                            : "unst");
    }
    o << "\n";
  }
  for (const CaseResult& c : s.cases) {
    if (c.point != 0 || c.model_error_percent != 0 || !c.equilibrium_found) continue;
    for (const ReducedModel& m : c.reduced) {
      if (m.name != (c.controller == "passive_pid" ? "Lambda_nn" : "mobility")) continue;
      o << "  Routh (point mass m = " << shown("{:.3g}", m.mass_kg) << " kg, " << c.scenario << ", "
        << to_string(m.reading) << "): stable iff m < "
        << shown("{:.4g}", m.routh.max_stable_mass_kg) << " kg, K_fi < "
        << shown("{:.4g}", m.routh.max_stable_K_fi) << "; full model: K_fv > "
        << shown("{:.3g}", c.min_stable_K_fv) << ", K_fi < " << shown("{:.4g}", c.max_stable_K_fi)
        << "\n";
    }
  }
  for (std::size_t i = 0; i < s.reading_comparison.size(); ++i) {
    const CaseResult& c = s.reading_comparison[i];
    const bool first = i == 0 || s.reading_comparison[i - 1].scenario != c.scenario;
    if (first) o << "  readings, " << c.scenario << " (continuous: GM low):";
    o << " " << to_string(c.reading) << (c.scenario_reading ? "*" : "") << " ";
    if (!c.equilibrium_found) {
      o << "no equilibrium";
    } else {
      const LoopResult& l = c.loops.front();
      o << (l.stability.stable ? "" : "UNST ")
        << (l.margins.gain_margin_lower > 0 ? shown("{:.1f}dB", db(l.margins.gain_margin_lower))
                                            : std::string("none"));
    }
    const bool last =
        i + 1 == s.reading_comparison.size() || s.reading_comparison[i + 1].scenario != c.scenario;
    o << (last ? "\n" : ";");
  }
  int confirmed = 0;
  for (const auto& b : r.confirmations) confirmed += b.confirmed ? 1 : 0;
  o << "  boundary confirmations by full-robot simulation: " << confirmed << " of "
    << r.confirmations.size() << "\n";
  o << "  position loop: DNL ZOH limit 2 K_v / K_p = "
    << shown("{:.4g}", r.dnl_zoh_limit_closed_form_s * 1e3) << " ms\n";
  (void)nominal_case;
  return o.str();
}

}  // namespace puma::gain_margins
