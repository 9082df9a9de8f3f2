// JSON, Markdown and the summary of the worst-case study (report.hpp).
#include "report.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_arrays.hpp"
#include "json_fields.hpp"
#include "markdown_table.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::worst_case {

// worst_case.json's "settings": the search settings (the scenario folder, --threads, the optional
// stages and the task list are not among them).
PUMA_JSON_FIELDS(StudyOptions, box_percents, min_inertia_ratio, sample_period_s, rate_factor,
                 box_evaluations, isres_evaluations, polish_evaluations, refine, seed,
                 position_budget_m, orientation_budget_rad)
namespace {

using analysis::json_array;
using nlohmann::ordered_json;

const TaskInfo& info_of(const StudyResult& r, const Problem& p) {
  for (const TaskInfo& t : r.tasks)
    if (t.task == p.task && t.law == p.law) return t;
  return r.tasks.front();
}

// The largest |delta| entries, as "name +50%".
std::string top_parameters(const Problem& p, int count) {
  const Eigen::VectorXd& d = p.optimum.delta.delta;
  std::vector<std::pair<double, int>> order;
  for (Eigen::Index k = 0; k < d.size(); ++k)
    order.emplace_back(-std::abs(d(k)), static_cast<int>(k));
  std::stable_sort(order.begin(), order.end());
  std::string s;
  for (int k = 0; k < count && k < static_cast<int>(order.size()); ++k) {
    const int j = order[static_cast<std::size_t>(k)].second;
    if (!s.empty()) s += ", ";
    s += p.parameter_names[static_cast<std::size_t>(j)] + " " + fmt::format("{:+.0f}", 100 * d(j)) +
         "%";
  }
  return s;
}

std::string units(const Problem& p) {
  if (p.law == "dnl") return p.orientation ? "rad/s^2" : "m/s^2";
  return p.orientation ? "rad/s" : "m/s";
}

// One entry per optimisation problem (task, law, box, state set, direction): the worst residual
// found by each stage, its state and parameter error, Ipopt's certificate and the gain check.
ordered_json problems_json(const StudyResult& r) {
  ordered_json probs = ordered_json::array();
  for (const Problem& p : r.problems) {
    const TaskInfo& t = info_of(r, p);
    const DeltaOptimum& d = p.optimum.delta;
    ordered_json delta = ordered_json::object();
    for (Eigen::Index k = 0; k < d.delta.size(); ++k)
      delta[p.parameter_names[static_cast<std::size_t>(k)]] = d.delta(k);
    probs.push_back(
        {{"task", p.task},
         {"law", p.law},
         {"box_percent", p.box_percent},
         {"state_set", p.state_set},
         {"direction", p.direction_name},
         {"residual_units", units(p)},
         {"worst_residual", d.f},
         {"linear_bound_frozen_matrix", d.linear_bound},
         {"after_alternation", d.after_alternation},
         {"after_isres", d.after_global},
         {"after_slsqp", d.after_polish},
         {"evaluations", d.evaluations},
         {"state_evaluations", p.optimum.state_evaluations},
         {"inertia_ratio", d.inertia_ratio},
         {"constraint_active", d.constraint_active},
         {"physically_consistent", p.physically_consistent},
         {"consistency_message", p.consistency_message},
         {"state",
          {{"t_s", p.optimum.state.t_s},
           {"q_rad", json_array(p.optimum.state.q_rad(t.free_joints))},
           {"qd_rad_s", json_array(p.optimum.state.qd_rad_s(t.free_joints))},
           {"qdd_rad_s2", json_array(p.optimum.state.qdd_rad_s2(t.free_joints))}}},
         {"delta", delta},
         {"ipopt",
          {{"ran", p.ipopt.ran},
           {"certified", p.ipopt.solved},
           {"status", p.ipopt.status},
           {"failure_reason", p.ipopt.failure_reason},
           {"iterations", p.ipopt.iterations},
           {"attempts", p.ipopt.attempts},
           {"worst_residual", p.ipopt.f},
           {"relative_gap_to_nlopt", p.ipopt_relative_gap},
           {"improved_worst_case", p.improved_by_ipopt},
           {"nlopt_worst_residual", p.improved_by_ipopt ? p.nlopt_worst_residual : d.f},
           {"ipopt_kkt_error", p.ipopt.ipopt_kkt_error},
           {"lifted_kkt_residual", p.ipopt.kkt_residual()},
           {"lifted_stationarity", p.ipopt.stationarity},
           {"lifted_complementarity", p.ipopt.complementarity},
           {"lifted_primal_infeasibility", p.ipopt.primal_infeasibility},
           {"original_kkt_residual_relative", p.ipopt.original.residual},
           {"original_infeasibility", p.ipopt.original_infeasibility},
           {"original_constraint_multiplier", p.ipopt.original.constraint_multiplier},
           {"original_multiplier_min_eigenvalue_before_projection",
            p.ipopt.original.multiplier_min_eigenvalue},
           {"original_active_eigenvalues", p.ipopt.original.active_eigenvalues},
           {"original_multiplier_eigenvectors", p.ipopt.original.multiplier_eigenvectors},
           {"original_at_bounds", p.ipopt.original.at_bounds},
           {"original_free_components", p.ipopt.original.free_components}}},
         {"thesis_gain", p.gain},
         {"steady_state_error", p.steady_error},
         {"budget", p.budget},
         {"required_gain_3_27", p.required_gain},
         {"thesis_gain_sufficient", p.gain_sufficient}});
  }
  return probs;
}

// One entry per closed-loop cross-check: the simulated error against the rigorous bound and the
// prediction from the desired trajectory.
ordered_json simulations_json(const StudyResult& r) {
  ordered_json sims = ordered_json::array();
  for (const SimulationCheck& s : r.simulations) {
    const CrossCheck& c = s.result;
    auto largest = [](const std::vector<double>& v) {
      double m = 0;
      for (double x : v) m = std::max(m, x);
      return m;
    };
    ordered_json sim = {
        {"task", s.task},
        {"law", s.law},
        {"box_percent", s.box_percent},
        {"delta_of_direction", s.direction_name},
        {"status", c.status},
        {"end_time_s", c.end_time_s},
        {"samples", c.samples},
        {"max_abs_error", c.max_abs_error},
        {"rigorous_bound", c.rigorous_bound},
        {"ratio_simulated_to_rigorous_bound", c.ratio_to_bound},
        {"largest_ratio_simulated_to_rigorous_bound", largest(c.ratio_to_bound)},
        {"within_rigorous_bound", c.within_rigorous_bound},
        {"bound_kind",
         s.law == "dnl"
             ? "||h||_1 sup|f_i| along the simulated run (+ frame-rotation and initial terms)"
             : "comparison lemma on sqrt(r^T A_hat r) along the simulated run, then e_d + Lambda e "
               "= -P J r"},
        {"bound_is_rigorous", c.rigorous},
        {"initial_condition_term", c.initial_term},
        {"compliance_frame_rate_max_rad_s", c.frame_rate_max},
        {"sup_residual_actual", c.sup_residual_actual}};
    if (s.law == "dnl") {
      sim["error_dynamics_identity_residual_relative"] = c.identity_residual;
    } else {
      sim["sup_quasi_static_residual_actual"] = c.sup_quasi_static_actual;
      sim["rho_max"] = c.rho_max;
      sim["rho_bar_max"] = c.rho_bar_max;
      sim["mu_min_1_s"] = c.mu_min;
      sim["comparison_lemma_holds"] = c.comparison_holds;
    }
    sim["sup_residual_desired"] = c.sup_residual_desired;
    sim["predicted_from_desired"] = c.predicted_from_desired;
    sim["actual_over_desired_sup_residual"] = c.actual_over_desired;
    sim["largest_actual_over_desired"] = largest(c.actual_over_desired);
    sim["largest_ratio_simulated_to_predicted_from_desired"] = [&] {
      double m = 0;
      for (std::size_t i = 0; i < c.max_abs_error.size(); ++i)
        if (c.predicted_from_desired[i] > 0)
          m = std::max(m, c.max_abs_error[i] / c.predicted_from_desired[i]);
      return m;
    }();
    sim["bound_from_worst_case"] = s.worst_case_bound;
    sims.push_back(sim);
  }
  return sims;
}

}  // namespace

