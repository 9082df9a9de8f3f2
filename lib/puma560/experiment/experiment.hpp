// One thesis experiment from a scenario file (lib/puma560/scenario): the plant (true model with
// friction, the environment surface of the task), the controller's estimate (the scenario's
// model error), the hybrid controller (lib/puma560/control), the initial state (the inverse
// kinematics of the first trajectory sample, followed continuously by the reachability
// check, at rest), then the simulation and its post-processing into the rows of the CSV
// trace and the per-phase summary that `puma sim` writes.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/simulate.hpp"
#include "puma560/trajectory/reachability.hpp"

namespace puma {

struct Experiment {
  Scenario scenario;
  Model model;
  DynamicModel truth;     // the plant
  DynamicModel estimate;  // the controller's model
  SimulationModel plant;
  std::shared_ptr<const TaskReference> reference;
  std::shared_ptr<const HybridController> controller;
  InitialState initial_state;
  ReachabilityReport reachability;  // of the desired trajectory (checked before running)
};

// Builds everything a scenario describes. Throws ScenarioError when the controller type is
// not one of dnl_pid / passive_pid or the task is not reachable inside the joint limits
// (the message carries the reachability report), ModelError for a bad model file; each
// message starts with the scenario's file (origin_of).
Experiment make_experiment(const Scenario& scenario, const std::string& base_dir = "");

// `reference` with the controller's model replaced by the estimate `model_error` describes:
// the experiment make_experiment builds for the scenario with that model_error (the plant,
// the task reference, the reachability report and the initial state do not depend on the
// estimate, so they are kept, not recomputed). For studies over many estimates of one
// scenario (analysis/monte_carlo). Throws ScenarioError like make_experiment,
// std::invalid_argument for a model error the estimate cannot take.
Experiment with_model_error(const Experiment& reference, const ModelErrorSpec& model_error);

// One row of the trace (one logged sample), everything derived from the state.
struct ExperimentRow {
  double t_s = 0;
  ControlMode mode = ControlMode::free_motion;
  bool in_contact = false;
  JointVector q_rad, qd_rad_s, tau_N_m;
  Eigen::Vector3d p_m, pd_m;              // tool point, actual and desired, frame 0
  Eigen::Vector3d e_base_m;               // p^d - p, frame 0
  Eigen::Vector3d e_base_rot_rad;         // rotation vector of R^d R^T, frame 0
  Eigen::Vector3d e_compliance_m;         // R_c0 (p^d - p): x_c, y_c, z_c (z_c: inward normal)
  Eigen::Vector3d e_orientation_rad;      // control orientation errors (planar: phi, 0, 0;
                                          // spatial: Euler alpha, beta, gamma), base frame
  double measured_force_N = 0;            // k_e delta (1.85)
  double contact_force_N = 0;             // f of (1.84)
  double desired_force_N = 0;             // F^d in contact mode, else 0
  Eigen::Vector3d force_compliance_N;     // measured force the tool exerts, compliance frame
  Eigen::Vector3d moment_compliance_N_m;  // and its moment at E (point contact: zero)
  double normal_velocity_m_s = 0;         // z_c . v_0E: inward positive
  double penetration_m = 0;
  double sigma_min = 0;  // of S J_c (0 where the law could not be evaluated)
  double force_integral_N_s = 0;
  double lyapunov_V_J = 0;  // passive: 1/2 r^T A r (true A); 0 for DNL
};

struct PhaseSummary {
  bool present = false;
  double start_s = 0, end_s = 0;
  int samples = 0;
  double max_position_error_m = 0, rms_position_error_m = 0;             // |p^d - p|, base frame
  double max_orientation_error_deg = 0, rms_orientation_error_deg = 0;   // rotation angle
  Eigen::Vector3d max_abs_compliance_error_m = Eigen::Vector3d::Zero();  // per axis x_c, y_c, z_c
  Eigen::Vector3d max_abs_orientation_error_deg = Eigen::Vector3d::Zero();  // control coordinates
  // Force (contact phase): over the whole phase and after the settling window.
  double max_force_error_N = 0, rms_force_error_N = 0;
  double settled_from_s = 0;  // start of the "settled" statistics
  Eigen::Vector3d settled_max_abs_compliance_error_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d settled_max_abs_orientation_error_deg = Eigen::Vector3d::Zero();
  double settled_max_force_error_N = 0;
  double settled_rms_force_error_N = 0;
  double max_force_N = 0;
  JointVector peak_abs_torque_N_m = JointVector::Zero();
  JointVector peak_torque_ratio = JointVector::Zero();  // |tau| / limit
  double min_joint_limit_margin_rad = 0;
  int min_joint_limit_margin_joint = 0;  // 1..6
  double min_sigma_min = 0;
};

struct ExperimentSummary {
  std::string name;
  SimulationSummary simulation;
  PhaseSummary free_motion, contact;
  double contact_onset_time_s = -1;           // first onset, -1 if none
  double contact_onset_normal_speed_m_s = 0;  // delta_dot at the first onset
  int contact_releases = 0;
  bool joint_limits_respected = true;
  bool torque_limits_respected = true;
};

struct ExperimentResult {
  SimulationResult simulation;
  std::vector<ExperimentRow> rows;
  ExperimentSummary summary;
};

struct ExperimentOptions {
  double settle_window_s = 0.5;  // contact statistics "settled": from onset + this
};

ExperimentResult run_experiment(const Experiment& e, const ExperimentOptions& options = {});

// The columns of the trace, in the order of trace.csv (rotation errors in degrees, mode and
// in_contact as 0/1): one list for the CSV and for every other reader of a run (the Python
// module's named columns).
inline constexpr std::size_t kTraceColumnCount = 53;
const std::array<std::string_view, kTraceColumnCount>& trace_column_names();
std::array<double, kTraceColumnCount> trace_column_values(const ExperimentRow& r);

// The CSV trace (header line, then one line per row, %.9g) and the summary as JSON text
// (%.17g numbers, keys in a fixed order): byte-identical for identical inputs.
std::string trace_csv(const std::vector<ExperimentRow>& rows);
std::string summary_json(const Experiment& e, const ExperimentResult& r);

}  // namespace puma
