// The simulator: integrates the plant (plant.hpp) closed by a controller (controller.hpp)
// from an initial state to t_end, with
//  - fixed-step classical RK4 (default) or Boost.Odeint's error-controlled Dormand-Prince
//    5(4) (runge_kutta_dopri5 in a controlled stepper, absolute and relative tolerances);
//  - the controller evaluated continuously, or sampled every T_s with zero-order hold (its
//    torque and its state rate held between samples; sample instants hit exactly);
//  - contact onset and release located inside a step (Illinois regula falsi on the step
//    length, the step restarted there);
//  - divergence detection (non-finite state, |q_dot| or penetration beyond a bound): the
//    run stops with a status naming the time and the quantity, never a NaN trace.
// State: free joint angles and rates, environment displacement and rate, controller state,
// plus the discrete contact mode. Deterministic: no clocks, no randomness, no threads.
#pragma once

#include <string>
#include <vector>

#include "puma560/sim/controller.hpp"
#include "puma560/sim/plant.hpp"

namespace puma {

enum class Integrator { rk4, dormand_prince };
enum class ControllerTiming { continuous, sampled };

struct SimulationOptions {
  double end_time_s = 1.0;
  Integrator integrator = Integrator::rk4;
  double step_s = 1e-4;              // RK4 step (an upper bound: steps land on breakpoints);
                                     // the initial step of the adaptive integrator
  double max_step_s = 1e-2;          // adaptive only
  double absolute_tolerance = 1e-8;  // adaptive only, per state component
  double relative_tolerance = 1e-8;
  ControllerTiming controller_timing = ControllerTiming::continuous;
  double sample_period_s = 1e-3;       // T_s of the sampled controller
  double log_interval_s = 1e-3;        // trace samples at multiples of this (and at t_end)
  double max_joint_speed_rad_s = 100;  // divergence bounds
  double max_penetration_m = 0.05;
  double event_time_tolerance_s = 1e-10;  // width of the bracket that locates a contact event
  double contact_hysteresis_m =
      1e-9;  // onset when the tool is this far inside the environment's place
  long max_contact_events = 20000;  // more onsets + releases: the run fails as "contact chattering"
  // Work and memory limits. A run that would take more integration steps (predicted from
  // end_time_s and the smallest of the step, sample and log periods) or keep more trace
  // samples than these is refused before it starts, and a run whose adaptive step collapses
  // stops as "failed" when it reaches max_steps. The defaults bound one run to about a
  // minute and 250 MB (a thesis run is 1e5 steps and 1e4 samples): raise them on purpose.
  long max_steps = kDefaultMaxSteps;
  long max_trace_samples = kDefaultMaxTraceSamples;

  static constexpr long kDefaultMaxSteps = 2'000'000;       // 20x a 10 s run at 1e-4 s
  static constexpr long kDefaultMaxTraceSamples = 200'000;  // ~250 MB of trace (and CSV)
};

// The number of integration steps a run of these options takes at least: end_time_s over
// the fixed step (rk4) or the largest step (dopri5), plus a step end at every log and
// controller sample instant.
double predicted_steps(const SimulationOptions& o) noexcept;

// The number of trace samples a run keeps: one at t = 0, one per log_interval_s, one at the end.
double predicted_trace_samples(const SimulationOptions& o) noexcept;

// Throws std::invalid_argument naming the option that is not finite or not positive, and
// when predicted_steps or predicted_trace_samples exceed max_steps or max_trace_samples.
void validate(const SimulationOptions& o);

struct InitialState {
  JointVector q_rad = JointVector::Zero();
  JointVector qd_rad_s = JointVector::Zero();  // rates of locked joints must be 0
};

struct TraceSample {
  double t_s = 0;
  JointVector q_rad, qd_rad_s;
  JointVector tau_N_m;     // the controller's torque applied at t
  Eigen::Vector3d p_0E_m;  // position of the tool point, frame 0
  bool in_contact = false;
  double contact_force_N = 0;             // f of (1.84), from the dynamics
  double measured_force_N = 0;            // k_e delta of (1.85)
  double penetration_m = 0;               // delta (negative: distance to the surface)
  double environment_displacement_m = 0;  // x of the environment
  std::vector<double> controller_state;
};

enum class SimulationStatus { completed, diverged, failed };

// "completed", "diverged", "failed": the names the summaries and reports print.
const char* to_string(SimulationStatus s) noexcept;

struct ContactEvent {
  double t_s = 0;
  bool onset = true;            // false: release
  double normal_speed_m_s = 0;  // delta_dot of the tool at the event (before an impact)
  double gap_m = 0;             // delta - x at the located instant (onset; ~0)
  double force_N = 0;           // f at the located instant (release; ~0)
};

struct SimulationSummary {
  SimulationStatus status = SimulationStatus::completed;
  double end_time_s = 0;  // time reached (the divergence time when diverged)
  std::string quantity;   // diverged/failed: what went wrong ("joint speed q_dot[2]", ...)
  double value = 0;       // its value at end_time_s
  std::string message;    // human-readable: time, quantity, value, bound
  long accepted_steps = 0;
  long rejected_steps = 0;  // adaptive error-control rejections
  std::vector<ContactEvent> contact_events;
  double max_contact_force_N = 0;
  double max_penetration_m = 0;
};

struct SimulationResult {
  std::vector<TraceSample> trace;
  SimulationSummary summary;
  // The final continuous state (free and locked joints) and controller state.
  JointVector q_rad, qd_rad_s;
  std::vector<double> controller_state;
};

// Throws std::invalid_argument for invalid model, options or initial state (before any
// integration); everything that happens during the integration is reported in the summary.
SimulationResult simulate(const SimulationModel& sm, const Controller& controller,
                          const InitialState& x0, const SimulationOptions& options);

}  // namespace puma
