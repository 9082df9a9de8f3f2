// Scenario files of the thesis experiments (SPEC.md, Ch. 3): one JSON schema,
// "format": "puma560-scenario/1", and a validating loader. Every key is required (files are
// explicit; scenario_to_json writes a complete file from the structs, so the library
// defaults are easy to start from), unknown and repeated keys are rejected (typos and
// ambiguities are caught), and every error names the file, the key path (e.g.
// controller.gains.Kp[2]) and what was expected.
//
// Schema (units in the key names; angles in degrees in the file, radians in the structs):
//   format, name, description: strings; model: optional path of a model data file (absent:
//   the embedded model); tool_length_m: l6 (copied into the task parameters);
//   model_error: {"kind": "none"} | {"kind": "scaled", "percent"}
//              | {"kind": "random_box", "percent", "seed"};
//   controller: {"type": string, "friction_compensation": bool,
//     "pseudo_inverse": "euclidean" | "inertia_weighted",
//     "contact_entry" (optional; absent: {"rule": "clock", "force_ramp_s": 0}):
//       {"rule": "clock", "force_ramp_s"} | {"rule": "sensed_touch", "approach_speed_m_s",
//        "touch_window_s", "force_ramp_s"} (ContactTransition),
//     "passive_damping" (optional; absent: "joint"): "joint" | "position_directions",
//     "gains": {Kp, Kv, Lambda, K_D (diagonals,
//     3 entries for the planar task, 6 for the sphere task), K_f, K_fv, K_fi, F_desired_N}}:
//     dnl_pid needs Kp, Kv (and rejects Lambda, K_D); passive_pid needs Lambda, K_D (and rejects
//     Kp, Kv); any other type accepts any of the four; every type needs the force gains;
//   task: {"kind": "planar", PlanarTaskParameters fields} | {"kind": "sphere",
//     SphereTaskParameters fields}, without tool_length_m (top level), _rad fields as _deg;
//   environment: {contact: "unilateral" | "bilateral", M_e_kg, B_e_N_s_m, k_e: {initial_N_m, steps:
//   [{time_s, stiffness_N_m}]},
//     disturbance: {start_s, duration_s, amplitude_N, applied_to (optional; absent:
//       "environment"): "environment" | "measured_force"},
//     dynamics (optional; absent: "mass_damper_spring"): "mass_damper_spring" | "rigid_surface",
//     sensor (optional; absent: "penetration"): "penetration" | "interaction_force",
//     standoff_m (optional; absent: 0)} (the surface follows from the task, moved inward by
//     standoff_m). The optional keys default to the behaviour of files written before them;
//     scenario_to_json writes them all;
//   simulation: {integrator: "rk4" | "dopri5", step_s, max_step_s, absolute_tolerance,
//     relative_tolerance, end_time_s, controller_sample_period_s: number | "continuous",
//     log_interval_s, max_joint_speed_rad_s, max_penetration_m, event_time_tolerance_s,
//     max_steps and max_trace_samples (optional integers; absent: 2e6 and 2e5, the limits a
//     run is refused beyond at load time, SimulationOptions)}.
//     Joint locking follows from the task: the planar task locks joints 1, 4, 6.
//   Together, the keys must let the planned contact happen: with sensed_touch, the guarded
//   move crosses standoff_m before end_time_s, and force_ramp_s ends within the contact phase.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/environment/contact_model.hpp"
#include "puma560/model/model.hpp"
#include "puma560/sim/simulate.hpp"
#include "puma560/trajectory/planar_task.hpp"
#include "puma560/trajectory/sphere_task.hpp"

