// Every draw's residual against worst_case's KKT-verified local maxima (certified_check.hpp).
#include "certified_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "program_options.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/output/printable.hpp"
#include "residual.hpp"
#include "states.hpp"

namespace puma::monte_carlo {

using analysis::InputError;
using worst_case::ArmState;
using worst_case::ResidualAtState;
using worst_case::ResidualSetup;

// The states worst_case searched for one (task, law): its case-1 trajectory, each state's
// residual ready (the regressor matrix W computed once).
struct ResidualChecker::TaskStates {
  std::string task, law;
  ResidualSetup setup;
  std::vector<std::string> direction_names;
  std::vector<ArmState> states;
  std::vector<std::unique_ptr<ResidualAtState>> residuals;
};

namespace {

constexpr double kRelativeSlack = 1e-9;  // rounding between two evaluations of one residual

std::unique_ptr<ResidualChecker::TaskStates> make_task_states(
    const std::string& task, const std::string& law, const std::filesystem::path& scenario_dir,
    const WorstCaseBounds& b) {
  auto t = std::make_unique<ResidualChecker::TaskStates>();
  t->task = task;
  t->law = law;
  const std::string file = (scenario_dir / (task + "_" + law + "_case1.json")).string();
  Scenario s;
  try {
    s = load_scenario_file(file);
  } catch (const ScenarioError& e) {
    throw InputError(std::string("the check against --worst-case needs the case-1 scenario of ") +
                     task + "/" + law + " (the states worst_case searched): " + e.what());
  }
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
                                            b.sample_period_s);
  if (t->states.empty())
    throw InputError("--worst-case '" + printable(b.file) +
                     "': key 'settings.sample_period_s' gives no trajectory state of " + file);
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
Eigen::VectorXd active_delta(const ResidualChecker::TaskStates& t, const Draw& d) {
  const ParameterVector full = random_relative_error(d.percent / 100.0, d.seed);
  Eigen::VectorXd delta(Eigen::Index(t.setup.active.size()));
  for (std::size_t j = 0; j < t.setup.active.size(); ++j)
    delta(Eigen::Index(j)) = full(t.setup.active[j]);
  return delta;
}

struct DrawResidual {
  double min_inertia_ratio = 1e300;  // over the trajectory states
  std::vector<double> sup;           // sup_t |f_i| per direction
};

DrawResidual draw_residual(const ResidualChecker::TaskStates& t, const Draw& d) {
  const Eigen::VectorXd delta = active_delta(t, d);
  DrawResidual r{.sup = std::vector<double>(t.direction_names.size(), 0.0)};
  for (const auto& state : t.residuals) {
    r.min_inertia_ratio = std::min(r.min_inertia_ratio, state->inertia_ratio(delta, nullptr));
    const Eigen::VectorXd f = state->residual(delta);
    for (const int i : state->state().rows)
      r.sup[std::size_t(i)] = std::max(r.sup[std::size_t(i)], std::abs(f(i)));
  }
  return r;
}

const WorstCaseBound* find_bound(const WorstCaseBounds& b, const std::string& task,
                                 const std::string& law, int percent,
                                 const std::string& direction) {
  for (const WorstCaseBound& cb : b.bounds)
    if (cb.task == task && cb.law == law && cb.percent == percent && cb.direction == direction)
      return &cb;
  return nullptr;
}

double positive_setting(const nlohmann::json& j, const char* key, const std::string& name) {
  const double v = j.at("settings").at(key).get<double>();
  if (!(v > 0) || !std::isfinite(v))
    throw InputError("--worst-case " + name + ": key 'settings." + key + "' must be > 0");
  return v;
}

}  // namespace

WorstCaseBounds read_worst_case(const std::filesystem::path& file) {
  const std::string name = "'" + printable(file.string()) + "'";
  const io::DataFileText text =
      io::try_read_data_file(file.string(), io::kMaxDataFileBytes, "worst_case.json");
  if (!text.error.empty()) throw InputError("--worst-case: " + text.error);
  WorstCaseBounds b;
  b.loaded = true;
  b.file = file.string();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.text);
    if (j.at("format") != "puma560-worst-case/1")
      throw InputError("--worst-case " + name + ": key 'format': expected puma560-worst-case/1");
    b.min_inertia_ratio = positive_setting(j, "min_inertia_ratio", name);
    b.sample_period_s = positive_setting(j, "sample_period_s", name);
    for (const auto& p : j.at("problems")) {
      if (p.at("state_set") != "trajectory") continue;
      const double x = p.at("box_percent").get<double>();
      if (x != std::round(x)) continue;  // the study's levels are whole percents
      WorstCaseBound cb{.task = p.at("task"),
                        .law = p.at("law"),
                        .direction = p.at("direction"),
                        .percent = int(x),
                        .worst_residual = std::abs(p.at("worst_residual").get<double>()),
                        .kkt_verified = p.at("ipopt").at("certified").get<bool>()};
      if (find_bound(b, cb.task, cb.law, cb.percent, cb.direction) != nullptr)
        throw InputError("--worst-case " + name + ": two trajectory problems for " + cb.task + "/" +
                         cb.law + " at " + std::to_string(cb.percent) + " %, direction " +
                         cb.direction);
      b.bounds.push_back(cb);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--worst-case " + name + ": " + e.what());
  }
  return b;
}

