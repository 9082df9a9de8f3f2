#include "ik_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "parallel.hpp"
#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/rotation_error.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/model/angles.hpp"

namespace puma::ik_verify {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr std::int64_t kChunk = 4096;  // poses per work item of the analytic pass

// Offsets off a singular surface, log-spaced down to exact.
constexpr std::array<double, 9> kOffsets = {0.0, 1e-15, 1e-12, 1e-10, 1e-9, 1e-8, 1e-6, 1e-4, 1e-2};

constexpr std::array<double, kPoseSetCount> kWeights = {0.35, 0.10, 0.10, 0.10,
                                                        0.10, 0.10, 0.10, 0.05};

// Independent stream `stream` of pose `index`: a function of (seed, stream, index) only.
SplitMix64 stream_rng(std::uint64_t seed, std::uint64_t stream, std::int64_t index) noexcept {
  return SplitMix64{splitmix64_mix(splitmix64_mix(seed + kSplitMix64Increment * (stream + 1)) ^
                                   static_cast<std::uint64_t>(index))};
}

double signed_offset(SplitMix64& rng) noexcept {
  const double d = kOffsets[rng.next() % kOffsets.size()];
  return (rng.next() & 1) ? d : -d;
}

bool inside(const KinematicParameters& p, int j, double x) noexcept {
  return x >= p.lower_limit_rad[j] && x <= p.upper_limit_rad[j];
}

// theta2 with the shoulder factor d4 s23 + a2 c2 + a3 c23 = A c2 + B s2 zero for this theta3;
// the root inside the limits when one is.
double shoulder_singular_theta2(const KinematicParameters& p, double theta3,
                                SplitMix64& rng) noexcept {
  const double A = p.d4_m * std::sin(theta3) + p.a2_m + p.a3_m * std::cos(theta3);
  const double B = p.d4_m * std::cos(theta3) - p.a3_m * std::sin(theta3);
  const std::array<double, 2> roots = {std::atan2(-A, B), std::atan2(A, -B)};
  std::array<double, 4> in{};
  int n = 0;
  for (double r : roots)
    for (double alias : {r, r - kTwoPi, r + kTwoPi})
      if (inside(p, 1, alias)) in[n++] = alias;
  if (n == 0) return roots[rng.next() & 1];
  return in[rng.next() % n];
}

// theta3 with the elbow factor d4 c3 - a3 s3 zero: the root inside the limits (stretched)
// three times in four, the other (folded, outside the PUMA 560's limits) once.
double elbow_singular_theta3(const KinematicParameters& p, SplitMix64& rng) noexcept {
  const double stretched = std::atan2(p.d4_m, p.a3_m);
  return (rng.next() % 4 != 0) ? stretched : wrap_to_pi_floor(stretched + kPi);
}

double wrist_singular_theta5(SplitMix64& rng) noexcept { return (rng.next() % 4 != 0) ? 0.0 : kPi; }

double distance_point(const JointVector& a, const JointVector& b) noexcept {
  double d = 0;
  for (int i = 0; i < kDof; ++i) d = std::max(d, std::abs(wrap_to_pi_floor(a[i] - b[i])));
  return d;
}

bool is_family(const IkSolution& s) noexcept {
  return (s.flags & kIkOneParameterFamily) && (s.flags & kIkWristSingular);
}

// Distance of q from the solution s: joint-wise, or to the wrist family s represents.
double distance_to(const IkSolution& s, const JointVector& q) noexcept {
  if (!is_family(s)) return distance_point(s.q_rad, q);
  double d = 0;
  for (int i : {0, 1, 2, 4}) d = std::max(d, std::abs(wrap_to_pi_floor(s.q_rad[i] - q[i])));
  const double sign = std::cos(s.q_rad[4]) >= 0 ? 1.0 : -1.0;
  const double inv_s = s.q_rad[3] + sign * s.q_rad[5];
  const double inv_q = q[3] + sign * q[5];
  return std::max(d, std::abs(wrap_to_pi_floor(inv_s - inv_q)));
}

double min_distance(const IkResult& r, const JointVector& q) noexcept {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < r.count; ++i) best = std::min(best, distance_to(r.solutions[i], q));
  return best;
}

bool at_limit_edge(const KinematicParameters& p, const JointVector& q, double edge) noexcept {
  for (int j = 0; j < kDof; ++j)
    if (std::abs(q[j] - p.lower_limit_rad[j]) <= edge ||
        std::abs(q[j] - p.upper_limit_rad[j]) <= edge)
      return true;
  return false;
}

bool within_limits(const KinematicParameters& p, const JointVector& q) noexcept {
  for (int j = 0; j < kDof; ++j)
    if (!inside(p, j, q[j])) return false;
  return true;
}

