// Angle comparisons for tests.
#pragma once

#include <algorithm>

#include "puma560/model/angles.hpp"
#include "puma560/model/model.hpp"

namespace puma::testing {

// Largest joint difference modulo 2 pi (rad).
inline double max_angle_difference(const JointVector& a, const JointVector& b) {
  double worst = 0;
  for (int i = 0; i < kDof; ++i) worst = std::max(worst, angle_distance(a[i], b[i]));
  return worst;
}

}  // namespace puma::testing
