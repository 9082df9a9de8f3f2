// RapidCheck generators for joint states and rates.
#pragma once

#include <rapidcheck.h>

#include "puma560/model/model.hpp"

namespace puma::testing {

// A double uniform on [lo, hi] at a resolution of (hi - lo) / 2^30 (shrinks towards lo).
inline rc::Gen<double> uniform_double(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1 << 30),
                      [lo, hi](int k) { return lo + (hi - lo) * (k / double(1 << 30)); });
}

// A joint configuration inside the default model's limits.
inline rc::Gen<JointVector> configuration_in_limits() {
  const Model& m = default_model();
  return rc::gen::apply([](double a, double b, double c, double d, double e,
                           double f) { return (JointVector() << a, b, c, d, e, f).finished(); },
                        uniform_double(m.joints[0].lower_limit_rad, m.joints[0].upper_limit_rad),
                        uniform_double(m.joints[1].lower_limit_rad, m.joints[1].upper_limit_rad),
                        uniform_double(m.joints[2].lower_limit_rad, m.joints[2].upper_limit_rad),
                        uniform_double(m.joints[3].lower_limit_rad, m.joints[3].upper_limit_rad),
                        uniform_double(m.joints[4].lower_limit_rad, m.joints[4].upper_limit_rad),
                        uniform_double(m.joints[5].lower_limit_rad, m.joints[5].upper_limit_rad));
}

// Each component uniform on [-limit, limit].
inline rc::Gen<JointVector> joint_rates(double limit) {
  return rc::gen::apply([](double a, double b, double c, double d, double e,
                           double f) { return (JointVector() << a, b, c, d, e, f).finished(); },
                        uniform_double(-limit, limit), uniform_double(-limit, limit),
                        uniform_double(-limit, limit), uniform_double(-limit, limit),
                        uniform_double(-limit, limit), uniform_double(-limit, limit));
}

}  // namespace puma::testing
