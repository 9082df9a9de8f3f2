// The study's outputs from the complete per-draw set (one run, or merged shards):
// monte_carlo.json (format puma560-monte-carlo/1: per experiment and x the run counts, the
// divergence rate and the quantiles of every metric; every draw's residual against
// worst_case's KKT-verified local maxima), monte_carlo.md and one histogram figure (four panels,
// one a metric) per experiment and x, histograms/<experiment>_x<percent>.svg. Every file depends on
// the draws and the settings only (no timing, no paths), so a merge writes the same bytes.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "certified_check.hpp"
#include "shards.hpp"

namespace puma::monte_carlo {

// A metric of the study: its key in the files, its label, its unit.
struct MetricInfo {
  const char* key;
  const char* label;
  const char* unit;
  double DrawMetrics::*value;
  bool needs_settled;  // the settled contact phase (else: the free phase / the whole run)
};
const std::vector<MetricInfo>& metric_infos();

struct MetricSummary {
  std::size_t count = 0;              // completed draws with the metric measured
  std::array<double, 7> quantiles{};  // kQuantileLevels; zero when count == 0
  std::vector<double> values;         // sorted, for the histogram
};

struct LevelSummary {  // one experiment at one x
  std::string experiment;
  int percent = 0;
  std::size_t draws = 0, completed = 0, diverged = 0, failed = 0;
  double divergence_rate = 0;          // (diverged + failed) / draws
  std::vector<MetricSummary> metrics;  // metric_infos() order
};

std::vector<LevelSummary> summarise(const StudySettings& s, const std::vector<Draw>& draws);

// The standalone command of the full study (the report's step runs a small N).
std::string full_study_command();

std::string study_json(const StudySettings& s, const std::vector<LevelSummary>& levels,
                       const std::vector<ResidualCheck>& checks, bool bounds_loaded);
std::string study_markdown(const StudySettings& s, const std::vector<LevelSummary>& levels,
                           const std::vector<ResidualCheck>& checks);
// The four-panel histogram of one level.
std::string histogram_svg(const LevelSummary& level);
// The file name of that figure, relative to the output folder.
std::string histogram_file(const LevelSummary& level);

}  // namespace puma::monte_carlo
