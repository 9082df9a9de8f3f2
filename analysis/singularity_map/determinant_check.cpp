#include "determinant_check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>

#include "puma560/kinematics/singularities.hpp"
#include "sampling.hpp"

namespace puma::singularity_map {

double DeterminantComparison::relative_mismatch() const noexcept {
  const double d = std::abs(numeric - closed_form);
  if (closed_form == 0) return d == 0 ? 0 : std::numeric_limits<double>::infinity();
  return d / std::abs(closed_form);
}

double DeterminantComparison::scaled_mismatch() const noexcept {
  return hadamard > 0 ? std::abs(numeric - closed_form) / hadamard : 0;
}

DeterminantComparison compare_determinant(const KinematicParameters& p, const JointVector& q,
                                          JacobianPoint point, JacobianFrame frame) noexcept {
  const Matrix6 J = geometric_jacobian(p, q, point, frame);
  DeterminantComparison c;
  c.closed_form = jacobian_determinant(p, q);
  c.numeric = J.partialPivLu().determinant();
  c.hadamard = 1;
  for (int j = 0; j < 6; ++j) c.hadamard *= J.col(j).norm();
  return c;
}

namespace {

struct StateResult {
  double relative = 0, scaled = 0, closed = 0;
  JointVector q = JointVector::Zero();
};

}  // namespace

DeterminantCheck check_determinant(const Model& model, const std::vector<double>& tool_lengths_m,
                                   int states, std::uint64_t seed, int threads) {
  if (states < 1) throw std::invalid_argument("the determinant check needs at least one state");
  std::vector<KinematicParameters> params;
  params.reserve(tool_lengths_m.size());
  for (double l6 : tool_lengths_m) params.push_back(kinematic_parameters(model, l6));
  const JointVector lo = model.lower_limits_rad(), hi = model.upper_limits_rad();

  std::vector<StateResult> results(static_cast<std::size_t>(states));
  parallel_for(
      results.size(), threads,
      [&](std::size_t i) {
        SplitMix64 rng = sample_rng(seed, Stream::determinant, i);
        StateResult& r = results[i];
        for (int j = 0; j < kDof; ++j) r.q[j] = rng.uniform(lo[j], hi[j]);
        for (const KinematicParameters& p : params)
          for (JacobianPoint point : {JacobianPoint::tool, JacobianPoint::wrist})
            for (JacobianFrame frame : {JacobianFrame::base, JacobianFrame::tool}) {
              const DeterminantComparison c = compare_determinant(p, r.q, point, frame);
              r.relative = std::max(r.relative, c.relative_mismatch());
              r.scaled = std::max(r.scaled, c.scaled_mismatch());
              r.closed = c.closed_form;
            }
      },
      "det J check");

  DeterminantCheck out;
  out.states = states;
  out.tool_lengths_m = tool_lengths_m;
  out.comparisons = states * static_cast<int>(params.size()) * 4;
  out.smallest_abs_closed = std::numeric_limits<double>::infinity();
  for (const StateResult& r : results) {  // index order: ties go to the first
    if (r.relative > out.worst_relative) {
      out.worst_relative = r.relative;
      out.worst_relative_q = r.q;
      out.worst_relative_closed = r.closed;
    }
    if (r.scaled > out.worst_scaled) {
      out.worst_scaled = r.scaled;
      out.worst_scaled_q = r.q;
    }
    out.smallest_abs_closed = std::min(out.smallest_abs_closed, std::abs(r.closed));
  }
  return out;
}

}  // namespace puma::singularity_map
