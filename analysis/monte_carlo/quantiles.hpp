// The quantiles of the study's distributions: linear interpolation between order statistics
// (Hyndman & Fan 1996, definition 7, R's and NumPy's default): with v sorted ascending and
// h = (n - 1) p, Q(p) = v[floor h] + (h - floor h)(v[floor h + 1] - v[floor h]).
// Q(0) is the minimum and Q(1) the maximum.
#pragma once

#include <array>
#include <vector>

namespace puma::monte_carlo {

// The probabilities every summary reports: min, 5, 25, 50, 75, 95 %, max.
inline constexpr std::array<double, 7> kQuantileLevels = {0, 0.05, 0.25, 0.5, 0.75, 0.95, 1};

// Q(p) of `sorted` (ascending, not empty; p in [0, 1]). Throws std::invalid_argument otherwise.
double quantile(const std::vector<double>& sorted, double p);

// Q at each of kQuantileLevels of `values` (any order, not empty).
std::array<double, 7> quantiles(std::vector<double> values);

}  // namespace puma::monte_carlo