// True when every joint of q has a 2 pi alias inside its limits, up to the filter's
// documented tolerance (kJointLimitToleranceRad: an angle on a limit may come back from the
// closed form a few ulps outside; the filter keeps it and puts it on the limit).
bool has_alias_within_limits(const KinematicParameters& p, const JointVector& q) noexcept {
  for (int j = 0; j < kDof; ++j) {
    bool ok = false;
    for (int k = -2; k <= 2 && !ok; ++k) {
      const double x = q[j] + k * kTwoPi;
      ok = x >= p.lower_limit_rad[j] - kJointLimitToleranceRad &&
           x <= p.upper_limit_rad[j] + kJointLimitToleranceRad;
    }
    if (!ok) return false;
  }
  return true;
}

}  // namespace

void validate_settings(const SweepSettings& s, int threads) {
  if (s.samples < 1) throw std::invalid_argument("samples must be at least 1");
  if (s.numeric_samples < 0) throw std::invalid_argument("numeric samples must not be negative");
  // Each numeric sample is K Levenberg-Marquardt solves of 35-70 us: 1e7 is about ten minutes
  // (1e6 x 1e5, each bounded alone, was 80 days).
  if (static_cast<double>(s.numeric_samples) * s.numeric.starts > 1e7)
    throw std::invalid_argument(
        "--numeric-samples M and --numeric-starts K: M K must be at most 1e7 solves");
  if (threads < 1) throw std::invalid_argument("threads must be at least 1");
  if (!std::isfinite(s.tool_length_m))
    throw std::invalid_argument("the tool length must be finite");
  if (!(s.residual_tolerance > 0) || !(s.match_tolerance_rad > 0) ||
      !(s.near_singular_threshold >= 0) || !(s.limit_edge_rad >= 0))
    throw std::invalid_argument("tolerances must be positive");
  if (s.worst_cases < 0 || s.problem_cases < 0)
    throw std::invalid_argument("case counts must not be negative");
}

namespace {

bool worse(const PoseRecord& a, const PoseRecord& b) noexcept {
  if (a.worst_residual() != b.worst_residual()) return a.worst_residual() > b.worst_residual();
  return a.pose.index < b.pose.index;
}

void keep_worst(std::vector<PoseRecord>& v, std::size_t k) {
  std::sort(v.begin(), v.end(), worse);
  if (v.size() > k) v.resize(k);
}

// Larger value wins, ties go to the lower index: independent of the merge order.
void update_worst(double value, std::int64_t index, double& worst,
                  std::int64_t& worst_index) noexcept {
  if (worst_index < 0 || value > worst || (value == worst && index < worst_index)) {
    worst = value;
    worst_index = index;
  }
}

// A count of a pose record and the problem bit it raises.
struct ProblemCount {
  int& count;
  Problem flag;
};

// One more wrong or missing solution: counted and flagged as `near_singular_case` when it lies
// near a singularity (where the closed form may merge solutions), else as `generic_case`.
void count_problem(PoseRecord& r, bool near_singular, ProblemCount generic_case,
                   ProblemCount near_singular_case) {
  ProblemCount& c = near_singular ? near_singular_case : generic_case;
  ++c.count;
  r.problems |= c.flag;
}

}  // namespace

const char* to_string(PoseSet s) {
  switch (s) {
    case PoseSet::random: return "random";
    case PoseSet::wrist_singular: return "wrist_singular";
    case PoseSet::elbow_singular: return "elbow_singular";
    case PoseSet::shoulder_singular: return "shoulder_singular";
    case PoseSet::multi_singular: return "multi_singular";
    case PoseSet::joint_limit_edge: return "joint_limit_edge";
    case PoseSet::round_angles: return "round_angles";
    case PoseSet::unreachable: return "unreachable";
  }
  return "unknown";
}

const char* describe(PoseSet s) {
  switch (s) {
    case PoseSet::random: return "q uniform inside the joint limits";
    case PoseSet::wrist_singular:
      return "random q with theta5 = 0 (3/4) or pi (1/4, outside the limits) plus an offset delta";
    case PoseSet::elbow_singular:
      return "random q with theta3 at a root of d4 c3 - a3 s3 (stretched 3/4, folded 1/4) plus "
             "delta";
    case PoseSet::shoulder_singular:
      return "random q with theta2 solving d4 s23 + a2 c2 + a3 c23 = 0 (wrist centre on the "
             "shoulder cylinder) plus delta";
    case PoseSet::multi_singular:
      return "elbow and shoulder singular at once (each plus its own delta), wrist singular too "
             "half the time";
    case PoseSet::joint_limit_edge:
      return "random q with each joint at its lower or upper limit with probability 1/2 (at least "
             "one)";
    case PoseSet::round_angles: return "every joint a multiple of pi/2 inside its limits";
    case PoseSet::unreachable:
      return "the arm stretched (target moved outward), folded (inward) or the wrist centre on the "
             "shoulder cylinder "
             "(moved toward z0), by delta > 0 metres: no solution";
  }
  return "";
}

