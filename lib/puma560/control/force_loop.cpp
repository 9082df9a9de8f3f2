#include "puma560/control/force_loop.hpp"

namespace puma {

double force_loop_command_N(const ForceLoopGains& g, double F_desired_N, double measured_force_N,
                            double x_n_dot_m_s, double force_integral_N_s) noexcept {
  // Thesis (3.28), normal row.
  return F_desired_N + g.K_f * (F_desired_N - measured_force_N) - g.K_fv * x_n_dot_m_s +
         g.K_fi * force_integral_N_s;
}

double force_integral_rate_N(double F_desired_N, bool contact_mode, bool in_contact,
                             double measured_force_N) noexcept {
  return contact_mode && in_contact ? F_desired_N - measured_force_N : 0.0;
}

TaskVector normal_jacobian_transpose(const TaskCoordinates& c) noexcept {
  return (c.P.row(c.normal_row) * c.J).transpose();  // n_in^T J_v
}

}  // namespace puma