std::string study_json(const StudyResult& r) {
  const StudyOptions& o = r.options;
  ordered_json j;
  j["format"] = "puma560-worst-case/1";
  j["settings"] = o;
  ordered_json tasks = ordered_json::array();
  for (const TaskInfo& t : r.tasks) {
    tasks.push_back({{"task", t.task},
                     {"law", t.law},
                     {"scenario", t.scenario},
                     {"free_joints_1based",
                      [&] {
                        std::vector<int> v;
                        for (int k : t.free_joints) v.push_back(k + 1);
                        return v;
                      }()},
                     {"trajectory_samples", t.samples},
                     {"active_parameters", t.active_parameters},
                     {"zero_parameters", t.zero_parameters},
                     {"gains", t.gains},
                     {"damping", t.damping},
                     {"kp_times_impulse_l1", t.impulse_l1_times_gain},
                     {"box_q_lower_rad", json_array(t.q_lower)},
                     {"box_q_upper_rad", json_array(t.q_upper)},
                     {"box_qd_max_rad_s", json_array(t.qd_max)},
                     {"box_qdd_max_rad_s2", json_array(t.qdd_max)}});
  }
  j["tasks"] = tasks;
  j["problems"] = problems_json(r);
  j["simulations"] = simulations_json(r);
  j["verdicts"] = verdicts(r);
  return j.dump(2) + "\n";
}

