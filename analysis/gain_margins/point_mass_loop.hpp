// The reduced force loop: one mass m along the contact normal, pushed by the PID law (3.28)
// against the environment (1.84) that moves with it (bilateral contact, x = delta):
//   m x'' = tau_n - (M_e x'' + B_e x' + k_e x + f^p)          (robot + environment)
//   tau_n = c k_e x + F^d + K_f (F^d - k_e x) - K_fv x' + K_fi z,   z' = F^d - k_e x
// with c = 1 when the controller adds the measured J^T F_e (the implemented default) and c = 0
// without it. Continuous characteristic polynomial (deviations, f^p = 0):
//   p(s) = (m + M_e) s^3 + (K_fv + B_e) s^2 + (K_f + 1 - c) k_e s + K_fi k_e
//   (proofs/gain_margins.md)
// m is the normal mass the rest of the controller leaves to the force loop: Lambda_nn =
// 1 / (J_n A^-1 J_n^T) in the simple picture, 1 / mu in the high-gain DNL picture of
// proofs/hybrid_control.md section 7.
#pragma once

#include <vector>

#include "linear_loop.hpp"

namespace puma::gain_margins {

struct PointMassLoop {
  double mass_kg = 10;  // m (robot side)
  double M_e_kg = 0.3;
  double B_e_N_s_m = 1;
  double k_e_N_m = 2000;
  double K_f = 100, K_fv = 500, K_fi = 100;
  bool compensate_measured_force = true;
};

// Plant state (x, x'); the split of linear_loop.hpp (K_pos = the compensation c k_e).
ForceLoopModel point_mass_model(const PointMassLoop& p);

// Coefficients of p(s), highest power first.
std::vector<double> point_mass_polynomial(const PointMassLoop& p);

// The Routh-Hurwitz region of the cubic a0 s^3 + a1 s^2 + a2 s + a3, in closed form: all a_i > 0
// and a1 a2 > a0 a3; with the coefficients above (c = 1) that is
//   K_fi > 0, K_f > 0, K_fv > -B_e and (K_fv + B_e) K_f > (m + M_e) K_fi        (k_e cancels).
struct PointMassRouth {
  bool stable = false;
  double hurwitz_margin = 0;      // a1 a2 - a0 a3, scaled by a1 a2 (relative; > 0 stable)
  double max_stable_K_fi = 0;     // (K_fv + B_e) K_f' / (m + M_e), K_f' = K_f + 1 - c
  double min_stable_K_fv = 0;     // (m + M_e) K_fi / K_f' - B_e  (0 when that is negative)
  double min_stable_K_f = 0;      // (m + M_e) K_fi / (K_fv + B_e) - (1 - c)
  double max_stable_mass_kg = 0;  // (K_fv + B_e) K_f' / K_fi - M_e: the robot-side m
  // The gain factor kappa on (K_f, K_fv, K_fi) that reaches the boundary: the lower one,
  // ((m + M_e) K_fi / K_f' - B_e) / K_fv (c = 1; 0 when the loop is stable for every kappa > 0);
  // there is no upper one in continuous time.
  double kappa_lower = 0;
};
PointMassRouth point_mass_routh(const PointMassLoop& p);

}  // namespace puma::gain_margins
