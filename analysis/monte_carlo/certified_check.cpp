// The worst draws against worst_case's certified bounds (certified_check.hpp).
#include "certified_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "program_options.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/output/printable.hpp"
#include "residual.hpp"
#include "states.hpp"

namespace puma::monte_carlo {
namespace {

using analysis::InputError;
using worst_case::ArmState;
using worst_case::ResidualAtState;
using worst_case::ResidualSetup;

constexpr double kRelativeSlack = 1e-9;  // rounding between two evaluations of one residual

// The states worst_case searched for one (task, law): its case-1 trajectory, each state's
// residual ready (the regressor matrix W computed once).
struct TaskStates {
  std::string task, law;
  ResidualSetup setup;
  std::vector<std::string> direction_names;
  std::vector<ArmState> states;
  std::vector<std::unique_ptr<ResidualAtState>> residuals;
};

std::unique_ptr<TaskStates> make_task_states(const std::string& task, const std::string& law,
                                             const std::filesystem::path& scenario_dir,
                                             double sample_period_s) {
  auto t = std::make_unique<TaskStates>();
  t->task = task;
  t->law = law;
  const Scenario s =
      load_scenario_file((scenario_dir / (task + "_" + law + "_case1.json")).string());
  const Experiment e = make_experiment(s);
  t->setup.truth = e.truth;
  t->setup.free_joints = e.plant.free_joints;
  t->setup.law = law == "dnl" ? worst_case::PositionLaw::dnl : worst_case::PositionLaw::passive;
  t->setup.active = worst_case::nonzero_parameters(e.truth);
  if (t->setup.law == worst_case::PositionLaw::passive) {
    const std::vector<double>& K_D = s.controller.gains.K_D;
    t->setup.K_D = Eigen::Map<const Eigen::VectorXd>(K_D.data(), Eigen::Index(K_D.size()));
  }
  t->direction_names = worst_case::direction_names(e.reference->space());
  t->states = worst_case::trajectory_states(e.truth.kinematics, t->setup.free_joints, *e.reference,
                                            e.initial_state.q_rad, s.simulation.end_time_s,
                                            sample_period_s);
  for (const ArmState& a : t->states)
    t->residuals.push_back(std::make_unique<ResidualAtState>(t->setup, a));
  return t;
}

std::string law_of(const Scenario& s) {
  if (s.controller.type == "dnl_pid") return "dnl";
  if (s.controller.type == "passive_pid") return "passive";
  return "";
}

// The draw's delta on worst_case's active parameters.
Eigen::VectorXd active_delta(const TaskStates& t, const Draw& d) {
  const ParameterVector full = random_relative_error(d.percent / 100.0, d.seed);
  Eigen::VectorXd delta(Eigen::Index(t.setup.active.size()));
  for (std::size_t j = 0; j < t.setup.active.size(); ++j)
    delta(Eigen::Index(j)) = full(t.setup.active[j]);
  return delta;
}

// Fills the residual sups, the inertia ratio and the verdict of `c` for draw `d`.
void check_draw(const TaskStates& t, const Draw& d, const WorstCaseBounds& b, DrawCheck& c) {
  const Eigen::VectorXd delta = active_delta(t, d);
  const std::size_t m = t.direction_names.size();
  std::vector<double> sup(m, 0.0);
  c.min_inertia_ratio = 1e300;
  for (const auto& r : t.residuals) {
    c.min_inertia_ratio = std::min(c.min_inertia_ratio, r->inertia_ratio(delta, nullptr));
    const Eigen::VectorXd f = r->residual(delta);
    for (const int i : r->state().rows)
      sup[std::size_t(i)] = std::max(sup[std::size_t(i)], std::abs(f(i)));
  }
  bool any_certified = false, violation = false;
  for (std::size_t i = 0; i < m; ++i) {
    DirectionCheck dc{.direction = t.direction_names[i], .sup_residual = sup[i]};
    for (const CertifiedBound& cb : b.bounds)
      if (cb.task == t.task && cb.law == t.law && cb.percent == d.percent &&
          cb.direction_index == int(i)) {
        dc.bound = cb.worst_residual;
        dc.certified = cb.certified;
      }
    dc.within = sup[i] <= dc.bound * (1 + kRelativeSlack);
    any_certified = any_certified || dc.certified;
    violation = violation || (dc.certified && !dc.within);
    c.directions.push_back(dc);
  }
  if (!any_certified)
    c.verdict = "no certified bound at this level";
  else if (c.min_inertia_ratio < b.min_inertia_ratio)
    c.verdict = "outside the certified set (inertia ratio below alpha)";
  else
    c.verdict = violation ? "violates a certified bound" : "within the certified bounds";
}

// The completed draw of (experiment, x) with the largest `metric`, or nullptr.
const Draw* worst_draw(const std::vector<Draw>& draws, const std::string& experiment, int percent,
                       double DrawMetrics::*metric, bool needs_settled) {
  const Draw* worst = nullptr;
  for (const Draw& d : draws) {
    if (d.experiment != experiment || d.percent != percent) continue;
    if (d.metrics.status != "completed" || (needs_settled && !d.metrics.settled_present)) continue;
    if (worst == nullptr || d.metrics.*metric > worst->metrics.*metric) worst = &d;
  }
  return worst;
}

}  // namespace

WorstCaseBounds read_worst_case(const std::filesystem::path& file) {
  const std::string name = "'" + printable(file.string()) + "'";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("--worst-case: cannot read " + name);
  std::ostringstream text;
  text << in.rdbuf();
  WorstCaseBounds b;
  b.loaded = true;
  b.file = file.string();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.at("format") != "puma560-worst-case/1")
      throw InputError("--worst-case " + name + ": key 'format': expected puma560-worst-case/1");
    b.min_inertia_ratio = j.at("settings").at("min_inertia_ratio").get<double>();
    b.sample_period_s = j.at("settings").at("sample_period_s").get<double>();
    for (const auto& p : j.at("problems")) {
      if (p.at("state_set") != "trajectory") continue;
      const double x = p.at("box_percent").get<double>();
      if (x != std::round(x)) continue;  // the study's levels are whole percents
      CertifiedBound cb{.task = p.at("task"),
                        .law = p.at("law"),
                        .direction = p.at("direction"),
                        .percent = int(x),
                        .worst_residual = std::abs(p.at("worst_residual").get<double>()),
                        .certified = p.at("ipopt").at("certified").get<bool>()};
      b.bounds.push_back(cb);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--worst-case " + name + ": " + e.what());
  }
  return b;
}

