// Forward-mode automatic differentiation: a value and its gradient with respect to the six
// joint angles, over any scalar T (double or Interval). Evaluated over intervals the
// derivative part is an interval extension of the exact derivative (each rule is the
// derivative of the operation it accompanies), hence an enclosure of dA/dq over a box.
#pragma once

#include <array>

#include "interval.hpp"

namespace puma::lyapunov {

template <class T, int N = 6>
struct Dual {
  T v{};                 // value
  std::array<T, N> d{};  // d value / d q_k

  Dual() : v(0.0) { d.fill(T(0.0)); }
  Dual(double c) : v(c) { d.fill(T(0.0)); }  // NOLINT: constants convert implicitly
  Dual(const T& c, int variable) : v(c) {    // the variable q_variable itself
    d.fill(T(0.0));
    d[static_cast<std::size_t>(variable)] = T(1.0);
  }
};

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v + b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v - b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r;
  r.v = -a.v;
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v * b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, double c) {
  Dual<T, N> r;
  r.v = a.v * c;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * c;
  return r;
}
template <class T, int N>
Dual<T, N> operator*(double c, const Dual<T, N>& a) {
  return a * c;
}
template <class T, int N>
Dual<T, N>& operator+=(Dual<T, N>& a, const Dual<T, N>& b) {
  a = a + b;
  return a;
}

// The chain rule of an elementary function f at a: value f(a.v), each gradient entry
// f'(a.v) a.d[k] as `times_slope` forms it.
template <class T, int N, class TimesSlope>
Dual<T, N> chain_rule(const T& value, const Dual<T, N>& a, TimesSlope times_slope) {
  Dual<T, N> r;
  r.v = value;
  for (int k = 0; k < N; ++k) r.d[k] = times_slope(a.d[k]);
  return r;
}
template <class T, int N>
Dual<T, N> scalar_sin(const Dual<T, N>& a) {
  return chain_rule(scalar_sin(a.v), a, [c = scalar_cos(a.v)](const T& dk) { return c * dk; });
}
template <class T, int N>
Dual<T, N> scalar_cos(const Dual<T, N>& a) {
  return chain_rule(scalar_cos(a.v), a, [s = scalar_sin(a.v)](const T& dk) { return -(s * dk); });
}

}  // namespace puma::lyapunov
