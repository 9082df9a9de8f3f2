// The interval scalar of the certified bounds: Boost.Interval on double with outward-rounded
// + - * / sqrt (rounding mode switched per operation and restored after it, so the code
// between operations, std::sin/std::cos included, runs in round-to-nearest), and our own
// rigorous enclosures of sin and cos (Boost's transcendental policy for double only switches
// the rounding mode around std::sin, which libm does not promise to honour).
//
// Why sin_enclosure is rigorous: glibc documents the maximal known error of sin and cos on
// x86_64 as 1 ulp in round-to-nearest (GNU C Library manual, "Errors in Math Functions");
// each endpoint value is widened outward by 2 ulps (nextafter twice), so the true value of
// sin(endpoint) lies inside. Between two consecutive extrema (multiples of pi/2 offset by
// pi/2) sin is monotone, so the range over [a, b] is the hull of the endpoint enclosures
// plus +1 and/or -1 when an extremum point pi/2 + k pi may lie in [a, b] (tested with a
// 1e-9 rad margin, conservative: including an extremum only widens the result). Argument
// widths of 2 pi or more give [-1, 1]. The same for cos with extrema at k pi.
// Compile every user of these functions with -frounding-math (analysis/lyapunov_check/
// CMakeLists.txt does) so the compiler neither folds nor reorders across the mode switches.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/numeric/interval.hpp>

namespace puma::lyapunov {

namespace ivl = boost::numeric::interval_lib;
using Interval = boost::numeric::interval<
    double, ivl::policies<ivl::save_state<ivl::rounded_arith_std<double>>, ivl::checking_strict<double>>>;

// Scalar helpers shared by the double and Interval instantiations of the templated dynamics.
inline double scalar_sin(double x) { return std::sin(x); }
inline double scalar_cos(double x) { return std::cos(x); }

namespace detail {

inline double widen_down(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}
inline double widen_up(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = std::nextafter(x, std::numeric_limits<double>::infinity());
  return x;
}

// Whether some point offset + k pi (k integer) may lie in [lo, hi], and which parity of k:
// returns a bit mask, bit 0 for even k, bit 1 for odd k (conservative by `margin`).
inline int extremum_parities(double lo, double hi, double offset) {
  constexpr double kPi = 3.141592653589793238462643383279502884;
  constexpr double kMargin = 1e-9;
  const double k_lo = std::ceil((lo - kMargin - offset) / kPi);
  const double k_hi = std::floor((hi + kMargin - offset) / kPi);
  int mask = 0;
  for (double k = k_lo; k <= k_hi && mask != 3; k += 1) mask |= (std::fmod(std::abs(k), 2.0) == 0) ? 1 : 2;
  return mask;
}

// f = sin or cos; `offset` the first maximum (pi/2 for sin, 0 for cos): maxima at
// offset + 2k pi (even k), minima at offset + (2k+1) pi (odd k).
template <class F>
Interval periodic_enclosure(const Interval& x, F f, double offset) {
  const double lo = x.lower(), hi = x.upper();
  if (!(hi - lo < 6.28)) return Interval(-1.0, 1.0);
  const double fa = f(lo), fb = f(hi);
  double rlo = widen_down(std::min(fa, fb), 2), rhi = widen_up(std::max(fa, fb), 2);
  const int mask = extremum_parities(lo, hi, offset);
  if (mask & 1) rhi = 1.0;
  if (mask & 2) rlo = -1.0;
  return Interval(std::max(rlo, -1.0), std::min(rhi, 1.0));
}

}  // namespace detail

inline Interval scalar_sin(const Interval& x) {
  return detail::periodic_enclosure(x, [](double v) { return std::sin(v); }, 1.5707963267948966);
}
inline Interval scalar_cos(const Interval& x) {
  return detail::periodic_enclosure(x, [](double v) { return std::cos(v); }, 0.0);
}

// Largest |v| over the interval (an upper bound), and over a double (|v|).
inline double magnitude(const Interval& v) { return boost::numeric::norm(v); }
inline double magnitude(double v) { return std::abs(v); }

}  // namespace puma::lyapunov
