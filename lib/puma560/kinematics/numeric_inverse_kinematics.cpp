#include "puma560/kinematics/numeric_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "puma560/internal/require.hpp"
#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/rotation_error.hpp"
#include "puma560/model/angles.hpp"

namespace puma {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLambdaStart = 1e-3;
constexpr double kLambdaMin = 1e-15;
constexpr double kLambdaMax = 1e10;
constexpr double kPolish = 1e-14;     // polish target (m, rad): a few ulps of the FK
constexpr int kPolishRejections = 6;  // rejected steps in a row that end the polish
constexpr int kStallWindow = 15;      // steps over which a descent must halve its error
// The closed form's bound on seeds (kMaxSeedAngleRad), restated to keep this file
// independent of it: beyond, a double cannot hold the angle well enough to be wrapped.
constexpr double kMaxStartAngleRad = 1000.0;

struct PoseError {
  Vector6 e;  // (dp, dtheta) in frame 0
  double position_m = 0, rotation_rad = 0;
  double cost() const noexcept { return e.squaredNorm(); }
  double residual() const noexcept { return std::max(position_m, rotation_rad); }
};

PoseError pose_error(const KinematicParameters& p, const Pose& X_d, const JointVector& q) {
  const Pose X = forward_kinematics_dh(p, q);
  PoseError r;
  r.e.head<3>() = X_d.translation() - X.translation();
  r.e.tail<3>() = rotation_log(X_d.linear() * X.linear().transpose());
  r.position_m = r.e.head<3>().norm();
  r.rotation_rad = rotation_angle_between(X_d.linear(), X.linear());
  return r;
}

JointVector project(const JointVector& q, const KinematicParameters& p, bool box) noexcept {
  if (!box) return q;
  return q.cwiseMax(p.lower_limit_rad).cwiseMin(p.upper_limit_rad);
}

// Max over joints of |a - b|, modulo 2 pi on the torus.
double joint_distance(const JointVector& a, const JointVector& b, bool box) noexcept {
  double d = 0;
  for (int i = 0; i < kDof; ++i)
    d = std::max(d, std::abs(box ? a[i] - b[i] : wrap_to_pi(a[i] - b[i])));
  return d;
}

double smallest_singular_value(const Matrix6& J, Vector6* v) {
  const Eigen::JacobiSVD<Matrix6> svd(J, Eigen::ComputeFullV);
  if (v) *v = svd.matrixV().col(kDof - 1);
  return svd.singularValues()[kDof - 1];
}

// The same input contract as inverse_kinematics (kept here so that this file depends on
// nothing of the closed form).
void validate_target(const Pose& X) {
  const auto& m = X.matrix();
  require(m.topRows<3>().allFinite(), "numeric IK: the pose has a non-finite entry");
  const Eigen::Matrix3d R = X.linear();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= 1e-9) || R.determinant() < 0)
    throw std::invalid_argument(
        "numeric IK: the pose rotation is not a rotation (max |R^T R - I| = " +
        std::to_string(err) + ", det " + std::to_string(R.determinant()) + ")");
}

void validate_options(const KinematicParameters& p, const NumericIkOptions& o) {
  require(o.starts >= 1, "numeric IK: starts must be at least 1");
  require(o.max_iterations >= 1, "numeric IK: max_iterations must be at least 1");
  require(o.tolerance > 0 && o.cluster_tolerance_rad > 0 && o.family_tolerance > 0 &&
              o.family_probe_rad > 0 && o.family_sigma_threshold >= 0,
          "numeric IK: tolerances must be positive");
  if (o.within_joint_limits)
    for (int i = 0; i < kDof; ++i)
      if (!(p.lower_limit_rad[i] <= p.upper_limit_rad[i]) || !std::isfinite(p.lower_limit_rad[i]) ||
          !std::isfinite(p.upper_limit_rad[i]))
        throw std::invalid_argument("numeric IK: joint " + std::to_string(i + 1) +
                                    " has an empty or infinite limit interval");
}

// Descent with its own acceptance tolerance (the family probes use a looser one). It keeps
// polishing past the tolerance, down to kPolish or until no damping gives progress: at a
// regular solution that costs one or two quadratic steps, and at a double root (where the
// error grows with the square of the distance and stalls near 1e-12 in double precision) it
// brings the end point as close to the root as rounding allows, so that nearby descents
// cluster together.
NumericIkDescent descend(const KinematicParameters& p, const Pose& X_d, const JointVector& q0,
                         const NumericIkOptions& o, double tolerance) {
  const bool box = o.within_joint_limits;
  JointVector q = project(q0, p, box);
  PoseError err = pose_error(p, X_d, q);
  double lambda = kLambdaStart;
  NumericIkDescent out;
  int it = 0;
  double residual_at_check = std::numeric_limits<double>::infinity();
  while (it < o.max_iterations && err.residual() > kPolish) {
    const Matrix6 J = geometric_jacobian(p, q, JacobianPoint::tool, JacobianFrame::base);
    const Matrix6 JtJ = J.transpose() * J;
    const Vector6 g = J.transpose() * err.e;
    bool accepted = false;
    // Once within tolerance, a few rejections in a row mean rounding has taken over.
    int rejections_left =
        err.residual() <= tolerance ? kPolishRejections : std::numeric_limits<int>::max();
    while (lambda <= kLambdaMax && rejections_left-- > 0) {
      Matrix6 A = JtJ;
      A.diagonal().array() += lambda;
      const JointVector q_try = project(q + A.ldlt().solve(g), p, box);
      const PoseError err_try = pose_error(p, X_d, q_try);
      if (err_try.cost() < err.cost()) {
        q = q_try;
        err = err_try;
        lambda = std::max(lambda / 5, kLambdaMin);
        accepted = true;
        break;
      }
      lambda *= 8;
    }
    if (!accepted) break;  // no descent direction left at any damping: stagnated
    ++it;
    // A descent that has not halved its error in kStallWindow steps is crawling along a
    // singular valley (the folded elbow, where the wrist centre passes within 2 mm of the
    // shoulder, is the worst): give it up, other starts do better.
    if (it % kStallWindow == 0 && it >= 2 * kStallWindow) {
      if (err.residual() > tolerance && err.residual() > 0.5 * residual_at_check) break;
      residual_at_check = err.residual();
    } else if (it == kStallWindow) {
      residual_at_check = err.residual();
    }
  }
  out.q_rad = q;
  if (!box) {
    // The residual reported is that of the wrapped angles returned, not of q.
    for (int i = 0; i < kDof; ++i) out.q_rad[i] = wrap_to_pi(q[i]);
    if (out.q_rad != q) err = pose_error(p, X_d, out.q_rad);
  }
  out.position_error_m = err.position_m;
  out.rotation_error_rad = err.rotation_rad;
  out.iterations = it;
  out.converged = err.residual() <= tolerance;
  return out;
}

