// Accuracy against cost of the simulator's integrators on the thesis scenarios (issue 19): each
// scenario is run with its own settings, with RK4 at other steps and with Dormand-Prince 5(4)
// at several tolerances, and every run's trace (every 1 ms log row: q, q_dot, Gamma, tool
// position, measured force, controller state) is compared with a reference solution, RK4 at
// 1e-5 s (ten times finer than the scenarios' 1e-4 s). Printed as a Markdown table per scenario:
// the largest |run - reference| per signal over the run, the accepted steps, the right-hand-side
// evaluations (calls of the controller's torque) and the CPU time of the run.
//
//   puma_integrator_study [scenario names...]   (default: planar_dnl_case1 sphere_passive_case1)
//
// Deterministic apart from the CPU times. A reference run takes 20-60 s: this is a study
// program, not a test.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "puma560/experiment/experiment.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/simulate.hpp"

namespace {

namespace fs = std::filesystem;
using namespace puma;

// The scenario's controller, counting its torque evaluations (one per right-hand side).
class CountingController final : public Controller {
 public:
  explicit CountingController(const Controller& c) : c_(c) {}
  int state_size() const override { return c_.state_size(); }
  std::vector<double> initial_state() const override { return c_.initial_state(); }
  JointVector torque(const ControllerInput& in) const override {
    ++torques_;
    return c_.torque(in);
  }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    c_.state_rate(in, rate);
  }
  std::vector<double> breakpoints() const override { return c_.breakpoints(); }
  long torques() const { return torques_; }

 private:
  const Controller& c_;
  mutable long torques_ = 0;
};

struct Setting {
  std::string label;
  Integrator integrator = Integrator::rk4;
  double step_s = 1e-4;
  double tolerance = 1e-8;
};

struct Outcome {
  SimulationResult result;
  long evaluations = 0;
  double cpu_s = 0;
};

Outcome run(const Experiment& e, const Setting& s) {
  SimulationOptions o = e.scenario.simulation;
  o.integrator = s.integrator;
  o.step_s = s.step_s;
  o.absolute_tolerance = o.relative_tolerance = s.tolerance;
  o.max_steps = 50'000'000;
  const CountingController ctl(*e.controller);
  Outcome out;
  const std::clock_t c0 = std::clock();
  out.result = simulate(e.plant, ctl, e.initial_state, o);
  out.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  out.evaluations = ctl.torques();
  return out;
}

// Largest |a - b| per signal group over the common rows.
struct Deviation {
  double q = 0, qd = 0, tau = 0, p = 0, force = 0, state = 0;
};

Deviation deviation(const std::vector<TraceSample>& a, const std::vector<TraceSample>& b) {
  Deviation d;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    d.q = std::max(d.q, (a[i].q_rad - b[i].q_rad).cwiseAbs().maxCoeff());
    d.qd = std::max(d.qd, (a[i].qd_rad_s - b[i].qd_rad_s).cwiseAbs().maxCoeff());
    d.tau = std::max(d.tau, (a[i].tau_N_m - b[i].tau_N_m).cwiseAbs().maxCoeff());
    d.p = std::max(d.p, (a[i].p_0E_m - b[i].p_0E_m).cwiseAbs().maxCoeff());
    d.force = std::max(d.force, std::abs(a[i].measured_force_N - b[i].measured_force_N));
    for (std::size_t k = 0; k < a[i].controller_state.size(); ++k)
      d.state = std::max(d.state, std::abs(a[i].controller_state[k] - b[i].controller_state[k]));
  }
  return d;
}

void study(const std::string& name) {
  const fs::path file = data_directory() / "scenarios" / (name + ".json");
  const Experiment e =
      make_experiment(load_scenario_file(file.string()), file.parent_path().string());
  const Setting reference{"RK4 1e-5 s (reference)", Integrator::rk4, 1e-5, 1e-8};
  const std::vector<Setting> settings = {
      {"RK4 1e-4 s (the scenario's)", Integrator::rk4, 1e-4, 1e-8},
      {"RK4 2e-4 s", Integrator::rk4, 2e-4, 1e-8},
      {"RK4 5e-4 s", Integrator::rk4, 5e-4, 1e-8},
      {"RK4 1e-3 s", Integrator::rk4, 1e-3, 1e-8},
      {"dopri5 1e-8", Integrator::dormand_prince, 1e-4, 1e-8},
      {"dopri5 1e-10", Integrator::dormand_prince, 1e-4, 1e-10},
      {"dopri5 1e-12", Integrator::dormand_prince, 1e-4, 1e-12},
  };
  const Outcome ref = run(e, reference);
  fmt::print("\n### {}\n\nreference: {}, {} steps, {} evaluations, {:.1f} s CPU, status {}\n\n",
             name, reference.label, ref.result.summary.accepted_steps, ref.evaluations, ref.cpu_s,
             to_string(ref.result.summary.status));
  fmt::print(
      "| integrator | steps | evaluations | CPU (ms) | q (rad) | q_dot (rad/s) | Gamma (N m) "
      "| p_0E (m) | F_m (N) | controller state |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Setting& s : settings) {
    const Outcome o = run(e, s);
    const Deviation d = deviation(o.result.trace, ref.result.trace);
    fmt::print(
        "| {}{} | {} | {} | {:.0f} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |\n",
        s.label, o.result.summary.status == SimulationStatus::completed ? "" : " (not completed)",
        o.result.summary.accepted_steps, o.evaluations, 1e3 * o.cpu_s, d.q, d.qd, d.tau, d.p,
        d.force, d.state);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.empty()) names = {"planar_dnl_case1", "sphere_passive_case1"};
  try {
    for (const std::string& n : names) study(n);
  } catch (const std::exception& ex) {
    fmt::print(stderr, "puma_integrator_study: {}\n", ex.what());
    return 2;
  }
  return 0;
}
