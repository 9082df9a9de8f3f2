#include "puma560/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "puma560/kinematics/ik_names.hpp"
#include "puma560/kinematics/rotation_error.hpp"
#include "puma560/model/angles.hpp"
#include "puma560/output/number_format.hpp"

namespace puma {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// The alias x + 2 pi k nearest to `target`.
double alias_nearest(double x, double target) noexcept {
  return target + remainder_2pi(x - target);
}

struct ArmSolution {
  double theta1 = 0, theta2 = 0, theta3 = 0;
  // Reused by the wrist and the residual.
  double c1 = 0, s1 = 0, c2 = 0, s2 = 0, c3 = 0, s3 = 0, c23 = 0, s23 = 0;
  IkBranch branch;
  std::uint32_t flags = 0;
};

// Joints 4, 5, 6 for a given arm solution, (1.44)-(1.58), with their cosines and sines;
// `theta4_if_singular` is used when sin(theta5) vanishes.
struct WristSolution {
  double theta4, theta5, theta6;
  double c4, s4, c5, s5, c6, s6;
  bool singular;
};

WristSolution solve_wrist(const Eigen::Matrix3d& R, const ArmSolution& a, double sin5_tolerance,
                          double theta4_if_singular) noexcept {
  const double c1 = a.c1, s1 = a.s1, c23 = a.c23, s23 = a.s23;
  const double r13 = R(0, 2), r23 = R(1, 2), r33 = R(2, 2);

  // (1.44), (1.45): z6 in frame 3 gives (s4 s5, c4 s5).
  const double s4s5 = -s1 * r13 + c1 * r23;
  const double c4s5 = c1 * c23 * r13 + s1 * c23 * r23 - s23 * r33;
  const double m = std::sqrt(s4s5 * s4s5 + c4s5 * c4s5);
  WristSolution w{};
  w.singular = m <= sin5_tolerance;
  if (w.singular) {
    w.theta4 = theta4_if_singular;
    w.c4 = std::cos(w.theta4);
    w.s4 = std::sin(w.theta4);
  } else {
    w.theta4 = std::atan2(s4s5, c4s5);  // (1.46), with s5 > 0
    w.c4 = c4s5 / m;
    w.s4 = s4s5 / m;
  }
  const double c4 = w.c4, s4 = w.s4;

  // (1.49)-(1.51): z6 against x4 and z4.
  const double s5 =
      r13 * (c1 * c23 * c4 - s1 * s4) + r23 * (s1 * c23 * c4 + c1 * s4) - r33 * s23 * c4;
  const double c5 = r13 * c1 * s23 + r23 * s1 * s23 + r33 * c23;
  w.theta5 = std::atan2(s5, c5);
  const double n5 = std::sqrt(s5 * s5 + c5 * c5);
  w.s5 = s5 / n5;
  w.c5 = c5 / n5;

  // (1.56)-(1.58), with the parenthesis of the printed (1.56) corrected (errata): x6 and y6
  // against y4 = (-c1 c23 s4 - s1 c4, -s1 c23 s4 + c1 c4, s23 s4).
  const double y4x = -c1 * c23 * s4 - s1 * c4;
  const double y4y = -s1 * c23 * s4 + c1 * c4;
  const double y4z = s23 * s4;
  const double s6 = R(0, 0) * y4x + R(1, 0) * y4y + R(2, 0) * y4z;
  const double c6 = R(0, 1) * y4x + R(1, 1) * y4y + R(2, 1) * y4z;
  w.theta6 = std::atan2(s6, c6);
  const double n6 = std::sqrt(s6 * s6 + c6 * c6);
  w.s6 = s6 / n6;
  w.c6 = c6 / n6;
  return w;
}

// Among the aliases x + 2 pi k inside [lower, upper]: the one nearest the seed when there
// is one; otherwise x itself when inside, else the alias nearest zero. None: nullopt.
std::optional<double> alias_within_limits(double x, double lower, double upper,
                                          std::optional<double> seed) noexcept {
  std::optional<double> best;
  const double target = seed ? *seed : 0.0;
  for (int k = -2; k <= 2; ++k) {
    double cand = x + k * kTwoPi;
    // A solution exactly on a limit comes back from the closed form a few ulps outside it:
    // accept it within kJointLimitToleranceRad and put it on the limit (found by
    // analysis/ik_verify on its joint-limit-edge poses).
    if (cand < lower - kJointLimitToleranceRad || cand > upper + kJointLimitToleranceRad) continue;
    cand = std::clamp(cand, lower, upper);
    if (!seed && k == 0) return cand;
    if (!best || std::abs(cand - target) < std::abs(*best - target)) best = cand;
  }
  return best;
}

double seed_distance(const JointVector& q, const JointVector& seed, SeedDistance kind) {
  const JointVector d = q - seed;
  return kind == SeedDistance::l2 ? d.norm() : d.cwiseAbs().maxCoeff();
}

// (1.44)-(1.59): the wrist of each arm solution and, unless the wrist is singular, its (1.59)
// flip partner, into all[0, n) with the trigonometry each reuses for its residual; returns n.
int add_wrist_solutions(const Eigen::Matrix3d& R, const std::array<ArmSolution, 4>& arms,
                        int n_arms, const IkOptions& opt, std::array<IkSolution, 8>& all,
                        std::array<JointTrigonometry, 8>& trig, IkResult& result) {
  // Wrapped before its cosine and sine are taken, so that the trigonometry reused by the
  // residual is that of the canonical angle.
  const double theta4_seed = opt.seed_rad ? wrap_to_pi_stepwise((*opt.seed_rad)[3]) : 0.0;
  int n_all = 0;
  for (int i = 0; i < n_arms; ++i) {
    const ArmSolution& a = arms[i];
    const WristSolution wr = solve_wrist(R, a, opt.singular_sin5_tolerance, theta4_seed);
    IkSolution s;
    s.q_rad << a.theta1, a.theta2, a.theta3, wr.theta4, wr.theta5, wr.theta6;
    s.branch = a.branch;
    s.branch.wrist = Wrist::no_flip;
    s.flags = a.flags;
    JointTrigonometry t;
    t.c = {a.c1, a.c2, a.c3, wr.c4, wr.c5, wr.c6};
    t.s = {a.s1, a.s2, a.s3, wr.s4, wr.s5, wr.s6};
    t.c23 = a.c23;
    t.s23 = a.s23;
    if (wr.singular) {
      s.flags |= kIkWristSingular | kIkOneParameterFamily;
      result.singularities |= kSingularWrist;
      // The (1.59) partner belongs to the same continuum: one representative is enough.
      trig[n_all] = t;
      all[n_all++] = s;
      continue;
    }
    trig[n_all] = t;
    all[n_all++] = s;
    IkSolution f = s;  // (1.59): theta4 + pi, -theta5, theta6 + pi
    f.q_rad[3] = wr.theta4 + kPi;
    f.q_rad[4] = -wr.theta5;
    f.q_rad[5] = wr.theta6 + kPi;
    f.branch.wrist = Wrist::flip;
    JointTrigonometry tf = t;
    tf.c[3] = -t.c[3];
    tf.s[3] = -t.s[3];
    tf.s[4] = -t.s[4];
    tf.c[5] = -t.c[5];
    tf.s[5] = -t.s[5];
    trig[n_all] = tf;
    all[n_all++] = f;
  }
  return n_all;
}

// The angles of s to (-pi, pi], then aliased by 2 pi toward the seed or, with the joint limits
// applied, into them (false: no alias of some joint is within its limits).
bool to_canonical_angles(const KinematicParameters& p, const IkOptions& opt, IkSolution& s) {
  for (int jn = 0; jn < kDof; ++jn) s.q_rad[jn] = wrap_to_pi_stepwise(s.q_rad[jn]);
  if (opt.seed_rad && !opt.apply_joint_limits) {
    for (int jn = 0; jn < kDof; ++jn) {
      const double shifted = alias_nearest(s.q_rad[jn], (*opt.seed_rad)[jn]);
      if (shifted != s.q_rad[jn]) s.flags |= kIkAliased;
      s.q_rad[jn] = shifted;
    }
  }
  if (opt.apply_joint_limits) {
    for (int jn = 0; jn < kDof; ++jn) {
      const double x = s.q_rad[jn];
      const std::optional<double> chosen = alias_within_limits(
          x, p.lower_limit_rad[jn], p.upper_limit_rad[jn],
          opt.seed_rad ? std::optional<double>((*opt.seed_rad)[jn]) : std::nullopt);
      if (!chosen) return false;
      if (*chosen != x) s.flags |= kIkAliased;
      s.q_rad[jn] = *chosen;
    }
    s.flags |= kIkWithinLimits;
  }
  return true;
}

}  // namespace

