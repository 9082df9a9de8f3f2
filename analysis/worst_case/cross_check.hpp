// The simulation cross-check of a worst case: the thesis experiment's free phase run with the
// controller's model perturbed by the worst-case delta (perturbed_model, built in code: the
// scenario format has no per-parameter error), the simulated control-coordinate errors
// against the bound the residual predicts.
//
// DNL: e_dd + K_v e_d + K_p e = f(t) per row (free motion, diagonal gains, P constant in the
// planar task; e(0) = 0 at the start pose at rest), so |e_i(t)| <= ||h||_1 sup |f_i| with h the
// impulse response of 1 / (s^2 + K_v s + K_p): ||h||_1 = coth(sigma pi / (2 w_d)) / K_p when
// underdamped (sum of the geometric series of the half-period lobes), 1 / K_p otherwise.
// sup |f_i| is taken over the trajectory samples with this delta. Passive: e_d + Lambda e = f
// quasi-statically (the r-dynamics A_hat r_d + (C_hat + K_D) r = -w neglected), so the
// prediction |e_i| <= sup |f_i| / Lambda_ii is not a proof; the ratio is reported.
#pragma once

#include <string>
#include <vector>

#include "experiment/experiment.hpp"
#include "residual.hpp"

namespace puma::worst_case {

// ||h||_1 of 1 / (s^2 + Kv s + Kp).
double second_order_impulse_l1(double Kp, double Kv);

struct CrossCheck {
  bool ran = false;
  std::string status;               // the simulation status
  double end_time_s = 0;
  int direction = 0;
  std::vector<double> max_abs_error;  // simulated, per control coordinate
  std::vector<double> sup_residual;   // sup_t |f_i| along the samples with this delta
  std::vector<double> predicted_bound;  // ||h||_1 sup|f_i| (DNL) or sup|f_i| / Lambda_ii (passive)
  bool within_bound = false;          // simulated <= predicted on every row (both laws)
};

// `delta_full`: 66 relative errors. The run ends at `end_time_s` (the end of the free phase).
CrossCheck simulate_worst_case(const Experiment& e, const ResidualSetup& setup, const ParameterVector& delta_full,
                               const std::vector<ArmState>& free_samples, int direction, double end_time_s);

}  // namespace puma::worst_case
