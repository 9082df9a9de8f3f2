// The angle wraps of lib/puma560/model/angles.hpp: each interval's ends (+-pi, 0 and 2 pi),
// large angles, the equality of wrap_to_pi's fast path with its exact remainder path, and the
// one zero where wrap_to_pi_stepwise differs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "puma560/internal/splitmix64.hpp"
#include "puma560/model/angles.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// wrap_to_pi by the IEEE remainder alone, as the library computed it before the fast path.
double wrap_by_remainder(double x) {
  const double r = std::remainder(x, kTwoPi);
  return r <= -kPi ? r + kTwoPi : r;
}

TEST(Angles, WrapToPiIsOpenAtMinusPiAndClosedAtPi) {
  EXPECT_EQ(wrap_to_pi(kPi), kPi);
  EXPECT_EQ(wrap_to_pi(-kPi), kPi);
  EXPECT_EQ(wrap_to_pi(3 * kPi), kPi);
  EXPECT_EQ(wrap_to_pi(-3 * kPi), kPi);
  EXPECT_EQ(wrap_to_pi(std::nextafter(kPi, 4.0)), std::nextafter(kPi, 4.0) - kTwoPi);
  EXPECT_EQ(wrap_to_pi(std::nextafter(-kPi, 0.0)), std::nextafter(-kPi, 0.0));
  EXPECT_EQ(wrap_to_pi(7.0), 7.0 - kTwoPi);
  EXPECT_EQ(wrap_to_pi(-7.0), kTwoPi - 7.0);
  EXPECT_EQ(wrap_to_pi(0.5), 0.5);
  EXPECT_TRUE(std::signbit(wrap_to_pi(-0.0)));
}

TEST(Angles, WrapToPiOfLargeAnglesIsExact) {
  // 1e16 rad: the remainder path (once a loop that never ended), the exact value of
  // 1e16 - 2 pi k for the double 2 pi.
  EXPECT_EQ(wrap_to_pi(1e16), 0x1.519128f76be5p+1);
  EXPECT_EQ(wrap_to_pi(1e6), -0x1.6e254d0ebfc8p-2);
  for (double x : {1e3, -1e3, 1e9, -1e9, 1e300, -1e300, 4 * kPi, -4 * kPi}) {
    const double w = wrap_to_pi(x);
    EXPECT_GT(w, -kPi) << x;
    EXPECT_LE(w, kPi) << x;
    EXPECT_EQ(w, wrap_by_remainder(x)) << x;
  }
  EXPECT_TRUE(std::isnan(wrap_to_pi(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(wrap_to_pi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Angles, WrapToPiFastPathGivesTheRemainderPathsDouble) {
  SplitMix64 g{20};
  for (int i = 0; i < 100000; ++i) {
    const double x = g.uniform(-4 * kPi, 4 * kPi);
    ASSERT_EQ(wrap_to_pi(x), wrap_by_remainder(x)) << std::hexfloat << x;
    ASSERT_EQ(wrap_to_pi_stepwise(x), wrap_to_pi(x)) << std::hexfloat << x;
  }
  // The zeros: the sign of x, as std::remainder's.
  EXPECT_FALSE(std::signbit(wrap_to_pi(kTwoPi)));
  EXPECT_TRUE(std::signbit(wrap_to_pi(-kTwoPi)));
  EXPECT_TRUE(std::signbit(wrap_by_remainder(-kTwoPi)));
}

TEST(Angles, WrapToPiStepwiseDiffersOnlyInTheZeroOfMinusTwoPi) {
  EXPECT_FALSE(std::signbit(wrap_to_pi_stepwise(-kTwoPi)));  // -2 pi + 2 pi = +0
  EXPECT_FALSE(std::signbit(wrap_to_pi_stepwise(kTwoPi)));
  EXPECT_TRUE(std::signbit(wrap_to_pi_stepwise(-0.0)));
  EXPECT_EQ(wrap_to_pi_stepwise(kPi), kPi);
  EXPECT_EQ(wrap_to_pi_stepwise(-kPi), kPi);
  EXPECT_EQ(wrap_to_pi_stepwise(-3 * kPi), kPi);
  EXPECT_EQ(wrap_to_pi_stepwise(1e16), 0x1.519128f76be5p+1);
}

TEST(Angles, Remainder2PiReachesBothEndsByTiesToEven) {
  EXPECT_EQ(remainder_2pi(kPi), kPi);
  EXPECT_EQ(remainder_2pi(-kPi), -kPi);
  EXPECT_EQ(remainder_2pi(3 * kPi), -kPi);
  EXPECT_EQ(remainder_2pi(-3 * kPi), kPi);
  EXPECT_EQ(remainder_2pi(7.0), 7.0 - kTwoPi);
  EXPECT_EQ(remainder_2pi(1e16), 0x1.519128f76be5p+1);
}

TEST(Angles, WrapToPiFloorIsClosedAtMinusPiAndApproximateForLargeAngles) {
  EXPECT_EQ(wrap_to_pi_floor(kPi), -kPi);
  EXPECT_EQ(wrap_to_pi_floor(-kPi), -kPi);
  EXPECT_EQ(wrap_to_pi_floor(3 * kPi), -kPi);
  EXPECT_EQ(wrap_to_pi_floor(7.0), 7.0 - kTwoPi);
  EXPECT_EQ(wrap_to_pi_floor(0.5), 0.5);
  // Rounded where the exact wraps are not: a few ulps at 1e6 rad, nonsense at 1e16 rad.
  EXPECT_EQ(wrap_to_pi_floor(1e6), -0x1.6e254d0ep-2);
  EXPECT_NE(wrap_to_pi_floor(1e6), wrap_to_pi(1e6));
  EXPECT_NEAR(wrap_to_pi_floor(1e6), wrap_to_pi(1e6), 1e-9);
  EXPECT_EQ(wrap_to_pi_floor(1e16), -4.0);
}

TEST(Angles, WrapToTwoPiIsClosedAtZero) {
  EXPECT_EQ(wrap_to_two_pi(0.0), 0.0);
  EXPECT_EQ(wrap_to_two_pi(kTwoPi), 0.0);
  EXPECT_EQ(wrap_to_two_pi(-kPi), kPi);
  EXPECT_EQ(wrap_to_two_pi(7.0), 7.0 - kTwoPi);
  EXPECT_EQ(wrap_to_two_pi(-1.0), kTwoPi - 1.0);
  // A negative remainder below half an ulp of 2 pi rounds to 2 pi itself.
  EXPECT_EQ(wrap_to_two_pi(-1e-20), kTwoPi);
  const double w = wrap_to_two_pi(1e16);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, kTwoPi);
}

TEST(Angles, AngleDistanceIsOnTheCircle) {
  EXPECT_EQ(angle_distance(kPi, -kPi), 0.0);
  EXPECT_EQ(angle_distance(0.25, -0.25), 0.5);
  EXPECT_NEAR(angle_distance(0.1, kTwoPi - 0.1), 0.2, 1e-15);
  EXPECT_EQ(angle_distance(0.0, kPi), kPi);
  EXPECT_EQ(angle_distance(-1.0, 2.0), 3.0);
  EXPECT_NEAR(angle_distance(1e6, 1e6 + 4 * kPi + 0.3), 0.3, 1e-9);
}

}  // namespace
}  // namespace puma