double set_weight(PoseSet s) { return kWeights[static_cast<int>(s)]; }

const char* to_string(Category c) {
  switch (c) {
    case Category::zero: return "0";
    case Category::two: return "2";
    case Category::four: return "4";
    case Category::eight: return "8";
    case Category::infinite: return "infinite";
    case Category::other: return "other";
  }
  return "other";
}

Category category_of(int count, bool infinitely_many) noexcept {
  if (infinitely_many) return Category::infinite;
  switch (count) {
    case 0: return Category::zero;
    case 2: return Category::two;
    case 4: return Category::four;
    case 8: return Category::eight;
    default: return Category::other;
  }
}

SweepModel make_sweep_model(const Model& model, double tool_length_m) {
  return SweepModel{kinematic_parameters(model, 0.0), kinematic_parameters(model, tool_length_m)};
}

PoseCase generate_pose(const SweepModel& m, const SweepSettings& s, std::int64_t index) {
  SplitMix64 rng = stream_rng(s.seed, 0, index);
  PoseCase c;
  c.index = index;
  const double u = rng.uniform();
  double cumulative = 0;
  int set = kPoseSetCount - 1;
  for (int k = 0; k < kPoseSetCount; ++k) {
    cumulative += kWeights[k];
    if (u < cumulative) {
      set = k;
      break;
    }
  }
  c.set = static_cast<PoseSet>(set);
  c.with_tool = rng.next() & 1;
  const KinematicParameters& p = m.params(c.with_tool);
  JointVector& q = c.q_rad;
  for (int j = 0; j < kDof; ++j)
    q[j] = std::min(rng.uniform(p.lower_limit_rad[j], p.upper_limit_rad[j]), p.upper_limit_rad[j]);

  switch (c.set) {
    case PoseSet::random: break;
    case PoseSet::wrist_singular:
      c.offset = signed_offset(rng);
      q[4] = wrist_singular_theta5(rng) + c.offset;
      break;
    case PoseSet::elbow_singular:
      c.offset = signed_offset(rng);
      q[2] = elbow_singular_theta3(p, rng) + c.offset;
      break;
    case PoseSet::shoulder_singular:
      c.offset = signed_offset(rng);
      q[1] = shoulder_singular_theta2(p, q[2], rng) + c.offset;
      break;
    case PoseSet::multi_singular: {
      c.offset = signed_offset(rng);
      q[2] = elbow_singular_theta3(p, rng) + c.offset;
      q[1] = shoulder_singular_theta2(p, q[2], rng) + signed_offset(rng);
      if (rng.next() & 1) q[4] = wrist_singular_theta5(rng) + signed_offset(rng);
      break;
    }
    case PoseSet::joint_limit_edge: {
      int n = 0;
      for (int j = 0; j < kDof; ++j)
        if (rng.next() & 1) {
          q[j] = (rng.next() & 1) ? p.upper_limit_rad[j] : p.lower_limit_rad[j];
          ++n;
        }
      if (n == 0) {
        const int j = static_cast<int>(rng.next() % kDof);
        q[j] = (rng.next() & 1) ? p.upper_limit_rad[j] : p.lower_limit_rad[j];
      }
      break;
    }
    case PoseSet::round_angles:
      for (int j = 0; j < kDof; ++j) {
        const int lo = static_cast<int>(std::ceil(p.lower_limit_rad[j] / (kPi / 2)));
        const int hi = static_cast<int>(std::floor(p.upper_limit_rad[j] / (kPi / 2)));
        const int k = lo + static_cast<int>(rng.next() % static_cast<std::uint64_t>(hi - lo + 1));
        q[j] = k * (kPi / 2);
      }
      break;
    case PoseSet::unreachable: break;  // below, once the boundary pose is known
  }
  c.X_0E = forward_kinematics_dh(p, q);
  if (c.set == PoseSet::unreachable) {
    // A boundary of the reachable set, then the wrist centre (and with it the target, the
    // orientation kept) moved across it by delta > 0.
    c.reachable = false;
    double delta = 0;
    while (delta == 0) delta = kOffsets[rng.next() % kOffsets.size()];
    c.offset = delta;
    Eigen::Vector3d shift;
    switch (rng.next() % 3) {
      case 0:  // stretched: |w| at its maximum, pushed outward
        q[2] = std::atan2(p.d4_m, p.a3_m);
        c.X_0E = forward_kinematics_dh(p, q);
        shift =
            delta * (c.X_0E.translation() - p.tool_length_m * c.X_0E.linear().col(2)).normalized();
        break;
      case 1:  // folded: |w| at its minimum, pulled inward
        q[2] = wrap_to_pi_floor(std::atan2(p.d4_m, p.a3_m) + kPi);
        c.X_0E = forward_kinematics_dh(p, q);
        shift =
            -delta * (c.X_0E.translation() - p.tool_length_m * c.X_0E.linear().col(2)).normalized();
        break;
      default: {  // on the shoulder cylinder rho = |d2 + d3|, moved toward the axis z0
        q[1] = shoulder_singular_theta2(p, q[2], rng);
        c.X_0E = forward_kinematics_dh(p, q);
        const Eigen::Vector3d ws = c.X_0E.translation() - p.tool_length_m * c.X_0E.linear().col(2);
        shift = -delta * Eigen::Vector3d(ws.x(), ws.y(), 0).normalized();
        break;
      }
    }
    c.X_0E.translation() += shift;
  }
  return c;
}

