// Confirmation of a worst case by a second, constrained solver: Ipopt (interior point, exact
// Hessian) on a LIFTED, smooth form of the problem of search.hpp. The original
//   maximise s f_i(delta) = s (P J)_i M(delta)^-1 W delta  s.t.  |delta_k| <= x,  A_hat(delta) >=
//   alpha A
// has a rational objective that is unbounded where M is singular, and a lambda_min constraint
// that is not smooth; an interior-point method, which keeps only the bounds feasible, was
// drawn into the infeasible region (Maximum_Iterations_Exceeded with |f| ~ 1e8 in the first
// version). M and A_hat are affine in delta (residual.hpp), so with v = M^-1 W delta and a
// lower-triangular L_c (diagonal >= 0),
//   maximise s (P J)_i v   s.t.  M(delta) v - W delta = 0                       (n, bilinear)
//                                L_c L_c^T - A_hat(delta) + alpha A = 0          (n(n+1)/2,
//                                quadratic) |delta_k| <= x,  (L_c)_rr >= 0
// is polynomial everywhere (every PSD matrix has such a Cholesky factor, so the feasible sets
// are the same). Started at the NLopt optimum, user scaling by the start's magnitudes.
// Certificates, recomputed here (not Ipopt's word alone):
//  - lifted KKT from Ipopt's multipliers: || grad obj + J_g^T lambda - z_L + z_U ||_inf,
//    complementarity of the bounds, equality violation (all unscaled);
//  - multiplier-free KKT of the ORIGINAL problem at Ipopt's delta, with the constraint as
//    A_hat - alpha A >= 0 (its multiplier Z = U Xi U^T >= 0 on the eigenvectors near alpha, so a
//    multiple lambda_min is handled; the 0, 1, ... smallest eigenvectors are tried, the best
//    kept) fitted by weighted least squares, then per component |s_k| min(1, d_k / x),
//    s = s grad f + H xi and d_k the distance to the bound s_k pushes towards (stationarity
//    when free, bound complementarity near it), relative to ||grad f||_inf.
// Not thread-safe (MUMPS): call from one thread.
#pragma once

#include <string>

#include "residual.hpp"

namespace puma::worst_case {

struct OriginalKkt {
  double residual = 0;               // relative to ||s grad f||_inf
  double constraint_multiplier = 0;  // trace of the PSD multiplier of A_hat - alpha A >= 0
  double multiplier_min_eigenvalue =
      0;  // of the fitted Xi before the PSD projection (< 0: wrong sign)
  int active_eigenvalues = 0;
  int multiplier_eigenvectors = 0;  // how many of them the best multiplier uses        //
                                    // eigenvalues of L^-1 A_hat L^-T within 1e-4 of alpha
  int at_bounds = 0, free_components = 0;
  bool constraint_active = false;
};

// KKT of the original problem (maximise s f_i) at delta, multipliers estimated here.
OriginalKkt original_kkt(const ResidualAtState& r, int i, double sign, double box_fraction,
                         double min_inertia_ratio, const Eigen::VectorXd& delta);

struct IpoptConfirmation {
  bool ran = false;
  bool solved = false;  // Ipopt converged (Solve_Succeeded / acceptable) AND the certificates hold
  std::string status;
  std::string failure_reason;  // when not solved
  int iterations = 0;
  int attempts = 0;  // 2 when the first one was not certified (see confirm_with_ipopt)
  Eigen::VectorXd delta;
  double f = 0;  // f_i at Ipopt's delta, from the original residual
  double inertia_ratio = 1;
  double ipopt_kkt_error = 0;  // Ipopt's unscaled overall NLP error
  // Lifted problem, from Ipopt's multipliers (unscaled).
  double stationarity = 0, complementarity = 0, primal_infeasibility = 0;
  // Original problem at Ipopt's delta.
  double original_infeasibility = 0;  // max(alpha - rho, |delta| - x, 0)
  OriginalKkt original;
  double kkt_residual() const {
    return std::max({stationarity, complementarity, primal_infeasibility});
  }
};

inline constexpr double kKktCertified = 1e-6;  // relative original-space KKT residual
inline constexpr double kFeasibleTolerance = 1e-9;
inline constexpr double kActiveDistance =
    1e-6;  // a bound (x relative) or rho - alpha this close counts as active

IpoptConfirmation confirm_with_ipopt(const ResidualAtState& r, int i, double sign,
                                     double box_fraction, double min_inertia_ratio,
                                     const Eigen::VectorXd& start, double tol = 1e-10,
                                     int max_iterations = 500);

}  // namespace puma::worst_case
