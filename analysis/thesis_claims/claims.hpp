// The thesis' claims about its Ch. 3 experiments (§3.3.4, §3.4.4, §3.5; SPEC.md, "The
// thesis' claims"), evaluated on measured runs. Two pure steps:
//  1. extract_facts: one experiment's summary and trace rows -> the numbers the claims need
//     (ExperimentFacts), each over a stated time interval;
//  2. evaluate_claims: the facts of every experiment -> one Claim per thesis statement, with
//     an Evaluation per experiment (or per pair of experiments) and an overall verdict.
// No I/O, no clocks: identical inputs give identical claims (claims_report.hpp renders them).
//
// A measurement is "not evaluable (run diverged)" when the simulation stopped (diverged or
// failed) before the end of the interval it covers: a free-phase number is still evaluated on
// a run that diverged later, in contact. A claim whose interval no experiment covers (e.g. a
// run shortened before the contact phase) has no evaluation for it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "puma560/experiment/experiment.hpp"

namespace puma::claims {

enum class Verdict {
  holds,
  does_not_hold,
  not_evaluable,  // the run stopped before the end of what the claim measures
  not_measured,   // no experiment of the set covers what the claim measures
};

// "holds", "does not hold", "not evaluable (run diverged)", "not evaluable (not measured)".
const char* to_string(Verdict v) noexcept;

// The thresholds that turn the thesis' words into tests (written into claims.json).
struct Criteria {
  double order_factor = 10;                // "of order v": within [v / 10, 10 v]
  double settle_window_s = 0.5;            // "settled": from contact onset + this
  double force_tolerance_fraction = 0.05;  // force tracked: |F - F^d| within 5 % of F^d
  double recovery_limit_s = 0.5;           // "rapidly" / "handled": back in the band within this
  double event_window_s = 1.0;  // response to an environment event looked at for this long
  double onset_speed_fraction =
      0.05;                          // "almost zero" normal speed: 5 % of the free-phase peak speed
  double tangential_bound_m = 1e-3;  // hybrid phase: x_c, y_c errors below 1 mm
  double orientation_bound_deg = 0.1;     // and orientation below 0.1 degree
  double large_model_error_percent = 50;  // "de l'ordre de 50 % et plus"
  double marginal_ratio = 1.2;            // an ordering by less than this factor is called marginal
  double resolution_m =
      1e-6;  // errors both below this are flagged: the thesis' figures read 1e-5 m
};

// The force response to one change of the environment: a disturbance edge or a stiffness step.
struct EventResponse {
  std::string kind;         // "disturbance on", "disturbance off", "stiffness step"
  std::string description;  // e.g. "f^p 0 -> 5 N", "k_e 2000 -> 3000 N/m"
  double t_s = 0;
  double before = 0, after = 0;  // f^p (N) or k_e (N/m) before and after the event
  double window_end_s = 0;       // next event or t + event_window_s (capped at the run's end)
  double baseline_max_force_error_N = 0;  // max |F - F^d| over [t - 0.5 s, t)
  double peak_force_error_N = 0;          // max |F - F^d| over [t, window_end)
  double recovery_s = 0;  // last sample of the window with |F - F^d| above the tolerance,
                          // minus t (0: never left the band)
  int samples = 0;        // samples in the window
};

// What the claims need from one experiment. Errors are as in ExperimentRow: position |p^d - p|
// in frame 0, orientation as the rotation angle of R^d R^T (frame-independent), tangential
// error max(|x_c|, |y_c|) in the compliance frame (z_c, the force-controlled normal, excluded).
struct ExperimentFacts {
  // Identity (from the scenario; `file` is set by the caller, the scenario file's name).
  std::string file;
  std::string name, task,
      controller;                // task "planar" | "sphere"; controller "dnl_pid" | "passive_pid"
  std::string model_error_kind;  // "none" | "scaled" | "random_box"
  double model_error_percent = 0;
  bool has_disturbance = false, has_stiffness_steps = false;
  double F_desired_N = 10;
  double planned_end_s = 0;         // simulation.end_time_s
  double contact_mode_start_s = 0;  // the reference switches to the hybrid law here
  // Outcome.
  std::string status = "completed";  // "completed" | "diverged" | "failed"
  double reached_s = 0;              // time the simulation reached
  std::string message;               // diverged / failed: what and when
  // Free phase [0, contact_mode_start_s).
  bool free_present = false;
  double free_max_position_error_m = 0, free_rms_position_error_m = 0;
  double free_max_rotation_deg = 0, free_rms_rotation_deg = 0;
  double free_peak_desired_speed_m_s = 0;  // max |d p^d / dt| of the free phase
  double free_max_torque_ratio = 0;
  // Contact onset.
  double onset_time_s = -1;  // -1: never
  double onset_normal_speed_m_s = 0;
  double gap_at_contact_mode_start_m = 0;  // distance tool -> surface at the first hybrid sample
  int contact_releases = 0;
  // Hybrid phase [contact_mode_start_s, end]: whole, and settled from onset + settle window.
  bool contact_present = false;
  double settled_from_s = 0;
  int settled_samples = 0;
  double whole_rms_force_error_N = 0, whole_max_force_error_N = 0;
  double settled_rms_force_error_N = 0, settled_max_force_error_N = 0;
  double whole_max_tangential_error_m = 0, settled_max_tangential_error_m = 0;
  double whole_max_rotation_deg = 0, settled_max_rotation_deg = 0;
  // Settled, leaving out the settle window after each environment event ("quiet").
  double quiet_max_tangential_error_m = 0, quiet_max_rotation_deg = 0;
  Eigen::Vector3d settled_max_abs_orientation_control_deg = Eigen::Vector3d::Zero();
  // Limits over the whole run.
  double max_torque_ratio = 0;  // max_j |tau_j| / limit_j
  int max_torque_joint = 0;     // 1..6
  double max_torque_time_s = 0;
  double time_over_torque_limit_s = 0;          // total time with some |tau_j| > limit_j
  double last_over_torque_limit_s = -1;         // last such sample (-1: none)
  double settled_time_over_torque_limit_s = 0;  // of it, from onset + settle window on
  double settled_max_torque_ratio = 0;          // from onset + settle window on
  double min_joint_limit_margin_rad = 0;
  int min_joint_limit_margin_joint = 0;
  bool joint_limits_respected = true;
  std::vector<EventResponse> events;
};

// Extracts the facts of one run: `torque_limits_N_m` from the model the run used.
ExperimentFacts extract_facts(const Scenario& scenario, const JointVector& torque_limits_N_m,
                              const ExperimentSummary& summary,
                              const std::vector<ExperimentRow>& rows,
                              const Criteria& criteria = {});

// True when the run reached time t (completed runs reach their planned end).
bool reached(const ExperimentFacts& f, double t_s) noexcept;

// One claim on one subject (an experiment, or a pair "a vs b").
struct Evaluation {
  std::string subject;
  std::vector<std::string> runs;  // the experiments (names) it judges: one, or the pair
  Verdict verdict = Verdict::not_measured;
  std::vector<std::pair<std::string, double>> values;  // measured numbers, key with unit
  std::string measured;                                // one-line human-readable measured value
  std::string note;  // why it does not hold / why not evaluable / the reading used
};

// One claim under one stress variant V of a reference experiment E (variant_claims.hpp): the
// claims evaluated on the reference set with V in place of E, restricted to what judges V.
struct VariantVerdict {
  std::string variant;                                // V's scenario name
  std::string variant_of;                             // E's scenario name
  Verdict verdict = Verdict::not_measured;            // combine() of `evaluations`
  Verdict reference_verdict = Verdict::not_measured;  // combine() of the reference ones judging E
  Verdict set_verdict = Verdict::not_measured;        // the whole claim, V substituted for E
  std::string measured;                               // V's measured value(s)
  std::string note;                                   // why it does not hold / the reading used
  std::vector<Evaluation> evaluations;                // those of the substituted set that judge V
};

struct Claim {
  std::string id;      // "1a", "1b", ..., "11"
  std::string text;    // the claim, in English
  std::string source;  // thesis section and wording
  std::string thesis_value;
  std::string measurement;  // what is measured, precisely
  std::string criterion;    // when it holds
  std::vector<Evaluation> evaluations;
  Verdict verdict = Verdict::not_measured;
  std::string measured;     // the claim-level measured value (worst case, counts)
  std::string explanation;  // why it does not hold, or the reading used, or what is missing
  // Filled by evaluate_variants (variant_claims.hpp): one per variant whose reference
  // experiment this claim judges, in the variants' order. Empty from evaluate_claims.
  std::vector<VariantVerdict> variants;
};

// Every claim, in a fixed order, over the given experiments (any order; sorted by name inside).
std::vector<Claim> evaluate_claims(std::vector<ExperimentFacts> experiments,
                                   const Criteria& criteria = {});

// Overall verdict of a list of evaluations: any "does not hold" -> does not hold; else any
// "not evaluable" -> not evaluable; else all hold (at least one) -> holds; none -> not measured.
Verdict combine(const std::vector<Evaluation>& evaluations) noexcept;

// The "of order" reading: measured within [thesis / f, thesis * f] -> holds ("of the thesis'
// order"); below thesis / f -> holds ("better than the thesis' order: holds as an upper
// bound"); above thesis * f -> does not hold.
struct OrderReading {
  Verdict verdict;
  std::string reading;
};
OrderReading of_order(double measured, double thesis, double factor);

}  // namespace puma::claims