double singular_proximity(const KinematicParameters& p, const JointVector& q) noexcept {
  const SingularFactors f = singular_factors(p, q);
  return std::min({std::abs(f.wrist), std::abs(f.elbow_m) / p.elbow_radius_m,
                   std::abs(f.shoulder_m) / (p.a2_m + p.elbow_radius_m)});
}

bool same_solution(const JointVector& a, const JointVector& b, double tol) noexcept {
  return distance_point(a, b) <= tol;
}

bool matches(const IkSolution& analytic, const JointVector& q, double tol) noexcept {
  return distance_to(analytic, q) <= tol;
}

std::string problems_to_string(std::uint32_t mask) {
  static const std::array<const char*, 19> names = {"wrong_solution",
                                                    "wrong_solution_near_singular",
                                                    "duplicate_solution",
                                                    "impossible_count",
                                                    "not_recovered",
                                                    "not_recovered_near_singular",
                                                    "not_recovered_within_limits",
                                                    "not_recovered_at_limit_edge",
                                                    "limit_filter_mismatch",
                                                    "missing_solution",
                                                    "missing_solution_near_singular",
                                                    "missing_within_limits",
                                                    "missing_within_limits_at_edge",
                                                    "missing_within_limits_near_singular",
                                                    "category_mismatch",
                                                    "category_mismatch_near_singular",
                                                    "not_found_numerically",
                                                    "reported_residual_mismatch",
                                                    "not_recovered_within_limits_near_singular"};
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (mask & (1u << i)) {
      if (!s.empty()) s += "+";
      s += names[i];
    }
  return s;
}

AnalyticSolutions solve_analytic(const KinematicParameters& p, const Pose& X) {
  AnalyticSolutions a;
  a.unlimited = inverse_kinematics(p, X);
  IkOptions limited;
  limited.apply_joint_limits = true;
  a.limited = inverse_kinematics(p, X, limited);
  return a;
}

NumericSolutions solve_numeric(const KinematicParameters& p, const SweepSettings& s,
                               const PoseCase& pose) {
  NumericIkOptions o = s.numeric;
  NumericSolutions n;
  o.within_joint_limits = false;
  o.seed = stream_rng(s.seed, 1, pose.index).next();
  n.unlimited = numeric_inverse_kinematics(p, pose.X_0E, o);
  o.within_joint_limits = true;
  o.seed = stream_rng(s.seed, 2, pose.index).next();
  n.limited = numeric_inverse_kinematics(p, pose.X_0E, o);
  // Every solution of the box is one of the torus: the two searches' starts pool their
  // coverage of the torus.
  for (const NumericIkSolution& b : n.limited.solutions) {
    NumericIkSolution w = b;
    for (int j = 0; j < kDof; ++j) w.q_rad[j] = wrap_to_pi_floor(w.q_rad[j]);
    const bool known =
        std::any_of(n.unlimited.solutions.begin(), n.unlimited.solutions.end(),
                    [&](const NumericIkSolution& u) {
                      return distance_point(u.q_rad, w.q_rad) <= o.cluster_tolerance_rad;
                    });
    if (!known) n.unlimited.solutions.push_back(w);
  }
  std::sort(n.unlimited.solutions.begin(), n.unlimited.solutions.end(),
            [](const NumericIkSolution& a, const NumericIkSolution& b) {
              return std::lexicographical_compare(a.q_rad.begin(), a.q_rad.end(), b.q_rad.begin(),
                                                  b.q_rad.end());
            });
  return n;
}

