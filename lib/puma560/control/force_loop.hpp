// The PID force loop of (3.28) along the compliance normal z_c, shared by the chapter-2
// structures that add it to a position loop (Raibert-Craig, Fig. 2.11 / Fig. 2.14):
//   b = F^d + K_f (F^d - F) - K_fv x_n_dot + K_fi int (F^d - F) dt,   Gamma_F = J_n^T b
// with J_n = z_c^T J_v (the inward-normal row of J_c) and F the measured normal force
// (1.85). The same formula as HybridController's force loop
// (lib/puma560/control/hybrid_controller); the integral runs only in contact mode while the sensor
// reports contact.
#pragma once

#include <Eigen/Core>

#include "puma560/control/hybrid_controller.hpp"

namespace puma {

// The bracket b [N] of (3.28). x_n_dot [m/s] is the inward normal velocity of the tool.
double force_loop_command_N(const ForceLoopGains& g, double measured_force_N, double x_n_dot_m_s,
                            double force_integral_N_s) noexcept;

// d/dt of the force integral [N]: F^d - F when integrating, else 0.
double force_integral_rate_N(const ForceLoopGains& g, bool contact_mode, bool in_contact,
                             double measured_force_N) noexcept;

}  // namespace puma
