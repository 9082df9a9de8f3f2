// A golden set: a small table of reference numbers (rows of named signals) that a fresh
// run must reproduce within per-signal tolerances. Three kinds:
//   - an experiment trace: the ten thesis scenarios, downsampled every `period_s` (time
//     column t_s, then joint positions, rates and torques, the tool position, the
//     compliance-frame errors, the measured force, the force integral and V);
//   - the IK reference set: FK poses of fixed joint states and the eight IK solutions;
//   - the dynamics reference set: tau = RNE(q, qd, qdd), g(q) and the upper triangle of A(q).
// Tolerances are per signal and per time window (traces: 1 s windows; the other sets: one
// window), derived by golden_tolerance.hpp from the measured spread of variant runs.
#pragma once

#include <string>
#include <vector>

namespace puma::golden {

struct GoldenSet {
  std::string name;                  // "planar_dnl_case1", "ik_reference", "dynamics_reference"
  std::vector<std::string> signals;  // column names; traces: signals[0] == "t_s"
  std::vector<std::vector<double>> rows;
  // Traces: how the run ended, compared exactly (status) and within tolerance (end time).
  std::string status = "completed";
  double end_time_s = 0;
  // Provenance, written as "# key: value" header lines (not compared).
  std::vector<std::pair<std::string, std::string>> provenance;
};

// Column index of `signal`; throws std::invalid_argument naming the set when absent.
int column(const GoldenSet& s, const std::string& signal);

// Time-window index of a row: floor(t / window_s) for traces, 0 for the other sets.
int window_of(const GoldenSet& s, std::size_t row, double window_s);
int window_count(const GoldenSet& s, double window_s);
bool is_trace(const GoldenSet& s);

// CSV with "# key: value" provenance lines, "# status: ...", "# end_time_s: ...", the header
// line and rows at %.17g (read back bit for bit).
std::string to_csv(const GoldenSet& s);

// Parses to_csv() text. Throws std::invalid_argument naming `origin` and the line for a
// malformed file (missing header, ragged row, a field that is not a finite number, a "# key:"
// line or a column name given twice, a NUL byte).
GoldenSet parse_csv(const std::string& text, const std::string& name, const std::string& origin);

}  // namespace puma::golden
