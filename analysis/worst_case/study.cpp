// The worst-case study (study.hpp).
#include "study.hpp"
#include "puma560/output/number_format.hpp"

#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>

#include "parallel.hpp"

#include "puma560/dynamics/model_error.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::worst_case {
namespace {

struct TaskContext {
  TaskInfo info;
  Experiment experiment;
  ResidualSetup setup;
  ControlSpace space = ControlSpace::planar;
  std::vector<ArmState> samples;       // whole trajectory
  std::vector<ArmState> free_samples;  // free phase
  double free_end_s = 0;
  StateBox box;
};

// One work item a thread at a time (a search or a simulation each): analysis::parallel_for in
// chunks of 1; the exception of the smallest index is rethrown once every thread has joined.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
  analysis::parallel_for(count, threads, body, 1);
}

TaskContext make_context(const StudyOptions& o, const std::string& task, const std::string& law) {
  TaskContext c;
  c.info.task = task;
  c.info.law = law;
  c.info.scenario = task + "_" + law + "_case1";
  const Scenario s = load_scenario_file(o.scenario_dir + "/" + c.info.scenario + ".json");
  c.experiment = make_experiment(s);
  const Experiment& e = c.experiment;
  c.space = e.reference->space();
  c.setup.truth = e.truth;
  c.setup.free_joints = e.plant.free_joints;
  c.setup.law = law == "dnl" ? PositionLaw::dnl : PositionLaw::passive;
  c.setup.active = nonzero_parameters(e.truth);
  const ControllerGains& g = s.controller.gains;
  if (c.setup.law == PositionLaw::passive) {
    c.setup.K_D =
        Eigen::Map<const Eigen::VectorXd>(g.K_D.data(), static_cast<Eigen::Index>(g.K_D.size()));
    c.info.gains = g.Lambda;
    c.info.damping = g.K_D;
    c.info.impulse_l1_times_gain = 1.0;
  } else {
    c.info.gains = g.Kp;
    c.info.damping = g.Kv;
    c.info.impulse_l1_times_gain = g.Kp[0] * second_order_impulse_l1(g.Kp[0], g.Kv[0]);
  }
  c.info.free_joints = c.setup.free_joints;
  c.info.active_parameters = static_cast<int>(c.setup.active.size());
  c.info.zero_parameters = kParameterCount - c.info.active_parameters;
  c.free_end_s = s.task_kind() == TaskKind::planar
                     ? std::get<PlanarTaskParameters>(s.task).free_duration_s
                     : std::get<SphereTaskParameters>(s.task).approach_duration_s;
  c.samples = trajectory_states(e.truth.kinematics, c.setup.free_joints, *e.reference,
                                e.initial_state.q_rad, s.simulation.end_time_s, o.sample_period_s);
  for (const ArmState& a : c.samples)
    if (a.t_s <= c.free_end_s + 1e-12) c.free_samples.push_back(a);
  c.info.samples = static_cast<int>(c.samples.size());
  rate_bounds_from(c.samples, c.setup.free_joints, o.rate_factor, c.box.qd_max, c.box.qdd_max);
  const JointVector lo = e.model.lower_limits_rad(), hi = e.model.upper_limits_rad();
  c.box.q_lower = lo(c.setup.free_joints);
  c.box.q_upper = hi(c.setup.free_joints);
  c.info.qd_max = c.box.qd_max;
  c.info.qdd_max = c.box.qdd_max;
  c.info.q_lower = c.box.q_lower;
  c.info.q_upper = c.box.q_upper;
  return c;
}

}  // namespace

