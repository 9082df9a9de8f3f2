// The whole lyapunov_check run: the skew-symmetry sweep, the passive experiments of a
// scenario folder (every file whose name contains "passive"), and the certified bounds.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "certified_bounds.hpp"
#include "passive_runs.hpp"
#include "skew_check.hpp"

namespace puma::lyapunov {

struct Settings {
  long samples = 100000;       // skew-symmetry states
  long bound_samples = 20000;  // random configurations against the certified bounds
  std::uint64_t seed = 1;
  int threads = 2;
  double max_rate_rad_s = 3.0;  // |qd_k| of the random states
  std::string scenarios_dir;    // every *passive*.json in it
  double end_time_s = -1;       // < 0: each scenario's own
  int identity_samples = 200;
  CertificationSettings certification;
  std::string model_file;  // for the skew check and the bounds; empty: embedded
};

struct Result {
  Settings settings;
  SkewCheckResult skew;
  std::vector<RunCheck> runs;
  CertificationResult bounds;
  double seconds_skew = 0, seconds_runs = 0, seconds_bounds = 0;  // timing (not in the JSON)
};

using Progress = std::function<void(const std::string&)>;

// Throws std::invalid_argument for bad settings or a missing/empty scenario folder (the
// caller maps it to exit status 2).
Result run_lyapunov_check(const Settings& s, const Progress& progress = {});

}  // namespace puma::lyapunov
