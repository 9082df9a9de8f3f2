// One draw of the Monte Carlo study (draws.hpp).
#include "draws.hpp"

#include <ctime>
#include <filesystem>
#include <tuple>

#include "comparison.hpp"
#include "parallel.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma::monte_carlo {

std::uint64_t fnv1a64(const std::string& text) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t draw_seed(std::uint64_t seed, const std::string& experiment, int percent,
                        std::uint64_t draw) noexcept {
  // One stream per (experiment, x): the name's hash mixed with x, so adding an experiment or
  // a level leaves every other draw as it was.
  const std::uint64_t stream =
      splitmix64_mix(fnv1a64(experiment) ^ splitmix64_mix(static_cast<std::uint64_t>(percent)));
  return analysis::sample_generator(seed, stream, draw).next();
}

Scenario draw_scenario(const Scenario& reference, int percent, std::uint64_t seed,
                       double end_time_s) {
  Scenario s = reference;
  s.model_error = {.kind = ModelErrorKind::random_box, .percent = double(percent), .seed = seed};
  if (end_time_s > 0) s.simulation.end_time_s = end_time_s;
  return s;
}

namespace {

// CPU time of the calling thread [s]: on a shared machine, wall time measures the load.
double thread_cpu_s() noexcept {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

Experiment reference_experiment(const Scenario& scenario, double end_time_s) {
  Scenario s = scenario;
  if (end_time_s > 0) s.simulation.end_time_s = end_time_s;
  const std::string base_dir =
      s.origin.empty() ? "" : std::filesystem::path(s.origin).parent_path().string();
  return make_experiment(s, base_dir);
}

DrawMetrics measure(const Experiment& e, DrawTiming* timing) {
  const double t1 = thread_cpu_s();
  const SimulationResult sim =
      simulate(e.plant, *e.controller, e.initial_state, e.scenario.simulation);
  const double t2 = thread_cpu_s();
  const analysis::RunMetrics m =
      analysis::trace_metrics(sim, *e.reference, e.truth.kinematics, e.model.torque_limits_N_m(),
                              e.scenario.controller.gains.F_desired_N, 0.5, e.controller.get());
  if (timing != nullptr) {
    timing->simulate_s = t2 - t1;
    timing->metrics_s = thread_cpu_s() - t2;
  }
  return {.status = m.status,
          .end_time_s = m.end_time_s,
          .free_present = m.free_present,
          .settled_present = m.settled_present,
          .free_max_position_error_m = m.free_max_position_error_m,
          .settled_max_tangential_error_m = m.hybrid_settled_max_tangential_error_m,
          .settled_rms_force_error_N = m.settled_rms_force_error_N,
          .peak_torque_ratio = m.peak_torque_ratio};
}

DrawMetrics run_draw(const Experiment& reference, int percent, std::uint64_t seed,
                     DrawTiming* timing) {
  const double t0 = thread_cpu_s();
  const Experiment e = with_model_error(
      reference, {.kind = ModelErrorKind::random_box, .percent = double(percent), .seed = seed});
  if (timing != nullptr) timing->build_s = thread_cpu_s() - t0;
  return measure(e, timing);
}

bool draw_before(const Draw& a, const Draw& b) noexcept {
  return std::tie(a.experiment, a.percent, a.index) < std::tie(b.experiment, b.percent, b.index);
}

}  // namespace puma::monte_carlo