PoseRecord classify_pose(const KinematicParameters& p, const SweepSettings& s, const PoseCase& pose,
                         const AnalyticSolutions& analytic, const NumericSolutions* numeric) {
  const double tol = s.match_tolerance_rad;
  const double thr = s.near_singular_threshold;
  const IkResult& a = analytic.unlimited;
  const IkResult& lim = analytic.limited;
  const JointVector& q = pose.q_rad;

  PoseRecord r;
  r.pose = pose;
  r.status = a.status;
  r.singularities = a.singularities;
  r.count = a.count;
  r.category = category_of(a.count, a.infinitely_many());
  if (r.category == Category::other) r.problems |= kImpossibleCount;
  r.proximity = singular_proximity(p, q);
  r.pose_proximity = r.proximity;

  // Each analytic solution against the target, by the DH product.
  for (int i = 0; i < a.count; ++i) {
    const IkSolution& sol = a.solutions[i];
    const double prox = singular_proximity(p, sol.q_rad);
    r.pose_proximity = std::min(r.pose_proximity, prox);
    const Pose X = forward_kinematics_dh(p, sol.q_rad);
    const double dp = (X.translation() - pose.X_0E.translation()).norm();
    const double dr = rotation_angle_between(pose.X_0E.linear(), X.linear());
    r.worst_position_m = std::max(r.worst_position_m, dp);
    r.worst_rotation_rad = std::max(r.worst_rotation_rad, dr);
    const double residual = std::max(dp, dr);
    if (residual > s.residual_tolerance)
      count_problem(r, prox < thr, {r.wrong, kWrongSolution},
                    {r.wrong_near_singular, kWrongSolutionNearSingular});
    if (std::abs(sol.residual() - residual) > s.residual_tolerance)
      r.problems |= kReportedResidualMismatch;
    for (int k = i + 1; k < a.count; ++k)
      if (!is_family(sol) && !is_family(a.solutions[k]) &&
          same_solution(sol.q_rad, a.solutions[k].q_rad, tol) && prox >= thr)
        r.problems |= kDuplicateSolution;
  }

  // The generating configuration (a target moved out of reach has none).
  r.recovery_distance_rad = min_distance(a, q);
  const bool recovered = !pose.reachable || r.recovery_distance_rad <= tol;
  if (!recovered) r.problems |= (r.proximity < thr) ? kNotRecoveredNearSingular : kNotRecovered;

  // The joint-limit filter: exactly the solutions with an alias inside the limits, each
  // inside them.
  r.limited_count = lim.count;
  r.limited_infinite = lim.infinitely_many();
  r.q_within_limits = within_limits(p, q);
  int expected = 0;
  for (int i = 0; i < a.count; ++i) {
    if (!has_alias_within_limits(p, a.solutions[i].q_rad)) continue;
    ++expected;
    bool found = false;
    for (int k = 0; k < lim.count && !found; ++k)
      found = same_solution(a.solutions[i].q_rad, lim.solutions[k].q_rad, 1e-12);
    if (!found) r.problems |= kLimitFilterMismatch;
  }
  if (expected != lim.count) r.problems |= kLimitFilterMismatch;
  for (int k = 0; k < lim.count; ++k)
    if (!within_limits(p, lim.solutions[k].q_rad)) r.problems |= kLimitFilterMismatch;
  // Near a singularity the merged solution may sit just across a limit the generating q is
  // just inside of: that is reported apart.
  if (pose.reachable && r.q_within_limits && recovered && !(min_distance(lim, q) <= tol))
    r.problems |= at_limit_edge(p, q, s.limit_edge_rad) ? kNotRecoveredAtLimitEdge
                  : r.proximity < thr                   ? kNotRecoveredWithinLimitsNearSingular
                                                        : kNotRecoveredWithinLimits;

  if (numeric) {
    r.numeric_checked = true;
    const NumericIkResult& nu = numeric->unlimited;
    const NumericIkResult& nl = numeric->limited;
    r.numeric_count = static_cast<int>(nu.solutions.size());
    r.numeric_limited_count = static_cast<int>(nl.solutions.size());
    r.numeric_category = category_of(r.numeric_count, nu.infinitely_many());
    for (const NumericIkSolution& n : nu.solutions) {
      const double prox = singular_proximity(p, n.q_rad);
      r.pose_proximity = std::min(r.pose_proximity, prox);
      if (min_distance(a, n.q_rad) <= tol) continue;
      count_problem(r, prox < thr, {r.missing, kMissingSolution},
                    {r.missing_near_singular, kMissingSolutionNearSingular});
    }
    for (int i = 0; i < a.count; ++i) {
      const bool found = std::any_of(
          nu.solutions.begin(), nu.solutions.end(),
          [&](const NumericIkSolution& n) { return matches(a.solutions[i], n.q_rad, tol); });
      if (!found) ++r.not_found;
    }
    if (r.not_found > 0) r.problems |= kNotFoundNumerically;
    for (const NumericIkSolution& n : nl.solutions) {
      if (min_distance(lim, n.q_rad) <= tol) continue;
      if (at_limit_edge(p, n.q_rad, s.limit_edge_rad)) {
        ++r.missing_within_limits_at_edge;
        r.problems |= kMissingWithinLimitsAtEdge;
      } else if (singular_proximity(p, n.q_rad) < thr) {
        ++r.missing_within_limits_near_singular;
        r.problems |= kMissingWithinLimitsNearSingular;
      } else {
        ++r.missing_within_limits;
        r.problems |= kMissingWithinLimits;
      }
    }
    // A disagreement on the count that the numeric search's own misses explain (it found
    // fewer, all of them analytic) is a coverage failure of the oracle, reported as such.
    if (r.category != r.numeric_category) {
      const bool numeric_short = r.not_found > 0 && r.missing == 0 && r.missing_near_singular == 0;
      if (!numeric_short)
        r.problems |= (r.pose_proximity < thr) ? kCategoryMismatchNearSingular : kCategoryMismatch;
    }
  }
  return r;
}

