// Check (1) of issue 6: the closed form of det J (lib/puma560/kinematics/singularities.hpp,
//   det J = a2 (d4 c3 - a3 s3)(d4 s23 + a2 c2 + a3 c23) s5,
// thesis §1.3.3.1 with the third factor corrected in proofs/errata.md) against the
// determinant of the geometric Jacobian (1.70) computed numerically (LU), at random states
// inside the joint limits, for several tool lengths, both Jacobian points and both frames.
#pragma once

#include <cstdint>
#include <vector>

#include "puma560/kinematics/jacobian.hpp"
#include "puma560/model/model.hpp"

namespace puma::singularity_map {

struct DeterminantComparison {
  double closed_form = 0;  // m^3 (three rows m/rad, three rows rad/rad)
  double numeric = 0;      // det of geometric_jacobian(p, q, point, frame), by LU
  // Hadamard's bound, the product of J's column norms: |det J| <= hadamard, and the
  // rounding error of a numeric determinant is a few eps times it.
  double hadamard = 0;
  // |numeric - closed| / |closed| (+inf when the closed form is 0 and the numeric is not).
  double relative_mismatch() const noexcept;
  // |numeric - closed| / hadamard: a mismatch that stays meaningful at singular states.
  double scaled_mismatch() const noexcept;
};

DeterminantComparison compare_determinant(const KinematicParameters& p, const JointVector& q_rad,
                                          JacobianPoint point, JacobianFrame frame) noexcept;

struct DeterminantCheck {
  int states = 0;                      // random joint states (each at every tool length,
  std::vector<double> tool_lengths_m;  // point and frame: 4 comparisons per length)
  int comparisons = 0;
  double worst_relative = 0;  // max relative_mismatch()
  JointVector worst_relative_q = JointVector::Zero();
  double worst_relative_closed = 0;  // the closed form there
  double worst_scaled = 0;           // max scaled_mismatch()
  JointVector worst_scaled_q = JointVector::Zero();
  double smallest_abs_closed = 0;  // the sample nearest to a singularity, |det| (m^3)
};

// `states` states uniform inside the model's joint limits, sample i drawn from
// sample_rng(seed, Stream::determinant, i); the result does not depend on `threads`
// (ties of the maxima go to the lowest index). Throws std::invalid_argument when states < 1.
DeterminantCheck check_determinant(const Model& model, const std::vector<double>& tool_lengths_m,
                                   int states, std::uint64_t seed, int threads);

}  // namespace puma::singularity_map
