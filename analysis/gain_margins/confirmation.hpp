// Confirmation of a stability boundary by the full nonlinear robot simulation (lib/puma560/sim):
// the implemented controller on the frozen reference (robot_linearisation.hpp), the robot started
// at the contact equilibrium with the force integral kicked by dz (a force-command step of K_fi
// dz), the controller continuous or sampled with zero-order hold (lib/puma560/sim's
// ControllerTiming::sampled: the same assumption as sampled_open_loop), and the run classified
// from its force trace: the growth rate of the envelope of |F - F^d| (windowed maxima, a
// least-squares line through their logarithms over the last two thirds of the run), stable
// when it decays and the run completes, unstable when it grows or the run diverges.
#pragma once

#include <string>
#include <vector>

#include "puma560/experiment/experiment.hpp"

namespace puma::gain_margins {

struct ConfirmationRun {
  double k_e_N_m = 0;
  double sample_period_s = 0;          // 0: continuous
  double predicted_growth_rate_s = 0;  // dominant mode of the linearisation (sampled: ln|z|/T)
  bool predicted_stable = false;
  double fitted_growth_rate_s = 0;  // from the trace (NaN when too short)
  bool simulated_stable = false;
  std::string status;  // lib/puma560/sim status ("completed", "diverged", ...)
  double end_time_s = 0;
  double max_force_error_N = 0;
  double final_force_error_N = 0;  // max |F - F^d| over the last window
};

struct ConfirmationOptions {
  double duration_s = 1.5;
  double integral_kick_N_s = 0.01;  // dz: K_fi dz = 1 N with the thesis' K_fi
  double step_s = 1e-4;             // RK4 step (divides every T_s used)
  double window_s = 0.05;           // envelope window
};

// One run at k_e, with the thesis' force gains and the given controller model and timing.
ConfirmationRun confirm(const Experiment& e, double t0_s, double k_e_N_m, double sample_period_s,
                        const DynamicModel& estimate, const ConfirmationOptions& o = {});

// The envelope growth rate of a signal sampled at times t (see the file comment); NaN when fewer
// than three windows fall in the fitted range.
double envelope_growth_rate(const std::vector<double>& t, const std::vector<double>& y,
                            double window_s, double fit_from_s);

}  // namespace puma::gain_margins

namespace puma::gain_margins {

// A boundary k_e* of the sweep checked by two runs: inside (k_e* times 0.8 for an upper end,
// 1.25 for a lower end) and outside (the reciprocal factor). Confirmed when the inside run is
// classified stable and the outside run unstable.
struct BoundaryConfirmation {
  std::string scenario;
  int point = 0;
  double t0_s = 0;
  double model_error_percent = 0;
  double sample_period_s = 0;
  std::string end;  // "upper" or "lower"
  double boundary_k_e_N_m = 0;
  ConfirmationRun inside, outside;
  bool confirmed = false;
};

// The thesis-gain run of a case (k_e of the scenario): the model check of the linearisation
// (predicted against fitted growth rate).
struct ModelCheck {
  std::string scenario;
  int point = 0;
  double t0_s = 0;
  ConfirmationRun run;
};

}  // namespace puma::gain_margins