bool IkResult::infinitely_many() const noexcept {
  for (int i = 0; i < count; ++i)
    if (solutions[i].flags & kIkOneParameterFamily) return true;
  return false;
}

void validate_seed(const JointVector& seed_rad) {
  for (int j = 0; j < kDof; ++j) {
    if (!std::isfinite(seed_rad[j]))
      throw std::invalid_argument("IK seed has a non-finite joint angle (joint " +
                                  std::to_string(j + 1) + ")");
    if (std::abs(seed_rad[j]) > kMaxSeedAngleRad)
      throw std::invalid_argument("IK seed joint " + std::to_string(j + 1) + " is " +
                                  round_trip(seed_rad[j]) + " rad; a seed must lie within +-" +
                                  round_trip(kMaxSeedAngleRad) + " rad");
  }
}

void validate_pose(const Pose& X, double tolerance) {
  const auto& m = X.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(m(r, c)))
        throw std::invalid_argument("pose entry (" + std::to_string(r + 1) + "," +
                                    std::to_string(c + 1) + ") is not a finite number");
  const Eigen::Matrix3d R = X.linear();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= tolerance)) {
    // 3 significant digits: std::to_string's %f printed 2e-8 against 1e-9 as "0.000000 exceeds
    // 0.000000".
    throw std::invalid_argument(
        "pose rotation is not orthonormal: max |R^T R - I| = " + significant(err, 3) +
        " exceeds the tolerance " + significant(tolerance, 3));
  }
  if (R.determinant() < 0)
    throw std::invalid_argument("pose rotation has determinant -1 (a reflection, not a rotation)");
}

