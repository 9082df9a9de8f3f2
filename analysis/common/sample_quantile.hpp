// The sample quantile of the analysis programs' distributions: linear interpolation between
// order statistics (Hyndman & Fan 1996, definition 7, R's and NumPy's default): with v sorted
// ascending and h = (n - 1) p, Q(p) = v[floor h] + (h - floor h)(v[floor h + 1] - v[floor h]).
// Q(0) is the minimum and Q(1) the maximum.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

namespace puma::analysis {

// Q(p) of `sorted` (ascending, not empty; p in [0, 1]). Throws std::invalid_argument otherwise.
inline double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty set");
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("quantile level outside [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace puma::analysis
