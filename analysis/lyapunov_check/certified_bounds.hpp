// Certified bounds over the joint-limit box of the constants the Lyapunov argument of the
// passive law needs (proofs/lyapunov_bounds.md):
//   lambda_min(A(q)), lambda_max(A(q))   (A with the rotor inertias, all six joints; the
//                                         planar A_ff of joints 2, 3, 5 lies between them by
//                                         Cauchy interlacing),
//   k_C = sup_q sqrt(sum_k ||Gamma_k(q)||_2^2), so that ||C(q, qd)||_2 <= k_C ||qd||_2
//         (C = sum_k qd_k Gamma_k, triangle inequality and Cauchy-Schwarz),
//   k_g = sup_q ||g(q)||_2.
// Each is a best-first branch and bound over boxes of (q2, q3, q4, q5[, q6]) (q1 never enters:
// the templated dynamics work in frame 0; q6 is fixed when link 6 is axially symmetric about
// z6, which is checked exactly on the parameters, else it is subdivided too): on every box the
// centred forms of centred_forms.hpp give a rigorous upper bound of the quantity (maximised;
// lambda_min as -lambda_min), and a rigorous value at the box centre gives a lower bound of the
// extremum. The box with the largest upper bound is bisected along the joint with the largest
// first-order spread until that bound is within `relative_gap` of the best lower bound (or the
// box budget runs out: then the reported enclosure is wider, never wrong). Boxes are evaluated
// in batches in parallel and merged in a fixed order: results identical for any thread count.
//
// Eigenvalues of A over a box: the centred form taken into the eigenbasis V of A(centre), and
// the Cholesky certificate of interval_matrix.hpp (B - t V^T V PD => lambda_min > t), with
// Weyl's inequality on the joint-basis centred form as a fallback (eigen_enclosure below:
// |lambda_k(A) - lambda_k(A_mid)| <= ||R||_inf, the midpoint's eigenvalues certified by an
// interval Cholesky of A_mid - mu I). ||Gamma_k||_2^2 = lambda_max(Gamma_k^T Gamma_k) the same way
// in the eigenbasis of Gamma_k(c)^T Gamma_k(c); fallback ||M||_2 <= s_mid + sqrt(||R||_1
// ||R||_inf).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "puma560/dynamics/dynamic_model.hpp"

namespace puma::lyapunov {

struct CertificationSettings {
  int initial_divisions = 4;   // per subdivided joint, initial uniform grid
  long max_boxes = 4000;       // per quantity: boxes evaluated by the refinement (budget)
  double relative_gap = 1e-2;  // stop when (upper - lower) <= gap |lower|
  int threads = 1;
};

struct CertifiedQuantity {
  std::string name;  // "lambda_min_A", ...
  std::string unit;
  std::string definition;
  double certified_lower = 0;  // the extremal value over the box lies in [lower, upper]
  double certified_upper = 0;
  double best_sampled = 0;  // double evaluation (lib/puma560/dynamics) at the best point found
  JointVector best_q_rad = JointVector::Zero();
  long boxes_evaluated = 0;
  long boxes_open = 0;  // boxes still in the queue at the end
  bool gap_reached = false;
  double relative_gap = 0;            // (upper - lower) / |lower| reached
  double smallest_box_width_rad = 0;  // of the box that bounds the result
};

struct CertificationResult {
  JointVector lower_rad, upper_rad;    // the joint-limit box
  std::vector<int> subdivided_joints;  // 0-based
  bool q6_fixed = false;               // link 6 axially symmetric about z6: A, g independent of q6
  std::string q6_reason;
  CertificationSettings settings;
  CertifiedQuantity lambda_min, lambda_max, coriolis, gravity;
  // Random configurations in the box (lib/puma560/dynamics, double) against the certified
  // enclosures.
  long samples = 0;
  long samples_outside = 0;  // any sampled value beyond a certified bound (must be 0)
  double sampled_lambda_min = 0, sampled_lambda_max = 0, sampled_k_C = 0, sampled_k_g = 0;
  double sampled_coriolis_ratio = 0;  // max ||C(q, qd)||_2 / ||qd|| over random (q, qd): <= k_C
};

// Whether A and g do not depend on q6: link 6 has h_x = h_y = 0, I_xx = I_yy and no products
// of inertia (exact comparisons of the stored parameters), so a rotation about z6 leaves its
// inertia invariant and nothing is attached beyond it.
bool link6_axially_symmetric(const DynamicModel& dm);

CertificationResult certify_bounds(const DynamicModel& dm, const JointVector& lower_rad,
                                   const JointVector& upper_rad,
                                   const CertificationSettings& settings, long samples,
                                   std::uint64_t seed);

// --- building blocks (tested on their own) ---

// A rigorous lower bound of lambda_min and upper bound of lambda_max of every symmetric
// matrix in the interval matrix whose entries are [lo(i,j), hi(i,j)] (n <= 6).
struct EigenEnclosure {
  double lambda_min_lower = 0, lambda_max_upper = 0;
};
EigenEnclosure eigen_enclosure(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi);

// A rigorous upper bound of ||M||_2 over the interval matrix [lo, hi].
double spectral_norm_upper(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi);

// Whether every symmetric matrix of [lo, hi] is positive definite (interval Cholesky).
bool interval_cholesky_succeeds(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi);

}  // namespace puma::lyapunov