IkResult inverse_kinematics(const KinematicParameters& p, const Pose& X_0E, const IkOptions& opt) {
  validate_pose(X_0E, opt.orthonormal_tolerance);
  if (opt.seed_rad) validate_seed(*opt.seed_rad);
  const double tol = opt.singular_length_tolerance_m;

  IkResult result;
  const Eigen::Matrix3d R = X_0E.linear();
  // (1.21): the wrist centre.
  const Eigen::Vector3d w = X_0E.translation() - p.tool_length_m * R.col(2);
  const double a2 = p.a2_m, a3 = p.a3_m, d4 = p.d4_m, d23 = p.shoulder_offset_m();

  // ---- theta1, (1.27)-(1.31) ----
  const double rho = std::sqrt(w.x() * w.x() + w.y() * w.y());
  std::array<double, 2> theta1{};
  std::array<Shoulder, 2> shoulder{};
  int n_theta1 = 0;
  std::uint32_t arm_flags = 0;
  if (rho <= tol && std::abs(d23) <= tol) {
    // Wrist centre on z0 with no shoulder offset: theta1 is free.
    theta1[0] = opt.seed_rad ? (*opt.seed_rad)[0] : 0.0;
    shoulder[0] = Shoulder::left;
    n_theta1 = 1;
    arm_flags |= kIkShoulderSingular | kIkOneParameterFamily;
    result.singularities |= kSingularShoulder;
  } else {
    // Distance of the wrist centre from the cylinder rho = |d2 + d3| about z0.
    const double gap = rho - std::abs(d23);
    if (gap < -tol) {
      result.status = IkStatus::unreachable_shoulder;
      return result;
    }
    const double phi = std::atan2(w.y(), w.x());
    if (gap <= tol) {
      // On the cylinder (within tol): the two roots of (1.31) merge. Taking the root as 0
      // moves the wrist centre by at most about `tol`, which bounds the residual.
      theta1[0] = phi - std::atan2(d23, 0.0);
      shoulder[0] = Shoulder::left;
      n_theta1 = 1;
      arm_flags |= kIkShoulderSingular;
      result.singularities |= kSingularShoulder;
    } else {
      const double root = std::sqrt(rho * rho - d23 * d23);
      theta1 = {phi - std::atan2(d23, root), phi - std::atan2(d23, -root)};
      shoulder = {Shoulder::left, Shoulder::right};
      n_theta1 = 2;
    }
  }

  // ---- theta3, (1.34)-(1.36) ----
  const double k = (w.squaredNorm() - a2 * a2 - a3 * a3 - d4 * d4 - d23 * d23) / (2 * a2);
  const double r_elbow = p.elbow_radius_m;
  // |k| <= sqrt(a3^2 + d4^2) is the elbow condition of (1.36); the gap is in metres.
  const double elbow_gap = r_elbow - std::abs(k);
  if (elbow_gap < -tol) {
    result.status = IkStatus::unreachable_elbow;
    result.singularities = 0;
    return result;
  }
  // Within tol of the boundary the two roots merge (arm stretched or folded); as for the
  // shoulder, the merge costs a residual of order tol.
  const bool elbow_singular = elbow_gap <= tol;
  const double root3 = elbow_singular ? 0.0 : std::sqrt(r_elbow * r_elbow - k * k);
  if (elbow_singular) result.singularities |= kSingularElbow;
  const double offset3 = p.elbow_offset_rad;
  // e = sign(d4 c3 - a3 s3) for the two roots.
  const std::array<double, 2> theta3 = {std::atan2(k, root3) - offset3,
                                        std::atan2(k, -root3) - offset3};
  const int n_theta3 = elbow_singular ? 1 : 2;

  // ---- arm solutions: theta2 by (1.41)-(1.43) ----
  std::array<ArmSolution, 4> arms{};
  int n_arms = 0;
  for (int i = 0; i < n_theta1; ++i) {
    const double c1 = std::cos(theta1[i]), s1 = std::sin(theta1[i]);
    const double u = c1 * w.x() + s1 * w.y();  // 1Px, the reach in the arm plane
    const double s_sign = u >= 0 ? 1.0 : -1.0;
    for (int j = 0; j < n_theta3; ++j) {
      const double c3 = std::cos(theta3[j]), s3 = std::sin(theta3[j]);
      const double den = u * u + w.z() * w.z();  // >= (r_elbow - a2)^2 > 0 when reachable
      const double s23 = (-(a3 + a2 * c3) * w.z() + u * (a2 * s3 + d4)) / den;
      const double c23 = (w.z() * (a2 * s3 + d4) + (a3 + a2 * c3) * u) / den;
      ArmSolution& a = arms[n_arms++];
      a.theta1 = theta1[i];
      a.theta3 = theta3[j];
      a.theta2 = std::atan2(s23, c23) - theta3[j];
      const double n23 = std::sqrt(s23 * s23 + c23 * c23);
      a.c1 = c1;
      a.s1 = s1;
      a.c23 = c23 / n23;
      a.s23 = s23 / n23;
      a.c3 = c3;
      a.s3 = s3;
      a.c2 = a.c23 * c3 + a.s23 * s3;  // theta2 = theta23 - theta3
      a.s2 = a.s23 * c3 - a.c23 * s3;
      a.branch.shoulder = shoulder[i];
      const double e_sign = (j == 0) ? 1.0 : -1.0;
      a.branch.elbow = (s_sign * e_sign < 0) ? Elbow::up : Elbow::down;
      a.flags = arm_flags | (elbow_singular ? kIkElbowSingular : 0u);
    }
  }

  // ---- wrist, (1.44)-(1.59) ----
  std::array<IkSolution, 8> all{};
  std::array<JointTrigonometry, 8> trig{};
  const int n_all = add_wrist_solutions(R, arms, n_arms, opt, all, trig, result);

  // ---- angles to a canonical range, aliases, limits, residuals ----
  for (int i = 0; i < n_all; ++i) {
    IkSolution s = all[i];
    if (!to_canonical_angles(p, opt, s)) {
      ++result.rejected_by_limits;
      continue;
    }
    // The residual is that of the q returned. A 2 pi alias leaves the cosines and sines
    // unchanged only up to the rounding of q + 2 pi k, so an aliased solution is evaluated
    // again from its own angles (the others reuse the solver's trigonometry).
    const Pose X =
        (s.flags & kIkAliased) ? forward_kinematics(p, s.q_rad) : forward_kinematics(p, trig[i]);
    s.position_error_m = (X.translation() - X_0E.translation()).norm();
    s.rotation_error_rad = rotation_angle_between(X_0E.linear(), X.linear());
    result.solutions[result.count++] = s;
  }

  if (opt.seed_rad) {
    const JointVector seed = *opt.seed_rad;
    std::stable_sort(result.solutions.begin(), result.solutions.begin() + result.count,
                     [&](const IkSolution& x, const IkSolution& y) {
                       return seed_distance(x.q_rad, seed, opt.seed_distance) <
                              seed_distance(y.q_rad, seed, opt.seed_distance);
                     });
  }

  if (result.count == 0 && result.rejected_by_limits > 0)
    result.status = IkStatus::outside_joint_limits;
  else
    result.status = result.singularities ? IkStatus::singular : IkStatus::regular;
  return result;
}

std::string to_string(const IkBranch& b) {
  std::string s = b.shoulder == Shoulder::left ? "left" : "right";
  s += b.elbow == Elbow::up ? "/up" : "/down";
  s += b.wrist == Wrist::no_flip ? "/no_flip" : "/flip";
  return s;
}

std::string to_string(IkStatus s) {
  switch (s) {
    case IkStatus::regular: return "regular";
    case IkStatus::singular: return "singular";
    case IkStatus::unreachable_shoulder: return "unreachable_shoulder";
    case IkStatus::unreachable_elbow: return "unreachable_elbow";
    case IkStatus::outside_joint_limits: return "outside_joint_limits";
  }
  return "unknown";
}

std::string singularities_to_string(std::uint32_t mask) {
  std::string s;
  for (const std::string& name : singularity_name_list(mask)) s += (s.empty() ? "" : "+") + name;
  return s;
}

std::array<const char*, 6> ik_flag_names() {
  return {"shoulder_singular",    "elbow_singular", "wrist_singular",
          "one_parameter_family", "aliased",        "within_limits"};
}

}  // namespace puma