namespace puma {

// Thrown for every problem with a scenario file: the message names the file, the key and
// what was expected.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::string_view kScenarioFormat = "puma560-scenario/1";

enum class ModelErrorKind { none, scaled, random_box };

struct ModelErrorSpec {
  ModelErrorKind kind = ModelErrorKind::none;
  double percent = 0;      // scaled: every inertial parameter times (1 + percent/100);
                           // random_box: each one uniform in +-percent %
  std::uint64_t seed = 0;  // random_box only
};

struct ControllerGains {
  // Diagonals; empty when the key is absent (allowed only where the type does not need it).
  std::vector<double> Kp, Kv, Lambda, K_D;
  double K_f = 100;
  double K_fv = 500;
  double K_fi = 100;
  double F_desired_N = 10;  // F^d, SPEC.md default
};

struct ControllerSpec {
  std::string type = "dnl_pid";  // "dnl_pid", "passive_pid", or another controller's name
  // Whether the controller's model contains the joint friction (1.80) (its H_hat, and the
  // passive law's friction term). SPEC.md: friction is not in the controller's model unless
  // the scenario says so; the plant always has it.
  bool friction_compensation = false;
  // dnl_pid: the generalised inverse of S J_c, "euclidean" (the thesis) or "inertia_weighted".
  PseudoInverse pseudo_inverse = PseudoInverse::euclidean;
  // How contact mode starts and F^d rises (hybrid laws); the passive law's damping.
  ContactTransition contact_entry;
  PassiveDamping passive_damping = PassiveDamping::joint;
  ControllerGains gains;
};

enum class TaskKind { planar, sphere };

struct Scenario {
  // Where it was read from (parse_scenario's origin: the file path for load_scenario_file),
  // named in the errors about the scenario (origin_of); empty for a scenario built in code.
  // Not part of the scenario: scenario_to_json does not write it.
  std::string origin;
  std::string name;
  std::string description;
  std::optional<std::string> model_path;  // absent: the embedded model
  double tool_length_m = 0.1;             // also in the task parameters (kept equal)
  ModelErrorSpec model_error;
  ControllerSpec controller;
  std::variant<PlanarTaskParameters, SphereTaskParameters> task = PlanarTaskParameters{};
  EnvironmentParameters environment;  // surface left at its default (set from the task)
  SimulationOptions simulation;

  TaskKind task_kind() const noexcept {
    return std::holds_alternative<PlanarTaskParameters>(task) ? TaskKind::planar : TaskKind::sphere;
  }
  // Dimension of the gain diagonals: 3 for the planar task (x, z, phi), 6 for the sphere.
  int task_dimension() const noexcept { return task_kind() == TaskKind::planar ? 3 : 6; }
};

// The scenario's origin for messages: the file it was read from, or "scenario 'NAME'" for one
// built in code.
std::string origin_of(const Scenario& s);

// Parses and validates scenario JSON text; `origin` names the source in error messages and
// is kept in Scenario::origin. A key given twice, a NUL byte or nesting deeper than 64 levels
// is an error like an unknown key (lib/puma560/io/strict_json.hpp). Throws ScenarioError.
Scenario parse_scenario(std::string_view text, std::string_view origin);

// Reads, parses and validates a scenario file. Throws ScenarioError (also when the file
// cannot be read, is not a regular file, e.g. a directory or a FIFO, or is larger than
// 16 MiB: lib/puma560/io/data_file.hpp).
Scenario load_scenario_file(const std::string& path);

// A complete scenario file (every key), 2-space indented: two scenarios are the same when their
// documents are (numbers within a relative 1e-13: the degree conversion of angles is not
// bit-exact). parse_scenario(scenario_to_json(s)) is s for any valid s.
std::string scenario_to_json(const Scenario& s);

// A complete scenario with the library defaults: the task struct's defaults, the SPEC.md
// gains of the given controller type for that task, environment and simulation defaults.
Scenario default_scenario(TaskKind kind, const std::string& controller_type = "dnl_pid");

// The model a scenario runs on: the embedded model, or its model file (a relative path is
// taken relative to `base_dir` when it is not empty). Throws ModelError, naming the scenario
// (origin_of), the key 'model' and the model file's own message.
Model scenario_model(const Scenario& s, const std::string& base_dir = "");

}  // namespace puma
