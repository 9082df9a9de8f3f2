// The Slotine-Li regressor Y(q, qd, v, a) with Y chi = A(q) a + C(q, qd) v + g(q), C the
// Christoffel matrix, from the library's Newton-Euler regressor Y(q, qd, qdd) (chi the 66
// standard parameters of regressor.hpp). C(q, qd) v = sum_jk Gamma_ijk qd_k v_j is bilinear and
// symmetric in (qd, v) (Gamma_ijk = Gamma_ikj), so by polarisation
//   C(q, qd) v = 1/4 [C(q, qd + v)(qd + v) - C(q, qd - v)(qd - v)]
// and Y(q, qd, v, a) = 1/4 [Y(q, qd + v, 0) - Y(q, qd - v, 0)] + Y(q, 0, a) (gravity cancels in
// the difference and comes back with the last term). The passive law's model residual is
// w = Y(q, qd, qd_r, qdd_r) (chi_hat - chi) (proofs/lyapunov_bounds.md).
#pragma once

#include "puma560/dynamics/regressor.hpp"

namespace puma::lyapunov {

Regressor slotine_li_regressor(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                               const JointVector& v, const JointVector& a);

}  // namespace puma::lyapunov