void add_analytic(Counts& c, const PoseRecord& r, double near_singular_threshold) {
  ++c.poses;
  c.solutions += r.count;
  c.limited_solutions += r.limited_count;
  ++c.category[static_cast<int>(r.category)];
  ++c.status[static_cast<int>(r.status)];
  ++c.limited_count[r.limited_infinite ? 9 : std::min(r.limited_count, 8)];
  c.with_tool += r.pose.with_tool;
  c.q_within_limits += r.q_within_limits;
  c.wrong += r.wrong;
  c.wrong_near_singular += r.wrong_near_singular;
  c.poses_with_wrong += (r.wrong + r.wrong_near_singular) > 0;
  c.duplicate += (r.problems & kDuplicateSolution) != 0;
  c.impossible_count += (r.problems & kImpossibleCount) != 0;
  c.reported_residual_mismatch += (r.problems & kReportedResidualMismatch) != 0;
  c.not_recovered += (r.problems & kNotRecovered) != 0;
  c.not_recovered_near_singular += (r.problems & kNotRecoveredNearSingular) != 0;
  c.not_recovered_within_limits += (r.problems & kNotRecoveredWithinLimits) != 0;
  c.not_recovered_at_limit_edge += (r.problems & kNotRecoveredAtLimitEdge) != 0;
  c.not_recovered_within_limits_near_singular +=
      (r.problems & kNotRecoveredWithinLimitsNearSingular) != 0;
  c.limit_filter_mismatch += (r.problems & kLimitFilterMismatch) != 0;
  const std::int64_t i = r.pose.index;
  update_worst(r.worst_residual(), i, c.worst_residual, c.worst_index);
  c.worst_position_m = std::max(c.worst_position_m, r.worst_position_m);
  c.worst_rotation_rad = std::max(c.worst_rotation_rad, r.worst_rotation_rad);
  if (r.pose_proximity >= near_singular_threshold) {
    update_worst(r.worst_residual(), i, c.worst_residual_generic, c.worst_generic_index);
    if (r.recovery_distance_rad <= std::numeric_limits<double>::max())
      c.worst_recovery_distance_generic_rad =
          std::max(c.worst_recovery_distance_generic_rad, r.recovery_distance_rad);
  }
}

void add_numeric(Counts& c, const PoseRecord& r) {
  if (!r.numeric_checked) return;
  ++c.numeric_poses;
  c.numeric_solutions += r.numeric_count;
  c.numeric_limited_solutions += r.numeric_limited_count;
  ++c.agreement[static_cast<int>(r.category)][static_cast<int>(r.numeric_category)];
  c.category_mismatch += (r.problems & kCategoryMismatch) != 0;
  c.category_mismatch_near_singular += (r.problems & kCategoryMismatchNearSingular) != 0;
  c.missing += r.missing;
  c.missing_near_singular += r.missing_near_singular;
  c.poses_with_missing += r.missing > 0;
  c.missing_within_limits += r.missing_within_limits;
  c.missing_within_limits_at_edge += r.missing_within_limits_at_edge;
  c.missing_within_limits_near_singular += r.missing_within_limits_near_singular;
  c.poses_with_missing_within_limits += r.missing_within_limits > 0;
  c.not_found += r.not_found;
  c.poses_with_not_found += r.not_found > 0;
}

