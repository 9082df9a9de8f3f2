// Skew-symmetry of A_dot - 2C (proofs/coriolis_matrix.md; the property the passive law's
// V_dot = -r^T K_D r rests on) at random states: worst |x^T (A_dot - 2C) x| / (|x|^2 ||A_dot||_2),
// with C the library's Christoffel matrix (or any injected one) and A_dot from the
// independent templated dynamics (dA/dq by forward differentiation, times qd) -- not the
// library's A_dot, which is assembled as C + C^T and would make the check vacuous.
// Also the templated double instantiation against lib/puma560/dynamics (A, g, Christoffel symbols).
#pragma once

#include <cstdint>
#include <functional>

#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma::lyapunov {

using CoriolisFunction =
    std::function<Matrix6(const DynamicModel&, const JointVector& q, const JointVector& qd)>;

struct SkewCheckResult {
  long samples = 0;
  double tolerance = 1e-10;  // a relative defect above this is a violation
  long violations = 0;
  double worst_relative = 0;  // max |x^T N x| / (|x|^2 ||A_dot||_2), N = A_dot - 2C
  JointVector worst_q_rad = JointVector::Zero(), worst_qd_rad_s = JointVector::Zero();
  double worst_symmetric_part_relative = 0;  // max ||N + N^T||_F / (2 ||A_dot||_2)
  // Templated dynamics (double) against lib/puma560/dynamics, max relative difference.
  double templated_vs_lib_A = 0, templated_vs_lib_g = 0, templated_vs_lib_christoffel = 0;
  double lib_adot_vs_templated = 0;    // lib's A_dot against dA/dq qd
  double max_dependence_on_q1_q6 = 0;  // max |A(q) - A(q with q1, q6 changed)| / ||A||, lib
};

// q uniform in [lower, upper], qd uniform in [-max_rate, max_rate]^6, x uniform in [-1, 1]^6.
SkewCheckResult skew_check(const DynamicModel& dm, const JointVector& lower,
                           const JointVector& upper, double max_rate_rad_s, long samples,
                           std::uint64_t seed, int threads, const CoriolisFunction& coriolis = {});

}  // namespace puma::lyapunov
