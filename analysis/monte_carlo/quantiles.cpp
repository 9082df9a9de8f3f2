// Quantiles, definition 7 (quantiles.hpp).
#include "quantiles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace puma::monte_carlo {

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty set");
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("quantile level outside [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

std::array<double, 7> quantiles(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::array<double, 7> q{};
  for (std::size_t k = 0; k < kQuantileLevels.size(); ++k)
    q[k] = quantile(values, kQuantileLevels[k]);
  return q;
}

}  // namespace puma::monte_carlo
