#include "confirmation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linear_loop.hpp"
#include "puma560/sim/simulate.hpp"
#include "robot_linearisation.hpp"

namespace puma::gain_margins {

namespace {

// The hybrid controller started from a given internal state (the equilibrium's force integral).
class StartedController final : public Controller {
 public:
  StartedController(const Controller& c, std::vector<double> x0) : c_(c), x0_(std::move(x0)) {}
  int state_size() const override { return c_.state_size(); }
  std::vector<double> initial_state() const override { return x0_; }
  JointVector torque(const ControllerInput& in) const override { return c_.torque(in); }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    c_.state_rate(in, rate);
  }

 private:
  const Controller& c_;
  std::vector<double> x0_;
};

}  // namespace

double envelope_growth_rate(const std::vector<double>& t, const std::vector<double>& y,
                            double window_s, double fit_from_s) {
  std::vector<double> wt, wl;
  std::size_t i = 0;
  while (i < t.size()) {
    const double start = t[i];
    double peak = 0, last_t = start;
    while (i < t.size() && t[i] < start + window_s) {
      peak = std::max(peak, std::abs(y[i]));
      last_t = t[i];
      ++i;
    }
    if (start >= fit_from_s && last_t > start && peak > 0) {
      wt.push_back(0.5 * (start + last_t));
      wl.push_back(std::log(peak));
    }
  }
  if (wt.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  double mt = 0, ml = 0;
  for (std::size_t k = 0; k < wt.size(); ++k) {
    mt += wt[k];
    ml += wl[k];
  }
  mt /= static_cast<double>(wt.size());
  ml /= static_cast<double>(wt.size());
  double num = 0, den = 0;
  for (std::size_t k = 0; k < wt.size(); ++k) {
    num += (wt[k] - mt) * (wl[k] - ml);
    den += (wt[k] - mt) * (wt[k] - mt);
  }
  return num / den;
}

ConfirmationRun confirm(const Experiment& e, double t0_s, double k_e_N_m, double sample_period_s,
                        const DynamicModel& estimate, const ConfirmationOptions& o) {
  ConfirmationRun r;
  r.k_e_N_m = k_e_N_m;
  r.sample_period_s = sample_period_s;
  const ControllerGains& g = e.scenario.controller.gains;
  const ForceLoopGains fg{g.K_f, g.K_fv, g.K_fi, g.F_desired_N};
  const OperatingSetup s = make_operating_setup(e, t0_s, k_e_N_m, fg, estimate);
  const RobotLinearisation L = linearise(s);
  const Stability st = stability(sample_period_s > 0 ? sampled_open_loop(L.loop, sample_period_s)
                                                     : continuous_open_loop(L.loop));
  r.predicted_growth_rate_s = st.growth_rate_s;
  r.predicted_stable = st.stable;

  const StartedController ctl(*s.controller, {L.equilibrium.z_N_s + o.integral_kick_N_s});
  InitialState x0;
  x0.q_rad = L.equilibrium.q_rad;
  SimulationOptions so;
  so.end_time_s = o.duration_s;
  so.step_s = o.step_s;
  so.controller_timing =
      sample_period_s > 0 ? ControllerTiming::sampled : ControllerTiming::continuous;
  if (sample_period_s > 0) so.sample_period_s = sample_period_s;
  so.log_interval_s = sample_period_s > 0 ? std::min(sample_period_s, 1e-3) : 1e-3;
  so.max_penetration_m = 0.5;  // deep equilibria at small k_e; divergence is judged by growth
  so.max_joint_speed_rad_s = 50;
  const SimulationResult sim = simulate(s.plant, ctl, x0, so);
  r.status = to_string(sim.summary.status);
  r.end_time_s = sim.summary.end_time_s;
  std::vector<double> t, y;
  for (const TraceSample& ts : sim.trace) {
    t.push_back(ts.t_s);
    y.push_back(ts.measured_force_N - fg.F_desired_N);
    r.max_force_error_N = std::max(r.max_force_error_N, std::abs(y.back()));
  }
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= r.end_time_s - o.window_s)
      r.final_force_error_N = std::max(r.final_force_error_N, std::abs(y[i]));
  r.fitted_growth_rate_s = envelope_growth_rate(t, y, o.window_s, r.end_time_s / 3);
  r.simulated_stable = sim.summary.status == SimulationStatus::completed &&
                       std::isfinite(r.fitted_growth_rate_s) && r.fitted_growth_rate_s < 0;
  return r;
}

}  // namespace puma::gain_margins