std::vector<DrawCheck> check_worst_draws(const std::vector<Draw>& draws,
                                         const std::vector<std::string>& experiments,
                                         const std::vector<int>& percents,
                                         const WorstCaseBounds& bounds,
                                         const std::filesystem::path& scenario_dir) {
  std::vector<std::unique_ptr<TaskStates>> cache;
  std::vector<DrawCheck> out;
  for (const std::string& name : experiments) {
    const Scenario s = load_scenario_file((scenario_dir / (name + ".json")).string());
    const std::string task = s.task_kind() == TaskKind::planar ? "planar" : "sphere";
    const std::string law = law_of(s);
    for (const int x : percents) {
      const std::pair<const char*, double DrawMetrics::*> metrics[] = {
          {"settled_rms_force_error_N", &DrawMetrics::settled_rms_force_error_N},
          {"peak_torque_ratio", &DrawMetrics::peak_torque_ratio}};
      for (const auto& [metric_name, metric] : metrics) {
        const Draw* d =
            worst_draw(draws, name, x, metric, metric == &DrawMetrics::settled_rms_force_error_N);
        if (d == nullptr) continue;
        DrawCheck c{.experiment = name,
                    .percent = x,
                    .worst_by = metric_name,
                    .metric = d->metrics.*metric,
                    .index = d->index,
                    .seed = d->seed};
        if (!bounds.loaded) {
          c.verdict = "not checked: no worst_case.json (run worst_case, or give --worst-case)";
        } else if (law.empty()) {
          c.verdict = "not checked: worst_case covers the dnl_pid and passive_pid laws only";
        } else {
          auto it = std::find_if(cache.begin(), cache.end(),
                                 [&](const auto& t) { return t->task == task && t->law == law; });
          if (it == cache.end()) {
            cache.push_back(make_task_states(task, law, scenario_dir, bounds.sample_period_s));
            it = cache.end() - 1;
          }
          check_draw(**it, *d, bounds, c);
        }
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

}  // namespace puma::monte_carlo
