// Per-step time of every control law of lib/puma560/control (issue 19): one control step is
// torque() then state_rate() (what the simulator asks of the law at each evaluation), on 1024
// seeded states of the task (tests/support/control_laws.hpp: a third in free motion, a third
// in the transition ramp after the touch, a third in settled contact), cycled through so
// that no benchmark sees one phase or one input only. The laws and options are those of the
// allocation test (tests/allocation/test_controller_allocations.cpp): the hybrid laws of
// every code path (from the scenario files), the chapter-2 structures and the adaptive laws,
// planar and 3-D. Rows: control/<law>/<task>. The yardstick is rne/ours (bench_dynamics.cpp,
// one inverse_dynamics call) of the same run; tools/bench/run prints the ratios and the
// targets (planar <= 1 us, 3-D <= 2 us, each <= 5 RNE).
#include <span>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "support/control_laws.hpp"
#include "timed_loop.hpp"

namespace puma_bench {

namespace {

struct LawInputs {
  std::vector<puma::testing::ControlProbe> probes;  // owns the controller states
  std::vector<puma::ControllerInput> inputs;        // their inputs, spans into `probes`
};

void time_control_step(benchmark::State& state, const puma::testing::ControlLaw& law,
                       const LawInputs& in) {
  std::vector<double> rate(static_cast<std::size_t>(law.controller->state_size()), 0.0);
  const puma::Controller& c = *law.controller;
  time_cycled(state, [&](int i) {
    const puma::ControllerInput& x = in.inputs[static_cast<std::size_t>(i)];
    puma::JointVector tau = c.torque(x);
    c.state_rate(x, rate);
    benchmark::DoNotOptimize(rate.data());
    return tau;
  });
}

}  // namespace

void register_control_benchmarks() {
  static std::vector<LawInputs> all;  // stable storage for the registered lambdas
  const auto& laws = puma::testing::control_laws();
  all.reserve(laws.size());
  for (const puma::testing::ControlLaw& law : laws) {
    LawInputs& li = all.emplace_back();
    li.probes = puma::testing::control_probes(law, kStates, static_cast<unsigned>(kSeed));
    for (const auto& p : li.probes) li.inputs.push_back(p.input());
    benchmark::RegisterBenchmark(("control/" + law.name).c_str(), [&law, &li](benchmark::State& s) {
      time_control_step(s, law, li);
    });
  }
}

}  // namespace puma_bench
