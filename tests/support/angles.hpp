// Angle comparisons for tests.
#pragma once

#include <cmath>
#include <numbers>

#include "puma560/model/model.hpp"

namespace puma::testing {

// Largest joint difference modulo 2 pi (rad).
inline double max_angle_difference(const JointVector& a, const JointVector& b) {
  double worst = 0;
  for (int i = 0; i < kDof; ++i)
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * std::numbers::pi)));
  return worst;
}

}  // namespace puma::testing
