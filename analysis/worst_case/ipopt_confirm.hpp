// Confirmation of a worst case by a second, constrained solver: Ipopt (interior point,
// limited-memory Hessian) on the same problem as search.hpp,
//   minimise -s f_i(delta)  s.t.  -x <= delta <= x,  rho(delta) >= alpha,
// started from the NLopt optimum, with the KKT residual Ipopt reports and one recomputed
// here from the multipliers it returns (so the certificate does not rest on Ipopt alone):
//   stationarity  || -s grad f_i - lambda grad rho - z_L + z_U ||_inf  (Ipopt's sign convention
//   with g = rho in [alpha, inf): grad f + grad g lambda - z_L + z_U = 0),
//   complementarity max(z_L (delta - lo), z_U (hi - delta), |lambda| (rho - alpha)), and
//   primal infeasibility. Not thread-safe (MUMPS): call from one thread.
#pragma once

#include <string>

#include "residual.hpp"

namespace puma::worst_case {

struct IpoptConfirmation {
  bool solved = false;           // Ipopt returned Solve_Succeeded or Solved_To_Acceptable_Level
  std::string status;
  int iterations = 0;
  Eigen::VectorXd delta;
  double f = 0;                  // f_i at Ipopt's solution
  double inertia_ratio = 1;
  double ipopt_kkt_error = 0;    // Ipopt's unscaled overall NLP error
  double stationarity = 0, complementarity = 0, primal_infeasibility = 0;  // recomputed
  double kkt_residual() const { return std::max({stationarity, complementarity, primal_infeasibility}); }
};

IpoptConfirmation confirm_with_ipopt(const ResidualAtState& r, int i, double sign, double box_fraction,
                                     double min_inertia_ratio, const Eigen::VectorXd& start, double tol = 1e-10);

}  // namespace puma::worst_case
