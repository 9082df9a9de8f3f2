// The PID force loop of (3.28) along the compliance normal z_c, the one every law with an
// explicit force loop adds to its position loop (the hybrid DNL and Passive laws of chapter
// 3, hybrid_controller.hpp; Raibert-Craig, Fig. 2.11 / Fig. 2.14):
//   b = F^d + K_f (F^d - F) - K_fv x_n_dot + K_fi int (F^d - F) dt,   Gamma_F = J_n^T b
// with J_n = z_c^T J_v (the inward-normal row of J_c = P J) and F the measured normal force
// (1.85). The integral runs only in contact mode while the sensor reports contact.
// F^d is an argument: the hybrid laws ramp it in after the touch (ContactTransition).
#pragma once

#include "puma560/control/task_coordinates.hpp"

namespace puma {

struct ForceLoopGains {
  double K_f = 100;         // proportional [-]
  double K_fv = 500;        // velocity damping along z_c [N s/m]
  double K_fi = 100;        // integral [1/s]
  double F_desired_N = 10;  // F^d along z_c (the tool pushes on the environment)
};

// The bracket b [N] of (3.28) for the desired force F^d [N]. x_n_dot [m/s] is the inward
// normal velocity of the tool.
double force_loop_command_N(const ForceLoopGains& g, double F_desired_N, double measured_force_N,
                            double x_n_dot_m_s, double force_integral_N_s) noexcept;

// d/dt of the force integral [N]: F^d - F when integrating, else 0.
double force_integral_rate_N(double F_desired_N, bool contact_mode, bool in_contact,
                             double measured_force_N) noexcept;

// J_n^T = (P J)^T row normal_row: the force loop's torque direction on the free joints, so
// that Gamma_F = J_n^T b and x_n_dot = J_n q_dot (free joints).
TaskVector normal_jacobian_transpose(const TaskCoordinates& c) noexcept;

}  // namespace puma