StudyResult run_study(const StudyOptions& o, bool progress) {
  StudyResult out;
  out.options = o;
  std::vector<std::unique_ptr<TaskContext>> contexts;
  for (const std::string& task : o.tasks)
    for (const std::string law : {"dnl", "passive"})
      contexts.push_back(std::make_unique<TaskContext>(make_context(o, task, law)));
  for (const auto& c : contexts) out.tasks.push_back(c->info);

  // The problems, in a fixed order.
  struct Job {
    std::size_t context;
    Problem p;
  };
  std::vector<Job> jobs;
  for (std::size_t ci = 0; ci < contexts.size(); ++ci) {
    const TaskContext& c = *contexts[ci];
    const std::vector<std::string> names = direction_names(c.space);
    for (double x : o.box_percents)
      for (const std::string set : {"trajectory", "box"}) {
        if (set == std::string("box") && o.box_evaluations <= 0) continue;
        for (int i = 0; i < static_cast<int>(names.size()); ++i) {
          Problem p;
          p.task = c.info.task;
          p.law = c.info.law;
          p.state_set = set;
          p.box_percent = x;
          p.direction = i;
          p.direction_name = names[static_cast<std::size_t>(i)];
          p.orientation = is_orientation(c.space, i);
          jobs.push_back({ci, p});
        }
      }
  }
  std::atomic<int> done{0};
  std::mutex io;
  parallel_for(jobs.size(), o.threads, [&](std::size_t j) {
    Job& job = jobs[j];
    const TaskContext& c = *contexts[job.context];
    Problem& p = job.p;
    DeltaSearchOptions d;
    d.box_fraction = p.box_percent / 100.0;
    d.min_inertia_ratio = o.min_inertia_ratio;
    d.isres_evaluations = o.isres_evaluations;
    d.polish_evaluations = o.polish_evaluations;
    d.seed = o.seed * 7919ULL + j;
    if (p.state_set == "trajectory") {
      p.optimum = worst_over_samples(c.setup, c.samples, p.direction, d, o.refine);
    } else {
      p.optimum = worst_over_box(c.setup, c.experiment.truth.kinematics, c.space,
                                 c.experiment.initial_state.q_rad, c.box, p.direction, d,
                                 o.box_evaluations, c.samples);
    }
    if (progress) {
      const std::lock_guard<std::mutex> lock(io);
      std::cerr << "worst_case: " << ++done << "/" << jobs.size() << " " << p.task << " " << p.law
                << " " << significant(p.box_percent, 6) << " % " << p.state_set << " "
                << p.direction_name << "\n";
    }
  });

  // Ipopt confirmation, gains and budgets (serial: MUMPS is not thread-safe).
  for (Job& job : jobs) {
    const TaskContext& c = *contexts[job.context];
    Problem& p = job.p;
    const DeltaOptimum& d = p.optimum.delta;
    for (int k : c.setup.active) p.parameter_names.push_back(parameter_name(k));
    if (o.ipopt && d.f != 0.0) {
      const ResidualAtState r(c.setup, p.optimum.state);
      p.ipopt = confirm_with_ipopt(r, p.direction, d.f > 0 ? 1.0 : -1.0, p.box_percent / 100.0,
                                   o.min_inertia_ratio, d.delta);
      p.ipopt_relative_gap = (std::abs(p.ipopt.f) - std::abs(d.f)) / std::abs(d.f);
      // A certified (feasible, KKT) Ipopt point above NLopt's is the better worst case.
      if (p.ipopt.solved && p.ipopt_relative_gap > 0) {
        p.nlopt_worst_residual = d.f;
        p.improved_by_ipopt = true;
        DeltaOptimum& best = p.optimum.delta;
        best.delta = p.ipopt.delta;
        best.f = p.ipopt.f;
        best.inertia_ratio = p.ipopt.inertia_ratio;
        best.constraint_active = best.inertia_ratio < o.min_inertia_ratio + 1e-6;
      }
    }
    try {
      validate_physical_consistency(estimate_for(c.setup, d.delta));
    } catch (const std::invalid_argument& ex) {
      p.physically_consistent = false;
      p.consistency_message = ex.what();
    }
    p.gain = c.info.gains[static_cast<std::size_t>(p.direction)];
    p.budget = p.orientation ? o.orientation_budget_rad : o.position_budget_m;
    p.steady_error = std::abs(d.f) / p.gain;     // Thesis (3.26) / (3.49) analogue
    p.required_gain = std::abs(d.f) / p.budget;  // Thesis (3.27)
    p.gain_sufficient = p.gain >= p.required_gain;
  }
  for (Job& job : jobs) out.problems.push_back(job.p);

  // Simulation cross-checks: per (task, law, x), the trajectory worst case of the direction
  // that needs the largest gain relative to the thesis' one, simulated over the free phase.
  if (o.simulate) {
    std::vector<std::pair<std::size_t, std::size_t>> picks;  // (context, problem index)
    for (std::size_t ci = 0; ci < contexts.size(); ++ci)
      for (double x : o.box_percents) {
        std::size_t best = out.problems.size();
        double ratio = -1;
        for (std::size_t k = 0; k < out.problems.size(); ++k) {
          const Problem& p = out.problems[k];
          if (jobs[k].context != ci || p.box_percent != x || p.state_set != "trajectory") continue;
          if (p.required_gain / p.gain > ratio) {
            ratio = p.required_gain / p.gain;
            best = k;
          }
        }
        if (best < out.problems.size()) picks.emplace_back(ci, best);
      }
    out.simulations.resize(picks.size());
    parallel_for(picks.size(), o.threads, [&](std::size_t j) {
      const TaskContext& c = *contexts[picks[j].first];
      const Problem& p = out.problems[picks[j].second];
      SimulationCheck& s = out.simulations[j];
      s.task = p.task;
      s.law = p.law;
      s.box_percent = p.box_percent;
      s.direction = p.direction;
      s.direction_name = p.direction_name;
      s.result = simulate_worst_case(
          c.experiment, c.setup, full_delta(c.setup, p.optimum.delta.delta), c.free_samples,
          p.direction, c.free_end_s, CrossCheckOptions{o.simulation_log_interval_s});
      const double factor = c.setup.law == PositionLaw::passive
                                ? 1.0 / p.gain
                                : c.info.impulse_l1_times_gain / p.gain;
      s.worst_case_bound = factor * std::abs(p.optimum.delta.f);
      if (progress) {
        const std::lock_guard<std::mutex> lock(io);
        std::cerr << "worst_case: simulated " << s.task << " " << s.law << " "
                  << significant(s.box_percent, 6) << " %\n";
      }
    });
  }
  return out;
}

}  // namespace puma::worst_case
