// The files of control_comparison: control_comparison.json (format
// puma560-control-comparison/1: settings, per task the rows in structure order with their
// metrics; no timings, so byte-identical for any --threads), control_comparison.md (one
// table per task, a row per structure) and the one-screen summary.
#pragma once

#include <string>
#include <vector>

#include "comparison.hpp"

namespace puma::analysis {

std::string comparison_json(const ComparisonSettings& s, const std::vector<StructureRow>& rows);
std::string comparison_markdown(const ComparisonSettings& s, const std::vector<StructureRow>& rows);
std::string comparison_summary(const std::vector<StructureRow>& rows);

}  // namespace puma::analysis
