// What the task trajectory tests share: the rates a TaskSample carries checked against
// central differences of its neighbours at t +- h, and the random sample times at which such
// differences hold (away from the instants where a bang-bang profile's acceleration jumps).
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "puma560/trajectory/bang_bang.hpp"
#include "puma560/trajectory/task_sample.hpp"

namespace puma::testing {

// The axial vector of the skew part of W: w from R_dot R^T.
inline Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
  const Eigen::Matrix3d S = 0.5 * (W - W.transpose());
  return {S(2, 1), S(0, 2), S(1, 0)};
}

// The instants where the reference acceleration of a two-phase task jumps: the free phase's
// bang-bang profile `free` over [0, contact_time_s], then (after the dwell) the contact path's
// profile `path` over [path_start_s, end_time_s].
inline std::vector<double> two_phase_switching_times(const BangBangProfile& free,
                                                     double contact_time_s,
                                                     const BangBangProfile& path,
                                                     double path_start_s, double end_time_s) {
  return {0.0,
          free.acceleration_time_s,
          contact_time_s - free.acceleration_time_s,
          contact_time_s,
          path_start_s,
          path_start_s + path.acceleration_time_s,
          end_time_s - path.acceleration_time_s,
          end_time_s};
}

// `count` times drawn uniformly from [-0.2, end_time_s + 0.2] s (mt19937_64 seeded `seed`),
// each farther than 3 h from every time in `switching_s`.
inline std::vector<double> times_away_from_switches(const std::vector<double>& switching_s,
                                                    double end_time_s, double h, int count,
                                                    unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, end_time_s + 0.2);
  std::vector<double> times;
  while (static_cast<int>(times.size()) < count) {
    const double t = u(rng);
    bool near = false;
    for (double ts : switching_s) near |= std::abs(t - ts) < 3 * h;
    if (!near) times.push_back(t);
  }
  return times;
}

// Success when max |finite_difference - rate| < tolerance (`what` names it otherwise).
template <class Difference, class Rate>
::testing::AssertionResult agrees(const std::string& what, const Difference& finite_difference,
                                  const Rate& rate, double tolerance) {
  const double error = (finite_difference - rate).cwiseAbs().maxCoeff();
  if (error < tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": the central difference is off by " << error
                                       << " (tolerance " << tolerance << ")";
}

// `c` at t, `plus` and `minus` at t +- h: its velocity, acceleration, angular velocity
// (w = vee(R_dot R^T)) and angular acceleration are the central differences of position,
// velocity, orientation and angular velocity, within 1e-8 (rates) and 1e-7 (accelerations).
inline ::testing::AssertionResult rates_are_central_differences(const TaskSample& c,
                                                                const TaskSample& plus,
                                                                const TaskSample& minus, double h) {
  const auto d = [h](const auto& at_plus, const auto& at_minus) {
    return ((at_plus - at_minus) / (2 * h)).eval();
  };
  ::testing::AssertionResult r = agrees("v_0E", d(plus.p_0E_m, minus.p_0E_m), c.v_0E_m_s, 1e-8);
  if (r) r = agrees("a_0E", d(plus.v_0E_m_s, minus.v_0E_m_s), c.a_0E_m_s2, 1e-7);
  if (r) r = agrees("w_0E", vee(d(plus.R_0E, minus.R_0E) * c.R_0E.transpose()), c.w_0E_rad_s, 1e-8);
  if (r) r = agrees("wd_0E", d(plus.w_0E_rad_s, minus.w_0E_rad_s), c.wd_0E_rad_s2, 1e-7);
  return r;
}

// The same for the Z-Y-Z Euler angles: their rate is the central difference of the angles.
inline ::testing::AssertionResult euler_rate_is_central_difference(const TaskSample& c,
                                                                   const TaskSample& plus,
                                                                   const TaskSample& minus,
                                                                   double h, double tolerance) {
  const Eigen::Vector3d ep(plus.euler.alpha_rad, plus.euler.beta_rad, plus.euler.gamma_rad);
  const Eigen::Vector3d em(minus.euler.alpha_rad, minus.euler.beta_rad, minus.euler.gamma_rad);
  return agrees("Euler rate", ((ep - em) / (2 * h)).eval(), c.euler_rate_rad_s, tolerance);
}

}  // namespace puma::testing
