// Quantiles, definition 7 (quantiles.hpp).
#include "quantiles.hpp"

#include <algorithm>

namespace puma::monte_carlo {

std::array<double, 7> quantiles(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::array<double, 7> q{};
  for (std::size_t k = 0; k < kQuantileLevels.size(); ++k)
    q[k] = quantile(values, kQuantileLevels[k]);
  return q;
}

}  // namespace puma::monte_carlo
