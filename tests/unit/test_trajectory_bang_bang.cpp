// The rest-to-rest bang-bang profile (3.3)-(3.6), (3.10)-(3.13).
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "puma560/trajectory/bang_bang.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TrajectoryBangBang, MatchesThesisEq33To36ForTheDecreasingSemicircleAngle) {
  // (3.3)-(3.5) transcribed, with (3.6) read as alpha_0 = beta0 + pi, alpha_f = beta0 and
  // v_alpha = (alpha_0 - alpha_f) / (tf - t1) > 0, a_alpha = v_alpha / t1 (see
  // proofs/trajectories.md).
  const double beta0 = 0.3, tf = 3.0, t1 = 0.8;
  const double a0 = beta0 + kPi, af = beta0;
  const double v = (a0 - af) / (tf - t1), a = v / t1;
  const BangBangProfile p = bang_bang_profile(a0, af, tf, t1);
  for (int i_t = 0; i_t * 0.01 <= tf; ++i_t) {
    const double t = i_t * 0.01;
    double s = 0, sd = 0, sdd = 0;
    if (t <= t1) {
      s = a0 - 0.5 * a * t * t, sd = -a * t, sdd = -a;  // (3.3)
    } else if (t <= tf - t1) {
      s = a0 - v * (t - t1 / 2), sd = -v, sdd = 0;  // (3.4)
    } else {
      s = af + 0.5 * a * (t - tf) * (t - tf), sd = a * (t - tf), sdd = a;  // (3.5)
    }
    const ProfileSample x = evaluate(p, t);
    EXPECT_NEAR(x.s, s, 1e-13) << t;
    EXPECT_NEAR(x.s_dot, sd, 1e-13) << t;
    // The acceleration jumps at t1, tf - t1 and tf (to rest): either side is right there.
    if (std::abs(t - t1) > 1e-9 && std::abs(t - (tf - t1)) > 1e-9 && std::abs(t - tf) > 1e-9) {
      EXPECT_NEAR(x.s_ddot, sdd, 1e-13) << t;
    }
  }
}

TEST(TrajectoryBangBang, MatchesThesisEq310To313ShiftedToThePhaseStart) {
  // (3.10)-(3.12) with t_f1 the phase start, t2 the acceleration time and
  // T2 = t_f2 - t_f1 in (3.13); r from rho to -rho.
  const double rho = 0.1, tf1 = 3.0, T2 = 7.0, t2 = 1.5, tf2 = tf1 + T2;
  const double v = (rho - (-rho)) / (T2 - t2), a = v / t2;
  const BangBangProfile p = bang_bang_profile(rho, -rho, T2, t2, tf1);
  for (int i_t = 0; tf1 + i_t * 0.01 <= tf2; ++i_t) {
    const double t = tf1 + i_t * 0.01;
    double r = 0, rd = 0;
    if (t <= tf1 + t2) {
      r = rho - 0.5 * a * (t - tf1) * (t - tf1), rd = -a * (t - tf1);  // (3.10)
    } else if (t <= tf2 - t2) {
      r = rho - v * (t - tf1 - t2 / 2), rd = -v;  // (3.11) corrected
    } else {
      r = -rho + 0.5 * a * (t - tf2) * (t - tf2), rd = a * (t - tf2);  // (3.12)
    }
    EXPECT_NEAR(evaluate(p, t).s, r, 1e-13) << t;
    EXPECT_NEAR(evaluate(p, t).s_dot, rd, 1e-13) << t;
  }
}

TEST(TrajectoryBangBang, RateAndAccelerationAreFiniteDifferences) {
  std::mt19937_64 rng(401);
  std::uniform_real_distribution<double> u(0, 1);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const double T = 0.5 + 5 * u(rng), t1 = T * (0.05 + 0.45 * u(rng)), t0 = -2 + 4 * u(rng);
    const BangBangProfile p = bang_bang_profile(-1 + 2 * u(rng), -1 + 2 * u(rng), T, t1, t0);
    for (int i = 0; i < 200; ++i) {
      const double t = t0 - 0.5 + (T + 1) * u(rng);
      bool near_switch = false;
      for (double ts : {t0, t0 + t1, t0 + T - t1, t0 + T}) near_switch |= std::abs(t - ts) < 2 * h;
      if (near_switch) continue;
      const ProfileSample x = evaluate(p, t), xp = evaluate(p, t + h), xm = evaluate(p, t - h);
      EXPECT_NEAR(x.s_dot, (xp.s - xm.s) / (2 * h), 1e-8);
      EXPECT_NEAR(x.s_ddot, (xp.s_dot - xm.s_dot) / (2 * h), 1e-7);
    }
  }
}

TEST(TrajectoryBangBang, ValueAndRateAreContinuousAtEverySwitchingTime) {
  const BangBangProfile p = bang_bang_profile(0.2, -0.7, 4.0, 1.1, 0.5);
  const double eps = 1e-10;
  for (double ts : {0.5, 0.5 + 1.1, 0.5 + 4.0 - 1.1, 0.5 + 4.0}) {
    const ProfileSample l = evaluate(p, ts - eps), r = evaluate(p, ts + eps);
    EXPECT_NEAR(l.s, r.s, 1e-9) << ts;
    EXPECT_NEAR(l.s_dot, r.s_dot, 1e-9) << ts;
  }
}