std::string verdicts(const StudyResult& r) {
  std::ostringstream s;
  for (const TaskInfo& t : r.tasks) {
    for (const std::string set : {"trajectory", "box"}) {
      bool any = false;
      std::string line = t.task + " " + t.law + " (" + set + "): ";
      std::string parts;
      for (double x : r.options.box_percents) {
        double worst_ratio = 0;
        std::string dir;
        double req = 0;
        for (const Problem& p : r.problems) {
          if (p.task != t.task || p.law != t.law || p.state_set != set || p.box_percent != x)
            continue;
          any = true;
          if (p.required_gain / p.gain > worst_ratio) {
            worst_ratio = p.required_gain / p.gain;
            dir = p.direction_name;
            req = p.required_gain;
          }
        }
        if (!parts.empty()) parts += "; ";
        parts += fixed(x, 0) + " %: " + (worst_ratio <= 1 ? "enough" : "NOT enough") + " (needs " +
                 significant(req, 3) + " on " + dir + ", " + significant(worst_ratio, 2) + "x)";
      }
      if (!any) continue;
      const std::string gain = t.law == "dnl" ? "K_p = " + fixed(t.gains[0], 0)
                                              : "Lambda = " + fixed(t.gains[0], 0) +
                                                    " (K_D = " + fixed(t.damping[0], 0) + ")";
      s << line << gain << ": " << parts << "\n";
    }
  }
  return s.str();
}

std::string study_markdown(const StudyResult& r) {
  std::ostringstream s;
  s << "# worst_case: model error against the thesis' gains\n\n";
  s << "Residual f of (3.25) (DNL, m/s² or rad/s²) and its passive analogue (m/s or rad/s), worst "
       "|f_i| over "
       "|δ_k| ≤ x (nonzero parameters; Â ⪰ "
    << significant(r.options.min_inertia_ratio, 6)
    << " A), steady error |f|/gain, "
       "the gain (3.27) needs for 1 mm / 0.1°, and Ipopt's confirmation.\n\n";
  s << "## Verdicts\n\n```\n" << verdicts(r) << "```\n\n";
  s << "## Worst cases\n\n";
  analysis::MarkdownTable worst({"task", "law", "x %", "states", "direction", "worst f",
                                 "linear bound", "steady error", "required gain", "thesis gain",
                                 "enough", "Ipopt f (gap)", "KKT", "ρ(Â)", "consistent", "t (s)",
                                 "largest δ"});
  for (const Problem& p : r.problems) {
    const DeltaOptimum& d = p.optimum.delta;
    worst.add_row({p.task, p.law, fixed(p.box_percent, 0), p.state_set, p.direction_name,
                   significant(d.f, 4) + " " + units(p), significant(d.linear_bound, 4),
                   significant(p.steady_error, 3) + (p.orientation ? " rad" : " m"),
                   significant(p.required_gain, 3), fixed(p.gain, 0),
                   p.gain_sufficient ? "yes" : "**no**",
                   significant(p.ipopt.f, 4) + " (" + scientific(p.ipopt_relative_gap, 1) + ")",
                   p.ipopt.solved ? scientific(p.ipopt.original.residual, 1)
                                  : "**" + p.ipopt.failure_reason + "**",
                   fixed(d.inertia_ratio, 3), p.physically_consistent ? "yes" : "no",
                   fixed(p.optimum.state.t_s, 2), top_parameters(p, 3)});
  }
  s << worst.str();
  s << "\n## Simulation cross-check (free phase, worst-case δ)\n\n";
  s << "Rigorous: DNL |e_i| <= c_0 + ||h||_1 sup|f_i| (+ frame-rotation term), f at the simulated "
       "states; passive via the "
       "comparison lemma on sqrt(rᵀÂr). Prediction: the same from the desired-trajectory samples "
       "(passive: quasi-static).\n\n";
  // The |.| of a header cell escaped: an unescaped pipe would split the cell (GFM).
  analysis::MarkdownTable simulations(
      {"task", "law", "x %", "δ of", "status", "max simulated \\|e_i\\|", "rigorous bound", "ratio",
       "within", "predicted (desired)", "sup\\|f\\| actual / desired"});
  for (const SimulationCheck& c : r.simulations) {
    std::string e, b, q;
    double ratio = 0, excess = 0;
    for (std::size_t i = 0; i < c.result.max_abs_error.size(); ++i) {
      e += (i ? ", " : "") + significant(c.result.max_abs_error[i], 3);
      b += (i ? ", " : "") + significant(c.result.rigorous_bound[i], 3);
      q += (i ? ", " : "") + significant(c.result.predicted_from_desired[i], 3);
      ratio = std::max(ratio, c.result.ratio_to_bound[i]);
      excess = std::max(excess, c.result.actual_over_desired[i]);
    }
    simulations.add_row({c.task, c.law, fixed(c.box_percent, 0), c.direction_name, c.result.status,
                         e, b, fixed(ratio, 3), c.result.within_rigorous_bound ? "yes" : "**no**",
                         q, fixed(excess, 3)});
  }
  s << simulations.str();
  return s.str();
}

