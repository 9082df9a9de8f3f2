// The reduced force loop: one mass m along the contact normal (x = delta), pushed by the PID law
// (3.28) against the environment, under each of the three sensor readings lib/puma560/sim simulates
// (sensor_reading.hpp; proofs/gain_margins.md section 1):
//   m x'' = tau_n - f,          f   = M_e' x'' + B_e' x' + k_e x   (reaction of the environment)
//   tau_n = c F_m + b,          b   = F^d + K_f (F^d - F_m) - K_fv x' + K_fi z,   z' = F^d - F_m
//   F_m   = rho2 x'' + rho1 x' + k_e x                              (the sensor's reading)
// with c = 1 when the controller adds the measured J^T F_e (the implemented default), c = 0
// without it, and
//   reading                      M_e'  B_e'  rho2  rho1
//   rigid_surface                 0     0     0     0      (nothing moves, F_m = f = k_e x)
//   moving_mass_penetration       M_e   B_e   0     0      (F_m = k_e x, the mass moves)
//   moving_mass_interaction       M_e   B_e   M_e   B_e    ((1.85): F_m = f)
// Continuous characteristic polynomial (deviations, f^p = 0), from
//   m s^3 + K_fv s^2 + s e(s) + (K_f - c) s r(s) + K_fi r(s),  e = M_e' s^2 + B_e' s + k_e,
//   r = rho2 s^2 + rho1 s + k_e:
//   a0 = m + M_e' + (K_f - c) rho2,   a1 = K_fv + B_e' + (K_f - c) rho1 + K_fi rho2,
//   a2 = (1 + K_f - c) k_e + K_fi rho1,   a3 = K_fi k_e;
// with c = 1:
//   rigid_surface            m s^3 + K_fv s^2 + K_f k_e s + K_fi k_e
//   moving_mass_penetration  (m + M_e) s^3 + (K_fv + B_e) s^2 + K_f k_e s + K_fi k_e
//   moving_mass_interaction  (m + K_f M_e) s^3 + (K_fv + K_f B_e + K_fi M_e) s^2
//                            + (K_f k_e + K_fi B_e) s + K_fi k_e
// m is the normal mass the rest of the controller leaves to the force loop: Lambda_nn =
// 1 / (J_n A^-1 J_n^T) in the simple picture, 1 / mu in the high-gain DNL picture of
// proofs/hybrid_control.md section 7.
#pragma once

#include <array>
#include <vector>

#include "linear_loop.hpp"
#include "sensor_reading.hpp"

namespace puma::gain_margins {

struct PointMassLoop {
  double mass_kg = 10;  // m (robot side)
  double M_e_kg = 0.3;  // ignored by the rigid surface
  double B_e_N_s_m = 1;
  double k_e_N_m = 2000;
  double K_f = 100, K_fv = 500, K_fi = 100;
  bool compensate_measured_force = true;
  SensorReading reading = SensorReading::moving_mass_penetration;
};

// Plant state (x, x'); the split of linear_loop.hpp, assembled from the reading's pieces
// (assemble_force_loop): for (1.85) the bracket has the feedthrough d_u = -K_f M_e / m (c = 1).
ForceLoopModel point_mass_model(const PointMassLoop& p);

// Coefficients (a0, a1, a2, a3) of p(s), highest power first.
std::vector<double> point_mass_polynomial(const PointMassLoop& p);

// The Routh-Hurwitz region of the cubic a0 s^3 + a1 s^2 + a2 s + a3: all a_i > 0 and
// a1 a2 > a0 a3. Each a_i is affine in each of m, k_e, K_f, K_fv, K_fi and in the common gain
// factor kappa, so along any one of them the Hurwitz determinant a1 a2 - a0 a3 is a quadratic and
// the boundaries are its roots (and those of the a_i), in closed form. With c = 1:
//   rigid_surface            K_fv K_f > m K_fi                                 (k_e cancels)
//   moving_mass_penetration  (K_fv + B_e) K_f > (m + M_e) K_fi                 (k_e cancels)
//   moving_mass_interaction  (K_fv + K_f B_e) (K_f + K_fi B_e / k_e) + K_fi^2 M_e B_e / k_e
//                            > m K_fi                          (the K_f K_fi M_e k_e terms cancel)
// Every boundary below is the end of the stable interval that contains the loop's own value
// (the thesis' gains); inf / 0 when the interval is unbounded on that side, NaN when the loop
// itself is not stable.
struct PointMassRouth {
  bool stable = false;
  double hurwitz_margin = 0;      // (a1 a2 - a0 a3) / (a1 a2) (relative; > 0 stable)
  double max_stable_K_fi = 0;     // rigid: K_fv K_f / m
  double min_stable_K_fv = 0;     // a0 a3 / a2 - (a1 - K_fv), 0 when negative
  double min_stable_K_f = 0;      // rigid: m K_fi / K_fv
  double max_stable_mass_kg = 0;  // a1 a2 / a3 - (a0 - m): the robot-side m (when m itself is
                                  // not stable: the bound of the interval of m -> 0+)
  double min_stable_k_e_N_m = 0;  // 0 when stable down to k_e -> 0
  double max_stable_k_e_N_m = 0;  // inf for the two readings where k_e cancels (when stable)
  // The gain factor kappa on (K_f, K_fv, K_fi) that reaches the boundary: lower (0 when stable
  // for every small kappa > 0) and upper (inf when none). Rigid: kappa_lower = m K_fi/(K_fv K_f).
  double kappa_lower = 0, kappa_upper = 0;
};
PointMassRouth point_mass_routh(const PointMassLoop& p);

// The stable interval of a parameter p on which the cubic's coefficients are affine,
// a(p) = a_at_0 + p slope, that contains `nominal` (NaN, NaN when a(nominal) is not Hurwitz):
// the breakpoints are the real roots of a1 a2 - a0 a3 (a quadratic in p) and of each a_i.
struct StableInterval {
  double lower = 0, upper = 0;
};
StableInterval cubic_stable_interval(const std::array<double, 4>& a_at_0,
                                     const std::array<double, 4>& slope, double nominal);

// Whether a0 s^3 + a1 s^2 + a2 s + a3 is Hurwitz (closed form).
bool cubic_is_hurwitz(const std::array<double, 4>& a) noexcept;

}  // namespace puma::gain_margins
