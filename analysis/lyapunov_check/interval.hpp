// The interval scalar of the certified bounds: Boost.Interval on double with outward-rounded
// + - * / sqrt, and our own rigorous enclosures of sin and cos.
//
// Rounding policy (OutwardRounding below): every operation is computed in the default
// round-to-nearest mode and its result moved outward by one ulp (to the next double below for
// a lower end, above for an upper end). IEEE 754 makes + - * / and sqrt correctly rounded, so
// the exact result x of an operation on doubles lies strictly between the neighbours of
// RN(x): pred(RN(x)) <= x <= succ(RN(x)) (else a neighbour would be nearer), also in the
// subnormal range (gradual underflow is correctly rounded too). The enclosures are one ulp
// wider than with directed rounding, but no rounding-mode switch is needed, which makes an
// operation about ten times cheaper than Boost's rounded_arith_std (that switches the mode
// around every operation) and leaves std::sin/std::cos in the mode libm is specified for.
// Requirements: SSE2 double arithmetic (x86_64, no x87 excess precision) and no contraction of
// a*b+c into an FMA between the operation and its widening (-ffp-contract=off,
// analysis/lyapunov_check/CMakeLists.txt).
//
// Why sin_enclosure is rigorous: glibc documents the maximal known error of sin and cos on
// x86_64 as 1 ulp in round-to-nearest (GNU C Library manual, "Errors in Math Functions");
// each endpoint value is widened outward by 2 ulps (nextafter twice), so the true value of
// sin(endpoint) lies inside. Between two consecutive extrema (multiples of pi/2 offset by
// pi/2) sin is monotone, so the range over [a, b] is the hull of the endpoint enclosures
// plus +1 and/or -1 when an extremum point pi/2 + k pi may lie in [a, b] (tested with a
// 1e-9 rad margin, conservative: including an extremum only widens the result). Argument
// widths of 2 pi or more give [-1, 1]. The same for cos with extrema at k pi.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/numeric/interval.hpp>

namespace puma::lyapunov {

namespace ivl = boost::numeric::interval_lib;

// The next double above x (x itself for +inf and NaN), by the bit pattern: for finite
// non-zero x the ordering of doubles of one sign is that of their bit patterns.
inline double next_up(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  auto bits = std::bit_cast<std::uint64_t>(x);
  bits = x > 0 ? bits + 1 : bits - 1;
  return std::bit_cast<double>(bits);
}
inline double next_down(double x) { return -next_up(-x); }

// Boost.Interval rounding policy: round to nearest, then one ulp outward (see above).
struct OutwardRounding {
  void init() {}
  template <class U>
  double conv_down(const U& v) {
    const double d = static_cast<double>(v);
    return static_cast<U>(d) == v ? d : next_down(d);
  }
  template <class U>
  double conv_up(const U& v) {
    const double d = static_cast<double>(v);
    return static_cast<U>(d) == v ? d : next_up(d);
  }
  double add_down(double x, double y) { return next_down(x + y); }
  double add_up(double x, double y) { return next_up(x + y); }
  double sub_down(double x, double y) { return next_down(x - y); }
  double sub_up(double x, double y) { return next_up(x - y); }
  double mul_down(double x, double y) { return next_down(x * y); }
  double mul_up(double x, double y) { return next_up(x * y); }
  double div_down(double x, double y) { return next_down(x / y); }
  double div_up(double x, double y) { return next_up(x / y); }
  double median(double x, double y) { return 0.5 * (x + y); }  // any point inside will do
  double sqrt_down(double x) { return next_down(std::sqrt(x)); }
  double sqrt_up(double x) { return next_up(std::sqrt(x)); }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }
};

using Interval = boost::numeric::interval<
    double, ivl::policies<ivl::save_state_nothing<OutwardRounding>, ivl::checking_strict<double>>>;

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
  for (double k = k_lo; k <= k_hi && mask != 3; k += 1)
    mask |= (std::fmod(std::abs(k), 2.0) == 0) ? 1 : 2;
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
  return detail::periodic_enclosure(
      x, [](double v) { return std::sin(v); }, 1.5707963267948966);
}
inline Interval scalar_cos(const Interval& x) {
  return detail::periodic_enclosure(
      x, [](double v) { return std::cos(v); }, 0.0);
}

// Largest |v| over the interval (an upper bound), and over a double (|v|).
inline double magnitude(const Interval& v) { return boost::numeric::norm(v); }
inline double magnitude(double v) { return std::abs(v); }

}  // namespace puma::lyapunov