void merge(Counts& to, const Counts& f) {
  to.poses += f.poses;
  to.solutions += f.solutions;
  to.limited_solutions += f.limited_solutions;
  for (int k = 0; k < kCategoryCount; ++k) to.category[k] += f.category[k];
  for (std::size_t k = 0; k < to.status.size(); ++k) to.status[k] += f.status[k];
  for (std::size_t k = 0; k < to.limited_count.size(); ++k)
    to.limited_count[k] += f.limited_count[k];
  to.with_tool += f.with_tool;
  to.q_within_limits += f.q_within_limits;
  to.wrong += f.wrong;
  to.wrong_near_singular += f.wrong_near_singular;
  to.poses_with_wrong += f.poses_with_wrong;
  to.duplicate += f.duplicate;
  to.impossible_count += f.impossible_count;
  to.reported_residual_mismatch += f.reported_residual_mismatch;
  to.not_recovered += f.not_recovered;
  to.not_recovered_near_singular += f.not_recovered_near_singular;
  to.not_recovered_within_limits += f.not_recovered_within_limits;
  to.not_recovered_at_limit_edge += f.not_recovered_at_limit_edge;
  to.not_recovered_within_limits_near_singular += f.not_recovered_within_limits_near_singular;
  to.limit_filter_mismatch += f.limit_filter_mismatch;
  if (f.worst_index >= 0)
    update_worst(f.worst_residual, f.worst_index, to.worst_residual, to.worst_index);
  to.worst_position_m = std::max(to.worst_position_m, f.worst_position_m);
  to.worst_rotation_rad = std::max(to.worst_rotation_rad, f.worst_rotation_rad);
  if (f.worst_generic_index >= 0)
    update_worst(f.worst_residual_generic, f.worst_generic_index, to.worst_residual_generic,
                 to.worst_generic_index);
  to.worst_recovery_distance_generic_rad =
      std::max(to.worst_recovery_distance_generic_rad, f.worst_recovery_distance_generic_rad);
  to.numeric_poses += f.numeric_poses;
  to.numeric_solutions += f.numeric_solutions;
  to.numeric_limited_solutions += f.numeric_limited_solutions;
  for (int a = 0; a < kCategoryCount; ++a)
    for (int b = 0; b < kCategoryCount; ++b) to.agreement[a][b] += f.agreement[a][b];
  to.category_mismatch += f.category_mismatch;
  to.category_mismatch_near_singular += f.category_mismatch_near_singular;
  to.missing += f.missing;
  to.missing_near_singular += f.missing_near_singular;
  to.poses_with_missing += f.poses_with_missing;
  to.missing_within_limits += f.missing_within_limits;
  to.missing_within_limits_at_edge += f.missing_within_limits_at_edge;
  to.missing_within_limits_near_singular += f.missing_within_limits_near_singular;
  to.poses_with_missing_within_limits += f.poses_with_missing_within_limits;
  to.not_found += f.not_found;
  to.poses_with_not_found += f.poses_with_not_found;
}

std::vector<std::int64_t> numeric_subsample(std::int64_t samples, std::int64_t numeric_samples) {
  const std::int64_t m = std::min(samples, numeric_samples);
  std::vector<std::int64_t> idx(static_cast<std::size_t>(std::max<std::int64_t>(m, 0)));
  for (std::int64_t k = 0; k < m; ++k)
    idx[k] = static_cast<std::int64_t>((static_cast<long double>(k) * samples) / m);
  return idx;
}

namespace {

struct ChunkOut {
  Counts all;
  std::array<Counts, kPoseSetCount> by_set{};
  std::vector<PoseRecord> worst, defects, findings;
};

bool is_defect(const PoseRecord& r) noexcept { return (r.problems & kGenericDefects) != 0; }

// Keeps a record in its group while the group is shorter than `cap`.
void keep_problem(std::vector<PoseRecord>& defects, std::vector<PoseRecord>& findings,
                  const PoseRecord& r, std::size_t cap) {
  if (!r.problems) return;
  std::vector<PoseRecord>& v = is_defect(r) ? defects : findings;
  if (v.size() < cap) v.push_back(r);
}

// work(i) for i in [0, n) on `threads` threads, one index at a time (a chunk of poses or a
// numeric solve each): analysis::parallel_for; the exception of the smallest index is rethrown
// once every thread has joined.
void parallel_for(std::int64_t n, int threads, const std::function<void(std::int64_t)>& work) {
  analysis::parallel_for(
      static_cast<std::size_t>(std::max<std::int64_t>(n, 0)), threads,
      [&](std::size_t i) { work(static_cast<std::int64_t>(i)); }, 1);
}

}  // namespace

