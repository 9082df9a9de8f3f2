// A fresh run against its golden set: per signal the largest |fresh - golden| and its ratio
// to the tolerance of its window, the status and end time of traces, and the verdict.
#pragma once

#include <string>
#include <vector>

#include "golden_set.hpp"
#include "golden_tolerance.hpp"

namespace puma::golden {

struct SignalDeviation {
  std::string signal;
  double max_abs_deviation = 0;
  double deviation_at_worst = 0;  // |fresh - golden| at the row of the worst ratio
  double tolerance = 0;           // at the row of the worst ratio
  double worst_ratio = 0;         // max over rows of |fresh - golden| / tolerance
  double at = 0;                  // time (traces) or row index of the worst ratio
};

struct SetComparison {
  std::string name;
  bool pass = false;
  std::string golden_status, fresh_status;
  double end_time_deviation_s = 0, end_time_tolerance_s = 0;
  std::size_t golden_rows = 0, fresh_rows = 0, compared_rows = 0;
  std::vector<SignalDeviation> signals;
  std::vector<std::string> problems;  // every reason it fails, readable
};

SetComparison compare_set(const GoldenSet& golden, const SetTolerances& tolerances,
                          const ToleranceRule& rule, const GoldenSet& fresh);

}  // namespace puma::golden
