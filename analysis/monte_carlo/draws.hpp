// One draw of the Monte Carlo robustness study (issue 19, item 4): a reference experiment
// (a scenario file of scenarios/) run with the controller's model replaced by a random one,
// SPEC.md's "model error of x %" drawn per parameter: every inertial parameter of the
// estimate (masses, first moments, inertias, rotor inertias) scaled independently by
// (1 + delta_k), delta_k uniform in [-x/100, x/100) -- the scenario library's
// ModelErrorKind::random_box, so a draw is the scenario with model_error
// {"kind": "random_box", "percent": x, "seed": <draw seed>} (its file loader caps percent at
// 99; the study builds the struct, so x = 100 runs too). The draw seed comes from
// (--seed, experiment name, x, draw index) alone through the one SplitMix64
// (parallel.hpp sample_generator), so a draw is the same whatever the thread count or shard.
// The metrics are control_comparison's trace_metrics (the thesis' ones, checked there
// against lib/puma560/experiment's summary).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::monte_carlo {

// The seed of draw `draw` of `experiment` at x = `percent` in the study seeded by `seed`.
std::uint64_t draw_seed(std::uint64_t seed, const std::string& experiment, int percent,
                        std::uint64_t draw) noexcept;

// 64-bit FNV-1a of `text` (the experiment names' stream, the scenario files' fingerprints).
std::uint64_t fnv1a64(const std::string& text) noexcept;

// What a draw measures (a row of draws.csv). NaN-free: a metric the run did not reach is
// 0 with its *_present flag false.
struct DrawMetrics {
  std::string status = "completed";  // completed / diverged / failed (SimulationStatus)
  double end_time_s = 0;
  bool free_present = false, settled_present = false;
  double free_max_position_error_m = 0;       // free phase, max |p^d - p|
  double settled_max_tangential_error_m = 0;  // settled contact, max(|x_c|, |y_c|)
  double settled_rms_force_error_N = 0;       // settled contact, RMS |F - F^d|
  double peak_torque_ratio = 0;               // max_j max_t |tau_j| / limit_j
};

struct Draw {
  std::string experiment;   // scenario name
  int percent = 0;          // x
  std::uint64_t index = 0;  // draw index in [0, samples)
  std::uint64_t seed = 0;   // draw_seed(...)
  DrawMetrics metrics;
};

// The scenario of the draw: `reference` with model_error random_box(percent, seed), and,
// when end_time_s > 0, its simulation shortened to end there (the tests' short runs). What
// run_draw runs, built the long way (make_experiment): the tests' oracle.
Scenario draw_scenario(const Scenario& reference, int percent, std::uint64_t seed,
                       double end_time_s);

// The experiment of `scenario` (exact model), shortened like draw_scenario: built once per
// experiment, each draw replaces its estimate only (with_model_error). Throws ScenarioError.
Experiment reference_experiment(const Scenario& scenario, double end_time_s);

// Where a draw's CPU time goes (the per-run overhead around the simulation), thread CPU
// seconds: independent of the machine's load.
struct DrawTiming {
  double build_s = 0;     // with_model_error: the estimate and its controller
  double simulate_s = 0;  // simulate
  double metrics_s = 0;   // trace_metrics
};

// Runs `e` and measures it (deterministic; safe from several threads); `timing` when given
// gets its simulate and metrics times.
DrawMetrics measure(const Experiment& e, DrawTiming* timing = nullptr);

// The draw: `reference` with the estimate of random_box(percent, seed), run and measured.
DrawMetrics run_draw(const Experiment& reference, int percent, std::uint64_t seed,
                     DrawTiming* timing = nullptr);

// Orders draws by (experiment, percent, index): the order of every output.
bool draw_before(const Draw& a, const Draw& b) noexcept;

}  // namespace puma::monte_carlo
