// The tests' own integrator for the reference solutions they compare against (independent of
// lib/puma560/sim): classical fourth-order Runge-Kutta with a fixed step.
#pragma once

namespace puma::testing {

// x after `steps` RK4 steps of size h of x_dot = f(x) (f autonomous: time-varying inputs are
// held by the caller over the interval).
template <class Vector, class Rate>
Vector rk4(const Rate& f, Vector x, double h, long steps) {
  for (long i = 0; i < steps; ++i) {
    const Vector k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

}  // namespace puma::testing
