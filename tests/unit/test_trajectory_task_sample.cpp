// The Euler-angle part of a task sample: angles, rates and accelerations from R, w, w_dot.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "support/task_sample_checks.hpp"

#include "puma560/trajectory/task_sample.hpp"

namespace puma {
namespace {

using puma::testing::vee;

// A known smooth Euler path with beta in (0.4, 2.7) and no wrap of alpha, gamma.
Eigen::Vector3d e_of(double t) {
  return {0.3 + 0.8 * t - 0.2 * t * t, 1.5 + 0.9 * std::sin(t), -0.4 + 0.5 * t * t};
}
Eigen::Vector3d ed_of(double t) { return {0.8 - 0.4 * t, 0.9 * std::cos(t), t}; }
Eigen::Vector3d edd_of(double t) { return {-0.4, -0.9 * std::sin(t), 1.0}; }
Eigen::Matrix3d R_of(double t) {
  const Eigen::Vector3d e = e_of(t);
  return rotation_from_euler_zyz({e[0], e[1], e[2]});
}

TEST(TrajectoryEuler, AnglesRatesAndAccelerationsAreRecoveredFromRotationAndAngularMotion) {
  const double h = 1e-5;
  for (int k = 0; k <= 50; ++k) {
    const double t = -1.0 + 0.05 * k;  // -1 ... 1.5 s
    TaskSample s;
    s.R_0E = R_of(t);
    // w and w_dot by finite differences of R only (no use of E_zyz).
    s.w_0E_rad_s = vee((R_of(t + h) - R_of(t - h)) / (2 * h) * s.R_0E.transpose());
    auto w_at = [&](double x) {
      return vee((R_of(x + h) - R_of(x - h)) / (2 * h) * R_of(x).transpose());
    };
    s.wd_0E_rad_s2 = (w_at(t + 1e-4) - w_at(t - 1e-4)) / 2e-4;
    fill_euler_zyz(s);
    ASSERT_TRUE(s.euler_defined);
    const Eigen::Vector3d e = e_of(t);
    EXPECT_NEAR(s.euler.alpha_rad, e[0], 1e-12);
    EXPECT_NEAR(s.euler.beta_rad, e[1], 1e-12);
    EXPECT_NEAR(s.euler.gamma_rad, e[2], 1e-12);
    EXPECT_LT((s.euler_rate_rad_s - ed_of(t)).cwiseAbs().maxCoeff(), 1e-8) << t;
    EXPECT_LT((s.euler_acceleration_rad_s2 - edd_of(t)).cwiseAbs().maxCoeff(), 1e-5) << t;
  }
}

TEST(TrajectoryEuler, RateMatrixDerivativeIsTheFiniteDifferenceOfEq163) {
  const double h = 1e-6;
  for (int k = 0; k <= 25; ++k) {
    const double t = -1.0 + 0.1 * k;  // -1 ... 1.5 s
    const Eigen::Vector3d e = e_of(t), ed = ed_of(t);
    const Eigen::Matrix3d fd = (euler_zyz_rate_matrix({e_of(t + h)[0], e_of(t + h)[1], 0}) -
                                euler_zyz_rate_matrix({e_of(t - h)[0], e_of(t - h)[1], 0})) /
                               (2 * h);
    EXPECT_LT((euler_zyz_rate_matrix_derivative({e[0], e[1], e[2]}, ed[0], ed[1]) - fd)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
  }
}

TEST(TrajectoryEuler, UndefinedAtTheRepresentationSingularity) {
  for (double beta : {0.0, std::numbers::pi, 1e-8}) {
    TaskSample s;
    s.R_0E = rotation_from_euler_zyz({0.3, beta, -0.2});
    s.w_0E_rad_s = {0.1, 0.2, 0.3};
    fill_euler_zyz(s);
    EXPECT_FALSE(s.euler_defined) << beta;
    EXPECT_EQ(s.euler_rate_rad_s.cwiseAbs().maxCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace puma