// True when descents from both sides of q along the near-null direction v stay on the
// solution set away from q.
bool lies_on_family(const KinematicParameters& p, const Pose& X_d, const JointVector& q,
                    const Vector6& v, const NumericIkOptions& o) {
  const bool box = o.within_joint_limits;
  for (double sign : {1.0, -1.0}) {
    const JointVector start = q + sign * o.family_probe_rad * v;
    const NumericIkDescent d = descend(p, X_d, start, o, o.family_tolerance);
    if (!d.converged) return false;
    if (joint_distance(d.q_rad, q, box) < o.family_probe_rad / 3) return false;
  }
  return true;
}

}  // namespace

bool NumericIkResult::infinitely_many() const noexcept {
  return std::any_of(solutions.begin(), solutions.end(),
                     [](const NumericIkSolution& s) { return s.on_family; });
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) noexcept {
  Eigen::Quaterniond h(R);  // Eigen's conversion is stable for every angle
  if (h.w() < 0) h.coeffs() = -h.coeffs();
  const Eigen::Vector3d u = h.vec();
  const double n = u.norm();
  if (n < 1e-300) return 2 * u;
  const double angle = 2 * std::atan2(n, h.w());  // [0, pi]
  return (angle / n) * u;
}

NumericIkDescent numeric_ik_descent(const KinematicParameters& p, const Pose& X_0E_desired,
                                    const JointVector& q0_rad, const NumericIkOptions& options) {
  validate_target(X_0E_desired);
  validate_options(p, options);
  if (!q0_rad.allFinite())
    throw std::invalid_argument("numeric IK: the start has a non-finite joint angle");
  if (q0_rad.cwiseAbs().maxCoeff() > kMaxStartAngleRad)
    throw std::invalid_argument("numeric IK: a start angle is beyond +-1000 rad");
  return descend(p, X_0E_desired, q0_rad, options, options.tolerance);
}

NumericIkResult numeric_inverse_kinematics(const KinematicParameters& p, const Pose& X_0E_desired,
                                           const NumericIkOptions& options) {
  validate_target(X_0E_desired);
  validate_options(p, options);
  const bool box = options.within_joint_limits;
  SplitMix64 rng{options.seed};
  NumericIkResult result;
  result.best_residual = std::numeric_limits<double>::infinity();
  for (int k = 0; k < options.starts; ++k) {
    JointVector q0;
    for (int i = 0; i < kDof; ++i)
      q0[i] = box ? std::min(rng.uniform(p.lower_limit_rad[i], p.upper_limit_rad[i]),
                             p.upper_limit_rad[i])
                  : rng.uniform(-kPi, kPi);
    const NumericIkDescent d = descend(p, X_0E_desired, q0, options, options.tolerance);
    result.best_residual =
        std::min(result.best_residual, std::max(d.position_error_m, d.rotation_error_rad));
    if (!d.converged) continue;
    ++result.converged_starts;
    auto same = std::find_if(
        result.solutions.begin(), result.solutions.end(), [&](const NumericIkSolution& s) {
          return joint_distance(s.q_rad, d.q_rad, box) <= options.cluster_tolerance_rad;
        });
    NumericIkSolution s;
    s.q_rad = d.q_rad;
    s.position_error_m = d.position_error_m;
    s.rotation_error_rad = d.rotation_error_rad;
    if (same == result.solutions.end()) {
      s.hits = 1;
      result.solutions.push_back(s);
    } else {
      s.hits = same->hits + 1;
      if (s.residual() < same->residual())
        *same = s;
      else
        same->hits = s.hits;
    }
  }
  for (NumericIkSolution& s : result.solutions) {
    Vector6 v;
    s.sigma_min = smallest_singular_value(
        geometric_jacobian(p, s.q_rad, JacobianPoint::tool, JacobianFrame::base), &v);
    s.on_family = s.sigma_min <= options.family_sigma_threshold &&
                  lies_on_family(p, X_0E_desired, s.q_rad, v, options);
  }
  std::sort(result.solutions.begin(), result.solutions.end(),
            [](const NumericIkSolution& a, const NumericIkSolution& b) {
              return std::lexicographical_compare(a.q_rad.begin(), a.q_rad.end(), b.q_rad.begin(),
                                                  b.q_rad.end());
            });
  return result;
}

}  // namespace puma
