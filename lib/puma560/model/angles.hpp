// Angle wraps (rad). One function per convention: the intervals differ at their ends (pi or
// -pi) and in their arithmetic (exact or a cheaper approximation), so each name says which,
// and each call site keeps the arithmetic it had.
#pragma once

#include <cmath>
#include <numbers>

namespace puma {

// Into (-pi, pi] (pi and -pi give pi), exactly: x - 2 pi k with k the integer that lands there,
// for any finite x (1e16 included), as std::remainder(x, 2 pi) with its -pi moved to pi; a zero
// result keeps the sign of x, as std::remainder's does (-2 pi gives -0). For |x| < 4 pi it
// subtracts or adds 2 pi once or twice instead: those differences are exact (Sterbenz), so the
// fast path gives the remainder path's double at a fraction of its cost. NaN and infinities
// give NaN.
inline double wrap_to_pi(double x) noexcept {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  if (std::abs(x) < 4 * kPi) {
    double w = x;
    while (w > kPi) w -= kTwoPi;
    while (w <= -kPi) w += kTwoPi;
    return w == 0 ? std::copysign(0.0, x) : w;
  }
  const double r = std::remainder(x, kTwoPi);  // [-pi, pi]
  return r <= -kPi ? r + kTwoPi : r;
}

// wrap_to_pi but for the sign of one zero: -2 pi gives +0 (the sum -2 pi + 2 pi). The closed-form
// inverse kinematics' wrap, whose solutions keep the zero they always had.
inline double wrap_to_pi_stepwise(double x) noexcept {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  if (std::abs(x) < 4 * kPi) {
    while (x > kPi) x -= kTwoPi;
    while (x <= -kPi) x += kTwoPi;
    return x;
  }
  const double r = std::remainder(x, kTwoPi);  // [-pi, pi]
  return r <= -kPi ? r + kTwoPi : r;
}

// Into [-pi, pi], both ends reachable: the IEEE remainder of x by 2 pi, exact. At the ties
// (x an odd multiple of pi) the quotient is rounded to even: pi gives pi, -pi gives -pi, 3 pi
// gives -pi. For differences whose size alone matters, or whose sign at +-pi does not.
inline double remainder_2pi(double x) noexcept { return std::remainder(x, 2 * std::numbers::pi); }

// Into [-pi, pi) (pi gives -pi) up to the rounding of x / 2 pi: x - 2 pi floor(x / 2 pi + 1/2).
// Cheap, and accurate to an ulp of 2 pi k: good for comparisons at 1e-12 with |x| below a few
// hundred rad, not for large angles (1e16 gives -4).
inline double wrap_to_pi_floor(double x) noexcept {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  return x - kTwoPi * std::floor(x / kTwoPi + 0.5);
}

// Into [0, 2 pi]: std::fmod(x, 2 pi) (exact), plus 2 pi when negative; a negative remainder
// smaller than half an ulp of 2 pi rounds to 2 pi itself.
inline double wrap_to_two_pi(double x) noexcept {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const double r = std::fmod(x, kTwoPi);
  return r < 0 ? r + kTwoPi : r;
}

// The distance between two angles on the circle, in [0, pi]: |remainder_2pi(a - b)|.
inline double angle_distance(double a, double b) noexcept { return std::abs(remainder_2pi(a - b)); }

}  // namespace puma
