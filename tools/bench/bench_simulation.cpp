// Whole simulator runs (issue 19): each thesis scenario of scenarios/*.json built as
// `puma sim` builds it (make_experiment: plant, estimate, hybrid controller, initial state)
// and integrated by `simulate` with its own simulation settings; one iteration = one run of
// the experiment (10 s, or 8 s for the 3-D DNL cases, of robot time). Targets: <= 100 ms a
// planar run, <= 200 ms a 3-D run (tools/bench/run). Counters per run: accepted steps and
// evaluations of the right-hand side (calls of the controller's torque), and the time per
// evaluation they imply. The parts rows time one plant evaluation (plant_rates with its
// contact geometry) and one controller torque at the scenario's start, to explain the runs.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "puma560/experiment/experiment.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/simulate.hpp"

namespace {

namespace fs = std::filesystem;

// The scenario's controller, counting its torque evaluations (one per right-hand side).
class CountingController final : public puma::Controller {
 public:
  explicit CountingController(const puma::Controller& c) : c_(c) {}
  int state_size() const override { return c_.state_size(); }
  std::vector<double> initial_state() const override { return c_.initial_state(); }
  puma::JointVector torque(const puma::ControllerInput& in) const override {
    ++torques_;
    return c_.torque(in);
  }
  void state_rate(const puma::ControllerInput& in, std::span<double> rate) const override {
    c_.state_rate(in, rate);
  }
  std::vector<double> breakpoints() const override { return c_.breakpoints(); }
  long torques() const { return torques_; }

 private:
  const puma::Controller& c_;
  mutable long torques_ = 0;
};

fs::path scenario_dir() { return puma::data_directory() / "scenarios"; }

std::shared_ptr<const puma::Experiment> load(const std::string& name) {
  const fs::path file = scenario_dir() / (name + ".json");
  return std::make_shared<const puma::Experiment>(
      puma::make_experiment(puma::load_scenario_file(file.string()), file.parent_path().string()));
}

void whole_run(benchmark::State& state, const std::string& name) {
  const std::shared_ptr<const puma::Experiment> e = load(name);
  const CountingController ctl(*e->controller);
  long steps = 0;
  bool completed = true;
  for ([[maybe_unused]] auto _ : state) {
    puma::SimulationResult r =
        puma::simulate(e->plant, ctl, e->initial_state, e->scenario.simulation);
    steps += r.summary.accepted_steps;
    completed = completed && r.summary.status == puma::SimulationStatus::completed;
    benchmark::DoNotOptimize(r);
  }
  if (!completed) state.SkipWithError("the run did not complete");
  const double runs = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps) / runs;
  state.counters["evaluations"] = static_cast<double>(ctl.torques()) / runs;
  state.counters["ns_per_evaluation"] =
      benchmark::Counter(static_cast<double>(ctl.torques()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One plant evaluation (geometry and rates) and one controller torque at the start state.
void plant_part(benchmark::State& state, const std::string& name) {
  const std::shared_ptr<const puma::Experiment> e = load(name);
  const puma::JointVector q = e->initial_state.q_rad, qd = e->initial_state.qd_rad_s;
  const puma::JointVector tau = puma::JointVector::Constant(1.0);
  for ([[maybe_unused]] auto _ : state) {
    const puma::ContactGeometry g = puma::contact_geometry(e->plant, q, qd);
    puma::PlantRates r = puma::plant_rates(e->plant, 0.0, q, qd, g, 0.0, 0.0, false, tau);
    benchmark::DoNotOptimize(r);
  }
}

void controller_part(benchmark::State& state, const std::string& name) {
  const std::shared_ptr<const puma::Experiment> e = load(name);
  const std::vector<double> xc = e->controller->initial_state();
  puma::ControllerInput in;
  in.q_rad = e->initial_state.q_rad;
  in.qd_rad_s = e->initial_state.qd_rad_s;
  in.state = xc;
  for ([[maybe_unused]] auto _ : state) {
    puma::JointVector tau = e->controller->torque(in);
    benchmark::DoNotOptimize(tau);
  }
}

const bool registered = [] {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(scenario_dir()))
    if (f.path().extension() == ".json") names.push_back(f.path().stem().string());
  std::sort(names.begin(), names.end());
  for (const std::string& n : names)
    benchmark::RegisterBenchmark(("sim/" + n).c_str(), whole_run, n)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  for (const std::string n : {"planar_dnl_case1", "sphere_passive_case1"}) {
    benchmark::RegisterBenchmark(("sim_part/plant/" + n).c_str(), plant_part, n);
    benchmark::RegisterBenchmark(("sim_part/controller/" + n).c_str(), controller_part, n);
  }
  return true;
}();

}  // namespace
