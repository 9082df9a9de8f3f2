// Per-signal tolerances of a golden set, derived from measured spread rather than guessed:
// the reference run is repeated as variants (tools/regen-golden: the integration step
// halved, and a second compiler optimisation level), and for every signal and time window
//   tolerance = max(safety * max over variants and rows of |variant - reference|,
//                   relative_floor * max(1, max |reference|)).
// The floor keeps a tolerance from being exactly zero where every variant agrees to the bit.
// The manifest (tests/golden/traces/manifest.json) stores them with the spreads and the
// provenance of the regeneration.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "golden_set.hpp"

namespace puma::golden {

struct ToleranceRule {
  double safety = 10;
  double relative_floor = 1e-12;
  double window_s = 1.0;  // trace windows; the other sets have one window
};

struct SignalTolerance {
  std::vector<double> tolerance;  // per window
  std::vector<double> spread;     // per window: the measured max |variant - reference|
};

struct SetTolerances {
  std::string name;
  std::map<std::string, SignalTolerance> signals;
  double end_time_tolerance_s = 0;
  bool status_agrees = true;  // every variant ended with the reference's status
};

// Throws std::invalid_argument when a variant has other signals than the reference.
SetTolerances derive_tolerances(const GoldenSet& reference, const std::vector<GoldenSet>& variants,
                                const ToleranceRule& rule);

// Tolerance of `signal` at row `row` of the golden set (its window's; the last window's for
// rows past the windows the variants covered).
double tolerance_at(const SetTolerances& t, const GoldenSet& golden, const std::string& signal,
                    std::size_t row, const ToleranceRule& rule);

struct Manifest {
  ToleranceRule rule;
  std::map<std::string, std::string> generated;  // commit, compiler, flags, date, reason (each
                                                 // optional)
  std::vector<std::string> variants;             // what each variant changed
  std::vector<SetTolerances> sets;
};

std::string manifest_json(const Manifest& m);
// Throws std::invalid_argument naming `origin` and the key for a malformed manifest: not
// valid JSON, a key given twice or unknown, a missing key, a wrong type, a number out of range.
Manifest parse_manifest(const std::string& text, const std::string& origin);
const SetTolerances& find_set(const Manifest& m, const std::string& name);

// Throws std::invalid_argument naming `origin` and the key unless `t` gives exactly the
// signals of `golden` (none missing, none unknown), each with one tolerance a window of
// `rule` (a missing signal was an internal error, an unknown one passed unread, a single
// window's tolerance was applied to a run of eleven).
void check_tolerances_fit(const SetTolerances& t, const GoldenSet& golden,
                          const ToleranceRule& rule, const std::string& origin);

}  // namespace puma::golden