TEST(TrajectoryBangBang, StartsAndEndsAtRestAndHoldsOutsideTheInterval) {
  const BangBangProfile p = bang_bang_profile(1.0, 3.0, 2.0, 0.5, 1.0);
  for (double t : {-5.0, 0.0, 1.0}) {
    EXPECT_EQ(evaluate(p, t).s, 1.0);
    EXPECT_EQ(evaluate(p, t).s_dot, 0.0);
  }
  for (double t : {3.0, 3.5, 100.0}) {
    EXPECT_EQ(evaluate(p, t).s, 3.0);
    EXPECT_EQ(evaluate(p, t).s_dot, 0.0);
    EXPECT_EQ(evaluate(p, t).s_ddot, 0.0);
  }
}

TEST(TrajectoryBangBang, RateAndAccelerationStayWithinThePeakValues) {
  const BangBangProfile p = bang_bang_profile(0, -2.0, 3.0, 0.6);
  const double v = 2.0 / (3.0 - 0.6), a = v / 0.6;  // magnitudes
  for (int i_t = 0; - 0.1 + i_t * 1e-3 < 3.1; ++i_t) {
    const double t = -0.1 + i_t * 1e-3;
    const ProfileSample x = evaluate(p, t);
    EXPECT_LE(std::abs(x.s_dot), v * (1 + 1e-12));
    EXPECT_LE(std::abs(x.s_ddot), a * (1 + 1e-12));
    EXPECT_LE(x.s_dot, 0.0);  // monotone towards the end
  }
}

TEST(TrajectoryBangBang, IntegratingTheAccelerationReproducesRateAndValue) {
  const BangBangProfile p = bang_bang_profile(0.3, 1.9, 2.5, 0.7);
  const double dt = 1e-5;
  double s = 0.3, sd = 0;
  for (int i_t = 0; i_t * dt < 2.5 - dt / 2; ++i_t) {
    const double t = i_t * dt;
    const double acc = evaluate(p, t + dt / 2).s_ddot;  // midpoint rule
    s += sd * dt + 0.5 * acc * dt * dt;
    sd += acc * dt;
    ASSERT_NEAR(evaluate(p, t + dt).s_dot, sd, 1e-3);
  }
  EXPECT_NEAR(s, 1.9, 1e-4);
  EXPECT_NEAR(sd, 0.0, 1e-3);
}

TEST(TrajectoryBangBang, HalfDurationAccelerationTimeGivesTheTriangularProfile) {
  const BangBangProfile p = bang_bang_profile(0, 1.0, 2.0, 1.0);
  EXPECT_NEAR(evaluate(p, 1.0).s, 0.5, 1e-15);
  EXPECT_NEAR(evaluate(p, 1.0).s_dot, 1.0, 1e-15);  // peak 2 D / T
  EXPECT_NEAR(evaluate(p, 0.5).s_ddot, 1.0, 1e-15);
  EXPECT_NEAR(evaluate(p, 1.5).s_ddot, -1.0, 1e-15);
}

TEST(TrajectoryBangBang, TimeOptimalProfileMeetsTheLimitsWithTheTextbookDuration) {
  const double vmax = 0.5, amax = 2.0;
  // Long move: trapezoidal, T = D / v + v / a. Short move: triangular, T = 2 sqrt(D / a).
  const BangBangProfile longp = bang_bang_time_optimal(1.0, -1.0, vmax, amax);
  EXPECT_NEAR(longp.duration_s, 2.0 / vmax + vmax / amax, 1e-14);
  EXPECT_NEAR(std::abs(longp.cruise_rate), vmax, 1e-14);
  EXPECT_NEAR(std::abs(longp.acceleration), amax, 1e-12);
  const BangBangProfile shortp = bang_bang_time_optimal(0.0, 0.05, vmax, amax);
  EXPECT_NEAR(shortp.duration_s, 2 * std::sqrt(0.05 / amax), 1e-14);
  EXPECT_NEAR(std::abs(shortp.acceleration), amax, 1e-12);
  EXPECT_LT(std::abs(shortp.cruise_rate), vmax);
  EXPECT_NEAR(evaluate(shortp, shortp.duration_s).s, 0.05, 1e-15);
  const BangBangProfile none = bang_bang_time_optimal(0.4, 0.4, vmax, amax);
  EXPECT_EQ(none.duration_s, 0.0);
  EXPECT_EQ(evaluate(none, 0.0).s, 0.4);
  EXPECT_EQ(evaluate(none, 1.0).s_dot, 0.0);
}

void expect_rejected(const std::function<void()>& f, const std::string& must_mention) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << must_mention;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(must_mention), std::string::npos) << e.what();
  }
}

TEST(TrajectoryBangBang, InfeasibleParametersAreRejectedNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_FATAL_FAILURE(expect_rejected([] { bang_bang_profile(0, 1, 0.0, 0.1); }, "duration_s"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([] { bang_bang_profile(0, 1, -1.0, 0.1); }, "duration_s"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([] { bang_bang_profile(0, 1, 1.0, 0.0); }, "acceleration_time_s"));
  EXPECT_NO_FATAL_FAILURE(expect_rejected([] { bang_bang_profile(0, 1, 1.0, 0.6); }, "0.600000"));
  EXPECT_NO_FATAL_FAILURE(expect_rejected([=] { bang_bang_profile(nan, 1, 1.0, 0.2); }, "start"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([=] { bang_bang_profile(0, 1, 1.0, 0.2, nan); }, "start_time_s"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([] { bang_bang_time_optimal(0, 1, 0.0, 1.0); }, "max_rate"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([] { bang_bang_time_optimal(0, 1, 1.0, -2.0); }, "max_acceleration"));
  EXPECT_NO_FATAL_FAILURE(
      expect_rejected([=] { bang_bang_time_optimal(0, nan, 1.0, 1.0); }, "end"));
}

}  // namespace
}  // namespace puma
