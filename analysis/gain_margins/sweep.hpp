// The gain-margin sweep: for every (scenario, task point, model error) case, the implemented
// force loop linearised about its contact equilibrium (robot_linearisation.hpp) at the thesis'
// gains and k_e, with
//  - continuous and sampled (ZOH, each T_s) stability, gain and phase margins, and the gain
//    factor kappa that reaches the boundary from the eigenvalues (the cross-check);
//  - the reduced point-mass loops (point_mass_loop.hpp) with m = Lambda_nn and m = 1/mu, their
//    Routh region and roots against the full model's eigenvalues;
//  all under the sensor reading the scenario simulates (sensor_reading.hpp); and, side by side,
//  the same case (first task point, first model error) under each of the three readings with the
//  scenario's other settings (reading_comparison);
//  - the Routh region of the full model in (K_f, K_fv, K_fi): smallest stable K_fv and largest
//    stable K_fi at the thesis' other gains;
//  - a k_e scan over [k_min, k_max] (log grid) and, per T_s, the stable interval of k_e that
//    contains the thesis' k_e (bisection of its ends);
//  - the position loop in free motion at the same pose: damping and natural frequency of its
//    eigenvalues, and the largest T_s that keeps it stable.
// Deterministic: cases are independent, run on `threads` threads, results in case order.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "linear_loop.hpp"
#include "point_mass_loop.hpp"
#include "puma560/experiment/experiment.hpp"

namespace puma::gain_margins {

struct SweepSettings {
  std::vector<std::string> scenario_files;
  std::vector<int> points_per_task = {0, 1, 2};  // 0: contact onset, 1: mid-path, 2: end of path
  std::vector<double> model_error_percent = {0, 50, 100};
  std::vector<double> sample_periods_s = {1e-4, 5e-4, 1e-3, 2e-3, 5e-3};
  double k_e_min_N_m = 1e2, k_e_max_N_m = 1e6;
  int k_e_points_per_decade = 4;
  int bisection_steps = 12;
  double thesis_k_e_N_m = 2000;
  // Also analyse the first point and model error of every scenario under all three readings.
  bool compare_readings = true;
};

struct LoopResult {            // one timing (continuous or one T_s) at the thesis point
  double sample_period_s = 0;  // 0: continuous
  Stability stability;
  Margins margins;
  KappaBoundaries kappa;  // from the eigenvalues
};

struct ReducedModel {
  std::string name;    // "Lambda_nn" or "mobility"
  double mass_kg = 0;  // robot-side m (the reading's environment terms added by the model)
  SensorReading reading = SensorReading::moving_mass_penetration;
  std::vector<double> polynomial;  // a0 s^3 + a1 s^2 + a2 s + a3
  PointMassRouth routh;
  std::vector<std::complex<double>> roots;
  // The largest relative distance from a root to the nearest eigenvalue of the full model.
  double worst_root_mismatch = 0;
};

struct KeInterval {  // the stable interval of k_e containing the thesis' k_e
  double sample_period_s = 0;
  bool thesis_stable = false;
  // Lower/upper ends (bisected); lower = k_e_min when stable down to the scan's end (then
  // lower_bounded = false), likewise upper.
  double lower_N_m = 0, upper_N_m = 0;
  bool lower_bounded = false, upper_bounded = false;
  std::vector<int> scan_stable;  // per scan point: 1 stable, 0 unstable, -1 no equilibrium
};

struct PositionLoopResult {
  double slowest_rate_s = 0;                     // -max Re lambda (continuous)
  double min_damping = 0;                        // min zeta over complex pairs (1 when all real)
  double natural_frequency_rad_s = 0;            // |lambda| of the least damped pair
  double max_stable_sample_period_s = 0;         // bisected
  std::vector<double> growth_per_sample_period;  // per settings T_s: ln(max|z|)/T
};

struct CaseResult {
  std::string scenario, controller, pseudo_inverse;
  SensorReading reading = SensorReading::moving_mass_penetration;  // the one analysed
  bool scenario_reading = true;  // whether it is the one the scenario simulates
  int point = 0;
  double t0_s = 0;
  double model_error_percent = 0;
  bool equilibrium_found = false;
  std::string failure;
  JointVector q_rad = JointVector::Zero();
  double z_N_s = 0, bracket_N = 0;
  double Lambda_nn_kg = 0, mobility_per_kg = 0, mobility_weighted_per_kg = 0;
  std::vector<std::complex<double>> eigenvalues;  // continuous, full model
  std::vector<LoopResult> loops;                  // continuous first, then each T_s
  std::vector<ReducedModel> reduced;
  double min_stable_K_fv = 0,
         max_stable_K_fi = 0;   // full model, continuous (0 / inf: none in range)
  std::vector<KeInterval> k_e;  // continuous first, then each T_s
  PositionLoopResult position;
};

struct SweepResult {
  SweepSettings settings;
  std::vector<double> k_e_scan_N_m;
  std::vector<CaseResult> cases;  // the scenarios' own readings
  // Per scenario, its first task point and model error under each reading of
  // kAllSensorReadings, in that order (empty unless settings.compare_readings).
  std::vector<CaseResult> reading_comparison;
};

using ProgressFn = std::function<void(int done, int total)>;
SweepResult run_sweep(const SweepSettings& s, int threads, const ProgressFn& progress = {});

// One case: the experiment's force loop at task point `point` with a model error of
// `model_error_percent`, under the experiment's own reading, with the settings' T_s and the
// k_e scan `k_e_scan_N_m` (may be empty: no k_e intervals).
CaseResult analyse_case(const Experiment& e, const SweepSettings& s,
                        const std::vector<double>& k_e_scan_N_m, int point,
                        double model_error_percent);

// The experiment made again from its scenario with the environment's dynamics and sensor of `r`.
Experiment with_sensor_reading(const Experiment& e, SensorReading r);

// Task point `index` (0 onset, 1 mid-path, 2 end) of an experiment's reference [s].
double task_point_time_s(const Experiment& e, int index);

// The controller's model for a model error of `percent` (SPEC.md: inertial parameters times
// 1 + percent/100), friction as the scenario says.
DynamicModel estimate_with_error(const Experiment& e, double percent);

}  // namespace puma::gain_margins