ResidualChecker::ResidualChecker(WorstCaseBounds bounds,
                                 const std::vector<std::string>& experiments,
                                 const std::filesystem::path& scenario_dir)
    : bounds_(std::move(bounds)) {
  for (const std::string& name : experiments) {
    Experiment e{.name = name, .why_not = "", .states = nullptr};
    if (!bounds_.loaded) {
      e.why_not = "not checked: no worst_case.json (run worst_case, or give --worst-case)";
      experiments_.push_back(e);
      continue;
    }
    Scenario s;
    try {
      s = load_scenario_file((scenario_dir / (name + ".json")).string());
    } catch (const ScenarioError& err) {
      throw InputError(err.what());
    }
    const std::string task = s.task_kind() == TaskKind::planar ? "planar" : "sphere";
    const std::string law = law_of(s);
    if (law.empty()) {
      e.why_not = "not checked: worst_case covers the dnl_pid and passive_pid laws only";
    } else {
      auto it = std::find_if(tasks_.begin(), tasks_.end(),
                             [&](const auto& t) { return t->task == task && t->law == law; });
      if (it == tasks_.end()) {
        tasks_.push_back(make_task_states(task, law, scenario_dir, bounds_));
        it = tasks_.end() - 1;
      }
      e.states = it->get();
    }
    experiments_.push_back(e);
  }
}

ResidualChecker::~ResidualChecker() = default;

namespace {

// The checks of one level (experiment at x), one per direction.
std::vector<ResidualCheck> check_level(const ResidualChecker::TaskStates& t,
                                       const WorstCaseBounds& b, const std::string& experiment,
                                       int x, const std::vector<const Draw*>& level) {
  std::vector<ResidualCheck> out;
  for (const std::string& direction : t.direction_names) {
    ResidualCheck c;
    c.experiment = experiment;
    c.percent = x;
    c.direction = direction;
    if (const WorstCaseBound* cb = find_bound(b, t.task, t.law, x, direction)) {
      c.bound = cb->worst_residual;
      c.kkt_verified = cb->kkt_verified;
    }
    out.push_back(c);
  }
  for (const Draw* d : level) {  // in draw order: ties keep the first draw
    const DrawResidual r = draw_residual(t, *d);
    for (ResidualCheck& c : out) {
      ++c.draws_checked;
      if (r.min_inertia_ratio < b.min_inertia_ratio) {
        ++c.outside_set;
        continue;
      }
      const std::size_t i = std::size_t(&c - out.data());
      const double ratio = c.bound > 0 ? r.sup[i] / c.bound : 0.0;
      const bool first = c.draws_checked - c.outside_set == 1;
      if (first || (c.bound > 0 ? ratio > c.largest_ratio : r.sup[i] > c.largest_sup_residual)) {
        c.largest_ratio = ratio;
        c.largest_sup_residual = r.sup[i];
        c.index = d->index;
        c.seed = d->seed;
      }
    }
  }
  for (ResidualCheck& c : out) {
    if (!c.kkt_verified)
      c.verdict = "no KKT-verified bound at this level";
    else if (c.draws_checked == c.outside_set)
      c.verdict = "no draw inside the inertia constraint";
    else
      c.verdict = c.largest_sup_residual <= c.bound * (1 + kRelativeSlack)
                      ? "within worst_case's local maximum"
                      : kExceeds;
  }
  return out;
}

}  // namespace

std::vector<ResidualCheck> ResidualChecker::check(const std::vector<Draw>& draws,
                                                  const std::vector<int>& percents) const {
  std::vector<ResidualCheck> out;
  for (const Experiment& e : experiments_) {
    for (const int x : percents) {
      std::vector<const Draw*> level;
      for (const Draw& d : draws)
        if (d.experiment == e.name && d.percent == x) level.push_back(&d);
      std::sort(level.begin(), level.end(),
                [](const Draw* a, const Draw* b) { return a->index < b->index; });
      if (e.states == nullptr) {
        ResidualCheck c;
        c.experiment = e.name;
        c.percent = x;
        c.direction = "all";
        c.verdict = e.why_not;
        out.push_back(std::move(c));
        continue;
      }
      for (ResidualCheck& c : check_level(*e.states, bounds_, e.name, x, level))
        out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace puma::monte_carlo
