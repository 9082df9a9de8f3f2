// control_comparison: every chapter-2 structure of lib/puma560/control run on the thesis' planar
// and 3-D contact tasks (the case-1 scenario files as they are: exact model, no disturbance,
// bilateral environment) with the same
// metrics, computed from the simulator's trace by the small functions below (not by
// lib/puma560/experiment, so that every structure is measured the same way; for the thesis
// controllers the two agree: tests/analysis/control_comparison).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/sim/simulate.hpp"
#include "tuning.hpp"

namespace puma::analysis {

// The metrics of one run. "Free phase": reference mode free motion; "hybrid phase": contact
// mode; "settled": contact mode from (first contact onset, or 0 when none) + settle window,
// as lib/puma560/experiment's ExperimentSummary. Errors against the *task* reference (not a pushed
// one): position |p^d - p| (m), orientation = angle of R^d R^T (deg); in the hybrid phase the
// position-controlled directions of the compliance frame x_c, y_c (max of |.|, m); force
// error |F - F^d| with F = k_e delta the measured force (1.85), N.
struct RunMetrics {
  std::string status = "completed";  // completed / diverged / failed (SimulationStatus)
  double end_time_s = 0;
  std::string message;  // the simulator's message when not completed
  bool free_present = false, contact_present = false, settled_present = false;
  double free_max_position_error_m = 0;
  double free_max_orientation_error_deg = 0;
  double hybrid_max_tangential_error_m = 0;          // whole contact phase, max(|x_c|, |y_c|)
  double hybrid_settled_max_tangential_error_m = 0;  // settled
  double hybrid_max_orientation_error_deg = 0;
  double hybrid_settled_max_orientation_error_deg = 0;
  double max_force_error_N = 0;  // contact mode
  double settled_max_force_error_N = 0;
  double settled_rms_force_error_N = 0;
  double peak_measured_force_N = 0;   // contact mode
  double force_overshoot_N = 0;       // max(0, peak - F^d)
  double onset_time_s = -1;           // first contact onset, -1 if none
  double onset_normal_speed_m_s = 0;  // delta_dot at it
  int contact_releases = 0;
  double peak_torque_ratio = 0;  // max_j max_t |tau_j| / limit_j
  int peak_torque_joint = 0;     // 1..6
  bool torque_limits_respected = true;
};

// The metrics above from a simulation of `reference` (the task's), with the tool's
// kinematics, the torque limits and F^d. With `law` (the thesis' hybrid controllers) the
// phase, F^d(t) and the free path (its guarded move) are the law's own, as in
// lib/puma560/experiment (contact mode from the sensed touch, F^d ramped); the other structures are
// measured on the reference's clock.
RunMetrics trace_metrics(const SimulationResult& sim, const TaskReference& reference,
                         const KinematicParameters& kinematics,
                         const JointVector& torque_limits_N_m, double F_desired_N,
                         double settle_window_s = 0.5, const HybridController* law = nullptr);

// One gain as the tuning rule produced it (a scalar is 1 x 1, a diagonal n x 1).
struct TunedGain {
  std::string name;  // e.g. "K_p"
  std::string unit;  // e.g. "N m/rad"
  Eigen::MatrixXd value;
};

// One structure on one task.
struct StructureRow {
  std::string task;            // "planar" / "sphere"
  std::string id;              // e.g. "raibert_craig_pinv"
  std::string label;           // table text
  std::string equations;       // thesis equations / figure
  std::string force_handling;  // how the contact force is obtained
  std::string gains;           // the gains used (text)
  std::string rule;            // the tuning rule that produced them (tuning.hpp kRule*)
  std::vector<TunedGain> tuned_gains;
  bool applicable = true;
  std::string note;  // why not applicable, or a remark
  RunMetrics metrics;
};

struct ComparisonSettings {
  std::string
      scenarios_dir;   // holds planar_{dnl,passive}_case1.json, sphere_{dnl,passive}_case1.json
  bool quick = false;  // runs end 0.6 s after the planned contact time, RK4 step 0.2 ms
  double settle_window_s = 0.5;
};

// The ids of the structures, in table order.
const std::vector<std::string>& structure_ids();

// The task setups of the comparison: the experiment of the DNL (and Passive) case-1 scenario
// of the task, with the quick end time applied. Throws ScenarioError for a bad file.
struct TaskSetup {
  std::string task;  // "planar" / "sphere"
  Experiment dnl, passive;
  double contact_time_s = 0;
  // The tuning pose (tuning.hpp): q_c = the joint reference at the planned contact, the
  // estimate's inertias there in the task's compliance frame at contact (`pose`) and in the
  // base frame (`pose_base`, R_c0 = I: the frame of the active-stiffness K_c).
  TuningPose pose, pose_base;
};
TaskSetup make_task_setup(const ComparisonSettings& s, const std::string& task);

// The controller of structure `id` (any but the thesis' dnl_pid, passive_pid) on the task,
// with the tuning rule's gains (tuning.hpp); fills row's label, equations, force handling,
// gains, rule and tuned gains. Throws std::invalid_argument for an unknown id.
std::unique_ptr<Controller> make_structure_controller(const TaskSetup& setup, const std::string& id,
                                                      StructureRow& row);

// Builds and runs one structure on one task (deterministic; safe to call from several
// threads on the same setup).
StructureRow run_structure(const TaskSetup& setup, const std::string& id,
                           const ComparisonSettings& s);

}  // namespace puma::analysis
