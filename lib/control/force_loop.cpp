#include "control/force_loop.hpp"

namespace puma {

double force_loop_command_N(const ForceLoopGains& g, double F, double x_n_dot,
                            double integral) noexcept {
  // Thesis (3.28), normal row.
  return g.F_desired_N + g.K_f * (g.F_desired_N - F) - g.K_fv * x_n_dot + g.K_fi * integral;
}

double force_integral_rate_N(const ForceLoopGains& g, bool contact_mode, bool in_contact,
                             double F) noexcept {
  return contact_mode && in_contact ? g.F_desired_N - F : 0.0;
}

}  // namespace puma
