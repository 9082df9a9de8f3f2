// The simulation cross-check of a worst case: the thesis experiment's free phase run with the
// controller's model perturbed by the worst-case delta (perturbed_model, built in code: the
// scenario format has no per-parameter error), the simulated control-coordinate errors
// against a RIGOROUS bound computed along the simulated run itself, and separately against
// the prediction from the desired trajectory.
//
// DNL (free motion, S = I, continuous controller): with q_dd the plant's own acceleration,
//   P e_dd_X + K_v P e_d_X + K_p P e_X = f(t),  f = P J A_hat^-1 Y(q, q_d, q_dd)(chi - chi_hat)
// exactly (Thesis (3.25) re-derived; WorstCaseResidual.DnlResidual...). P = diag(R_c0, I) with
// R_c0 a rotation (constant in the planar task) and K_p, K_v equal on the position rows, so
// the base-frame error obeys e_dd_X + K_v e_d_X + K_p e_X = P^T f and, with h the impulse
// response of 1 / (s^2 + K_v s + K_p) and e_c = P e_X,
//   |e_c,i(t)| <= c_0 + ||h||_1 sup|f_i| + omega_max ||s h||_1 sup||f_pos||_2   (position rows)
// where ||R(t) R(tau)^T - I||_2 <= omega_max |t - tau| (omega_max = sup ||R_c0_dot||_2; 0 in the
// planar task) and c_0 = sup|e_hom| <= sup|h_dot + K_v h| |e(0)| + sup|h| |e_d(0)| the
// initial-condition term. The sups are taken at every logged sample of the run.
//
// Passive (the consistent Slotine-Li law): A_hat r_d + (C_hat + K_D) r = -w, w = Y(q, q_d,
// q_dd)(chi - chi_hat) exactly. With rho = sqrt(r^T A_hat r) and A_hat_d - 2 C_hat skew (C_hat
// Christoffel-consistent for any parameter vector), rho rho_d = -r^T K_D r - r^T w, so
//   rho_d <= -mu(t) rho + s(t),  mu = lambda_min(A_hat^-1/2 K_D A_hat^-1/2),  s = ||A_hat^-1/2
//   w||_2,
// and the comparison lemma gives rho <= rho_bar (the linear comparison ODE integrated exactly
// between samples with the worse endpoint values). The errors: e_d_X + Lambda e_X = -J r
// (Lambda equal on the position rows), u_c = -P J r, |u_c,i| <= ||(P J)_i A_hat^-1/2|| rho_bar, and
//   |e_c,i(t)| <= |e_c(0)| + sup|u_c,i| / Lambda_i + omega_max sup||u_c,pos|| / Lambda^2.
// The quasi-static prediction sup|f_i| / Lambda_i (r_d = 0) is reported too, as a prediction.
#pragma once

#include <string>
#include <vector>

#include "puma560/experiment/experiment.hpp"
#include "residual.hpp"

namespace puma::worst_case {

// ||h||_1 of 1 / (s^2 + Kv s + Kp).
double second_order_impulse_l1(double Kp, double Kv);
// ||t h(t)||_1 of the same impulse response (quadrature of the closed form).
double second_order_impulse_moment(double Kp, double Kv);
// sup_t |h_dot + Kv h| and sup_t |h| (the homogeneous response to e(0) = 1 and to e_d(0) = 1).
void second_order_homogeneous_peaks(double Kp, double Kv, double& from_position, double& from_rate);

// Relative margin of the rigorous check (sampled sups, RK4 error).
inline constexpr double kBoundMargin = 1e-3;

struct CrossCheck {
  bool ran = false;
  std::string status;  // the simulation status
  double end_time_s = 0;
  int direction = 0;
  int samples = 0;                    // logged samples the sups are taken over
  std::vector<double> max_abs_error;  // simulated, per control coordinate
  // Along the simulated (actual) run. DNL: sup|f_i| at the actual state. Passive: sup of
  // the bound on |u_c,i| (rigorous) and, separately, sup of the quasi-static f_i.
  std::vector<double> sup_residual_actual;
  std::vector<double> sup_quasi_static_actual;  // passive only
  std::vector<double> rigorous_bound;           // per control coordinate
  std::vector<double> ratio_to_bound;           // max_abs_error / rigorous_bound
  bool within_rigorous_bound = false;           // every row, with kBoundMargin
  bool rigorous = true;          // false when the gains are not equal on the rotating block
  double initial_term = 0;       // the c_0 / |e(0)| part of the bound (max over rows)
  double frame_rate_max = 0;     // omega_max [rad/s]
  double identity_residual = 0;  // DNL: max |lhs - f| / max|f| along the run (should be ~0)
  // Passive: the comparison lemma checked on the run (rho <= rho_bar at every sample).
  double rho_max = 0, rho_bar_max = 0, mu_min = 0;
  bool comparison_holds = true;
  // From the desired trajectory (the samples the search used): sup|f_i| there, the bound it
  // predicts (||h||_1 sup|f_i| or sup|f_i| / Lambda_i), and the excess of the actual-state sup.
  std::vector<double> sup_residual_desired;
  std::vector<double> predicted_from_desired;
  std::vector<double> actual_over_desired;  // sup_residual_actual (or quasi-static) / desired
};

struct CrossCheckOptions {
  double log_interval_s = 1e-3;  // the samples the sups are taken at (a multiple of the RK4 step)
};

// `delta_full`: 66 relative errors. The run ends at `end_time_s` (the end of the free phase).
CrossCheck simulate_worst_case(const Experiment& e, const ResidualSetup& setup,
                               const ParameterVector& delta_full,
                               const std::vector<ArmState>& free_samples, int direction,
                               double end_time_s, const CrossCheckOptions& options = {});

}  // namespace puma::worst_case
