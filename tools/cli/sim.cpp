// puma sim: run one scenario file (a thesis experiment, lib/puma560/scenario) through the
// closed-loop simulator with its hybrid controller, and write the CSV trace and the summary JSON
// (lib/puma560/experiment). Deterministic: the same file gives byte-identical output.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "common_options.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/in_progress_marker.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma sim --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "run a scenario file (a thesis experiment) and write its trace and summary",
    .description = R"(Runs the closed-loop simulation a scenario file describes (format
puma560-scenario/1, see scenarios/): the PUMA 560 with friction, the environment of
(1.84)-(1.85), the hybrid DNL/PID or Passive/PID controller with the scenario's
model error, from the inverse kinematics of the first trajectory sample at rest.
With --out DIR it writes DIR/trace.csv (one row per logged sample: time, mode,
contact flag, q, q_dot, torques, tool position and its desired value, errors in the
base and the compliance frames, forces, normal velocity, penetration, sigma_min,
force integral, Lyapunov V) and DIR/summary.json (per phase: errors, force error,
peak torques against the limits, joint-limit margin, sigma_min) and prints a short
summary; without --out it prints summary.json.)",
    .notes = {R"(Exit status: 0 when the simulation completed, 1 when it diverged or failed (the
summary says when and why), 2 on bad usage or a bad scenario file.)"},
};

namespace fs = std::filesystem;

std::string text_summary(const Experiment& e, const ExperimentResult& r) {
  const ExperimentSummary& s = r.summary;
  const SimulationStatus status = s.simulation.status;
  std::string out = "puma sim: " + s.name + " (" + e.scenario.controller.type + ")\n";
  out += std::string("  status ") +
         (status == SimulationStatus::completed  ? "completed"
          : status == SimulationStatus::diverged ? "DIVERGED"
                                                 : "FAILED") +
         " at t = " + significant(s.simulation.end_time_s, 6) + " s" +
         (s.simulation.message.empty() ? "" : ": " + s.simulation.message) + "\n";
  if (s.free_motion.present)
    out += "  free motion  max |e_p| " + scientific(s.free_motion.max_position_error_m, 3) +
           " m, max |e_o| " + scientific(s.free_motion.max_orientation_error_deg, 3) + " deg\n";
  if (s.contact.present) {
    const PhaseSummary& c = s.contact;
    const auto& e_c = c.settled_max_abs_compliance_error_m;
    out += "  contact      onset t = " + fixed(s.contact_onset_time_s, 4) + " s at normal speed " +
           scientific(s.contact_onset_normal_speed_m_s, 3) +
           " m/s; settled (t >= " + significant(c.settled_from_s, 3) +
           " s):\n               max |e_c| x " + scientific(e_c[0], 3) + " y " +
           scientific(e_c[1], 3) + " z " + scientific(e_c[2], 3) + " m, max |e_o| " +
           scientific(c.settled_max_abs_orientation_error_deg.maxCoeff(), 3) +
           " deg, max |F - F^d| " + scientific(c.settled_max_force_error_N, 3) + " N\n";
  }
  out += std::string("  joint limits ") + (s.joint_limits_respected ? "respected" : "VIOLATED") +
         ", torque limits " + (s.torque_limits_respected ? "respected" : "EXCEEDED") + "\n";
  return out;
}

struct SimSettings {
  std::string file;
  std::optional<std::string> out;
  bool quiet = false;
  bool check = false;
};

void declare_sim_options(CommandOptions& o, SimSettings& s) {
  o.positional(
       "FILE",
       "the scenario file (JSON; a regular file of at most 16 MiB, each key\nknown and given once)",
       [&s](const std::string& text) { s.file = text; })
      ->required();
  add_out_option(o,
                 "write trace.csv and summary.json into DIR (created); DIR/IN_PROGRESS\n"
                 "marks a run that has not finished (running, or killed)",
                 s.out);
  o.flag("--quiet", "with --out: print nothing", s.quiet);
  o.flag("--check",
         "do not simulate: check that the desired trajectory is reachable by IK inside\n"
         "the joint limits, sigma_min >= 0.02, joint margin >= 5 deg, |sin beta| >= sin 10 deg\n"
         "(exit 1 when a margin is not met)",
         s.check);
}

int run_sim(const SimSettings& s) {
  const std::string& file = s.file;
  const Scenario scenario = load_scenario_file(file);
  const Experiment experiment =
      make_experiment(scenario, std::filesystem::path(file).parent_path().string());
  if (s.check) {
    // make_experiment already refused an unreachable task; report the margins.
    const bool ok = meets(experiment.reachability);
    std::cout << "puma sim --check: " << scenario.name << ": "
              << (ok ? "reachable, inside the joint limits, away from singularities"
                     : "reachable but closer to a limit or a singularity than the criteria allow")
              << "\n  " << to_string(experiment.reachability) << "\n";
    return ok ? 0 : 1;
  }
  const std::optional<std::string>& out = s.out;
  if (out) {
    // The folder says a run is in progress until both files are written, and keeps no
    // summary of an earlier run beside a trace that is not its own.
    create_out_directory(*out);
    begin_output_run(*out, "puma sim", {"summary.json", "trace.csv"});
  }
  const ExperimentResult result = run_experiment(experiment);
  const std::string summary = summary_json(experiment, result);
  if (out) {
    write_file_atomically(fs::path(*out) / "trace.csv", trace_csv(result.rows));
    write_file_atomically(fs::path(*out) / "summary.json", summary);
    finish_output_run(*out);
    if (!s.quiet) std::cout << text_summary(experiment, result);
  } else {
    std::cout << summary;
  }
  return result.summary.simulation.status == SimulationStatus::completed ? 0 : 1;
}

}  // namespace

Command sim_command() { return make_command("sim", kHelp, declare_sim_options, run_sim); }

}  // namespace puma::cli