SweepResult run_sweep(const Model& model, const SweepSettings& s, int threads,
                      const ProgressFn& progress) {
  validate_settings(s, threads);
  const SweepModel m = make_sweep_model(model, s.tool_length_m);
  const double thr = s.near_singular_threshold;
  SweepResult result;
  result.settings = s;
  result.model_origin = model.origin;

  std::mutex progress_mutex;
  std::int64_t done = 0;
  auto report = [&](const char* phase, std::int64_t n, std::int64_t total) {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    done += n;
    progress(phase, done, total);
  };

  // ---- analytic pass: every pose ----
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t n_chunks = (s.samples + kChunk - 1) / kChunk;
  std::vector<ChunkOut> chunks(static_cast<std::size_t>(n_chunks));
  const std::size_t worst_k = static_cast<std::size_t>(s.worst_cases);
  const std::size_t problem_k = static_cast<std::size_t>(s.problem_cases);
  parallel_for(n_chunks, threads, [&](std::int64_t c) {
    ChunkOut& out = chunks[c];
    const std::int64_t begin = c * kChunk, end = std::min(s.samples, begin + kChunk);
    for (std::int64_t i = begin; i < end; ++i) {
      const PoseCase pose = generate_pose(m, s, i);
      const KinematicParameters& p = m.params(pose.with_tool);
      const PoseRecord r = classify_pose(p, s, pose, solve_analytic(p, pose.X_0E), nullptr);
      add_analytic(out.all, r, thr);
      add_analytic(out.by_set[static_cast<int>(pose.set)], r, thr);
      keep_problem(out.defects, out.findings, r, problem_k);
      if (worst_k > 0) {
        out.worst.push_back(r);
        if (out.worst.size() >= 4 * worst_k + 64) keep_worst(out.worst, worst_k);
      }
    }
    keep_worst(out.worst, worst_k);
    report("analytic", end - begin, s.samples);
  });
  const auto t1 = std::chrono::steady_clock::now();

  std::vector<PoseRecord> problems;  // by index
  for (const ChunkOut& c : chunks) {
    merge(result.all, c.all);
    for (int k = 0; k < kPoseSetCount; ++k) merge(result.by_set[k], c.by_set[k]);
    result.worst.insert(result.worst.end(), c.worst.begin(), c.worst.end());
    problems.insert(problems.end(), c.defects.begin(), c.defects.end());
    problems.insert(problems.end(), c.findings.begin(), c.findings.end());
  }
  std::sort(problems.begin(), problems.end(),
            [](const PoseRecord& x, const PoseRecord& y) { return x.pose.index < y.pose.index; });
  keep_worst(result.worst, worst_k);
  chunks.clear();

  // ---- numeric pass: the subsample ----
  done = 0;
  const std::vector<std::int64_t> idx = numeric_subsample(s.samples, s.numeric_samples);
  std::vector<PoseRecord> numeric(idx.size());
  parallel_for(static_cast<std::int64_t>(idx.size()), threads, [&](std::int64_t k) {
    const PoseCase pose = generate_pose(m, s, idx[k]);
    const KinematicParameters& p = m.params(pose.with_tool);
    const NumericSolutions n = solve_numeric(p, s, pose);
    numeric[k] = classify_pose(p, s, pose, solve_analytic(p, pose.X_0E), &n);
    report("numeric", 1, static_cast<std::int64_t>(idx.size()));
  });
  const auto t2 = std::chrono::steady_clock::now();
  for (const PoseRecord& r : numeric) {
    add_numeric(result.all, r);
    add_numeric(result.by_set[static_cast<int>(r.pose.set)], r);
  }

  // Problems: the numeric records (which also carry the analytic findings) replace the
  // analytic-only ones of the same pose; then by index, the first problem_cases.
  std::vector<PoseRecord> merged;
  std::size_t a = 0;
  auto next_numeric = numeric.begin();
  auto skip_clean = [&]() {
    while (next_numeric != numeric.end() && next_numeric->problems == 0) ++next_numeric;
  };
  skip_clean();
  while (a < problems.size() || next_numeric != numeric.end()) {
    if (next_numeric == numeric.end() ||
        (a < problems.size() && problems[a].pose.index < next_numeric->pose.index)) {
      merged.push_back(problems[a++]);
    } else {
      if (a < problems.size() && problems[a].pose.index == next_numeric->pose.index) ++a;
      merged.push_back(*next_numeric++);
      skip_clean();
    }
  }
  // An analytic-only problem record whose pose the numeric pass found clean cannot exist
  // (the numeric record repeats the analytic checks), so `merged` is complete.
  std::vector<PoseRecord> defects, findings;
  for (const PoseRecord& r : merged) keep_problem(defects, findings, r, problem_k);
  result.problems = std::move(defects);
  result.problems.insert(result.problems.end(), findings.begin(), findings.end());
  result.analytic_seconds = std::chrono::duration<double>(t1 - t0).count();
  result.numeric_seconds = std::chrono::duration<double>(t2 - t1).count();
  return result;
}

}  // namespace puma::ik_verify