std::string study_summary(const StudyResult& r) {
  std::ostringstream s;
  s << "worst_case: worst model-error residual of (3.25) / passive analogue, required gains (3.27) "
       "for 1 mm / 0.1 deg\n";
  s << verdicts(r);
  int ipopt_ok = 0, count = 0, improved = 0;
  double worst_kkt = 0, worst_lifted = 0, worst_gap = 0, worst_drop = 0;
  std::map<std::string, int> failures;
  for (const Problem& p : r.problems) {
    if (!p.ipopt.ran) continue;
    ++count;
    if (!p.ipopt.solved) {
      ++failures[p.ipopt.failure_reason];
      continue;
    }
    ++ipopt_ok;
    improved += p.improved_by_ipopt ? 1 : 0;
    worst_kkt = std::max(worst_kkt, p.ipopt.original.residual);
    worst_lifted = std::max(worst_lifted, p.ipopt.kkt_residual());
    worst_gap = std::max(worst_gap, p.ipopt_relative_gap);
    worst_drop = std::min(worst_drop, p.ipopt_relative_gap);
  }
  s << "Ipopt (lifted smooth problem): " << ipopt_ok << "/" << count
    << " KKT-certified; largest original-space KKT residual " << scientific(worst_kkt, 1)
    << " (lifted " << scientific(worst_lifted, 1) << "); Ipopt/NLopt - 1 in ["
    << scientific(worst_drop, 1) << ", " << scientific(worst_gap, 1) << "], " << improved
    << " worst cases raised to Ipopt's point\n";
  for (const auto& [reason, k] : failures) s << "  not certified: " << k << " x " << reason << "\n";
  int within = 0;
  double lo = 1e300, hi = 0, excess = 0;
  for (const SimulationCheck& c : r.simulations) {
    within += c.result.within_rigorous_bound ? 1 : 0;
    for (std::size_t i = 0; i < c.result.ratio_to_bound.size(); ++i) {
      if (c.result.max_abs_error[i] < 1e-3 * c.result.rigorous_bound[i])
        continue;  // rows the delta does not excite
      lo = std::min(lo, c.result.ratio_to_bound[i]);
      hi = std::max(hi, c.result.ratio_to_bound[i]);
      excess = std::max(excess, c.result.actual_over_desired[i]);
    }
  }
  s << "Simulations: " << within << "/" << r.simulations.size()
    << " within the rigorous bound along the run (simulated/bound "
    << fixed(r.simulations.empty() ? 0 : lo, 3) << " .. " << fixed(hi, 3)
    << "); sup|f| actual/desired up to " << fixed(excess, 3) << "\n";
  return s.str();
}

}  // namespace puma::worst_case
