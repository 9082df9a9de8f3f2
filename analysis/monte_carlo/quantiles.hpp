// The quantiles of the study's distributions: definition 7 of Hyndman & Fan
// (analysis/common/sample_quantile.hpp) at the levels every summary reports.
#pragma once

#include <array>
#include <vector>

#include "sample_quantile.hpp"

namespace puma::monte_carlo {

// The probabilities every summary reports: min, 5, 25, 50, 75, 95 %, max.
inline constexpr std::array<double, 7> kQuantileLevels = {0, 0.05, 0.25, 0.5, 0.75, 0.95, 1};

// Q(p) of `sorted` (ascending, not empty; p in [0, 1]). Throws std::invalid_argument otherwise.
using analysis::quantile;

// Q at each of kQuantileLevels of `values` (any order, not empty).
std::array<double, 7> quantiles(std::vector<double> values);

}  // namespace puma::monte_carlo
