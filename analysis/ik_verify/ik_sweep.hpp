// The ik_verify sweep: pose generators (random configurations inside the joint limits and
// adversarial sets at the singular surfaces, the joint-limit edges and round angles, with
// and without a tool), the per-pose classification of the analytic inverse kinematics
// (lib/puma560/kinematics/inverse_kinematics.hpp) against the generating configuration, an
// independent forward kinematics and, on a subsample, the numeric multi-start solver
// (lib/puma560/kinematics/numeric_inverse_kinematics.hpp), and the aggregation into counts and
// rates. Everything is a function of (settings, pose index), so the result does not depend on
// the number of threads.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/numeric_inverse_kinematics.hpp"
#include "puma560/model/model.hpp"

namespace puma::ik_verify {

enum class PoseSet : std::uint8_t {
  random,             // uniform inside the joint limits
  wrist_singular,     // theta5 = delta or pi + delta: s5 -> 0
  elbow_singular,     // theta3 at a root of d4 c3 - a3 s3 (arm stretched or folded), + delta
  shoulder_singular,  // theta2 solving d4 s23 + a2 c2 + a3 c23 = 0 (wrist centre on the
                      // shoulder cylinder), + delta
  multi_singular,     // elbow and shoulder at once, and half the time the wrist too
  joint_limit_edge,   // some joints exactly at a lower or upper limit
  round_angles,       // every joint a multiple of pi/2 inside the limits
  unreachable,        // a boundary pose (arm stretched or folded, or wrist centre on the
                      // shoulder cylinder) with the target moved out of reach by delta metres
};
inline constexpr int kPoseSetCount = 8;
const char* to_string(PoseSet s);
const char* describe(PoseSet s);
// Fraction of the poses drawn from each set.
double set_weight(PoseSet s);

// How many solutions a pose has: 0, 2, 4, 8, infinitely many, or a count the PUMA 560
// cannot have (a defect).
enum class Category : std::uint8_t { zero, two, four, eight, infinite, other };
inline constexpr int kCategoryCount = 6;
const char* to_string(Category c);
Category category_of(int count, bool infinitely_many) noexcept;

struct SweepSettings {
  std::int64_t samples = 1000000;
  std::uint64_t seed = 1;
  std::int64_t numeric_samples = 2000;  // poses also solved by the numeric solver
  double tool_length_m = 0.1;           // half the poses use this l6, half l6 = 0
  // An analytic solution is wrong when its pose, by the DH product, is further than this
  // from the target (position in m, rotation angle in rad).
  double residual_tolerance = 1e-9;
  // Two configurations are the same solution when no joint differs by more than this
  // (rad, modulo 2 pi). Loose on purpose: the analytic solver merges the two roots of a
  // branch within its singular tolerance (up to about 2e-5 rad apart at the elbow), and a
  // wrong solution is caught by its residual anyway.
  double match_tolerance_rad = 1e-4;
  // A configuration is near-singular when min(|s5|, |d4 c3 - a3 s3| / sqrt(a3^2 + d4^2),
  // |1Px| / (a2 + sqrt(a3^2 + d4^2))) is below this; findings there are reported apart.
  double near_singular_threshold = 1e-4;
  // A joint within this of a limit is at the limit edge (rad).
  double limit_edge_rad = 1e-9;
  NumericIkOptions numeric;  // seed and domain are set per pose
  int worst_cases = 25;      // poses with the largest residual kept for the CSV
  int problem_cases = 500;   // poses with a finding kept for the CSV (the first by index)
};

// One generated pose: the generating configuration and the target X_0E = FK(q).
struct PoseCase {
  std::int64_t index = 0;
  PoseSet set = PoseSet::random;
  bool with_tool = false;
  // The delta off the singular surface (adversarial sets; rad, metres for `unreachable`).
  double offset = 0;
  // The target is FK(q) (false for `unreachable`, whose q is the boundary pose it left).
  bool reachable = true;
  JointVector q_rad = JointVector::Zero();
  Pose X_0E = Pose::Identity();
};

// The two parameter sets of the sweep: l6 = 0 and l6 = tool_length_m.
struct SweepModel {
  KinematicParameters no_tool;
  KinematicParameters tool;
  const KinematicParameters& params(bool with_tool) const noexcept {
    return with_tool ? tool : no_tool;
  }
};
SweepModel make_sweep_model(const Model& model, double tool_length_m);

// The pose of index i for these settings (a function of seed and index only).
PoseCase generate_pose(const SweepModel& m, const SweepSettings& s, std::int64_t index);

// min(|s5|, elbow factor / sqrt(a3^2 + d4^2), shoulder factor / (a2 + sqrt(a3^2 + d4^2))):
// a dimensionless distance to the nearest singular surface (0 on it).
double singular_proximity(const KinematicParameters& p, const JointVector& q_rad) noexcept;

// Same solution (modulo 2 pi, within tol); a representative of a wrist family (flag
// kIkOneParameterFamily) matches every member: joints 1, 2, 3, 5 equal and theta4 + theta6
// (cos theta5 > 0) or theta4 - theta6 (cos theta5 < 0) equal.
bool same_solution(const JointVector& a, const JointVector& b, double tol) noexcept;
bool matches(const IkSolution& analytic, const JointVector& q, double tol) noexcept;

// Problems found on a pose (bit mask); qualifiers say where.
enum Problem : std::uint32_t {
  kWrongSolution = 1u << 0,  // an analytic solution misses the pose (generic config)
  kWrongSolutionNearSingular = 1u << 1,
  kDuplicateSolution = 1u << 2,  // two analytic solutions coincide (without a family)
  kImpossibleCount = 1u << 3,    // a solution count the PUMA 560 cannot have
  kNotRecovered = 1u << 4,       // the generating q is not among the solutions
  kNotRecoveredNearSingular = 1u << 5,
  kNotRecoveredWithinLimits = 1u << 6,  // q inside the limits, not in the limit-filtered set
  kNotRecoveredAtLimitEdge = 1u << 7,   // ... with q at a limit
  kLimitFilterMismatch = 1u << 8,       // limit-filtered set != solutions with an alias inside
  kMissingSolution = 1u << 9,           // the numeric solver found one the analytic lacks
  kMissingSolutionNearSingular = 1u << 10,
  kMissingWithinLimits = 1u << 11,
  kMissingWithinLimitsAtEdge = 1u << 12,
  kMissingWithinLimitsNearSingular = 1u << 13,
  kCategoryMismatch = 1u << 14,  // numeric and analytic disagree on 0/2/4/8/infinite
  kCategoryMismatchNearSingular = 1u << 15,
  kNotFoundNumerically = 1u << 16,       // an analytic solution the numeric search missed
  kReportedResidualMismatch = 1u << 17,  // IkSolution's own residual disagrees with the DH check
  kNotRecoveredWithinLimitsNearSingular = 1u << 18,
};
// "wrong_solution+missing_solution", "" if none.
std::string problems_to_string(std::uint32_t mask);
// Problems that count against the analytic solver away from singularities and limit edges.
inline constexpr std::uint32_t kGenericDefects =
    kWrongSolution | kDuplicateSolution | kImpossibleCount | kNotRecovered |
    kNotRecoveredWithinLimits | kLimitFilterMismatch | kMissingSolution | kMissingWithinLimits |
    kCategoryMismatch | kReportedResidualMismatch;

// Everything the sweep keeps about one pose.
struct PoseRecord {
  PoseCase pose;
  // Analytic solver, no limits.
  IkStatus status = IkStatus::regular;
  std::uint32_t singularities = 0;
  int count = 0;
  Category category = Category::zero;
  int wrong = 0, wrong_near_singular = 0;               // solutions with residual > tolerance
  double worst_position_m = 0, worst_rotation_rad = 0;  // over its solutions, DH product
  double recovery_distance_rad = 0;  // from q to the nearest solution (inf when none)
  double proximity = 0;              // singular_proximity(q)
  double pose_proximity = 0;         // min of it over q and every solution found
  // Analytic solver with the joint-limit filter.
  int limited_count = 0;
  bool limited_infinite = false;
  bool q_within_limits = false;
  // Numeric cross-check (subsample only).
  bool numeric_checked = false;
  Category numeric_category = Category::zero;
  int numeric_count = 0, numeric_limited_count = 0;
  int missing = 0, missing_near_singular = 0;
  int missing_within_limits = 0, missing_within_limits_at_edge = 0,
      missing_within_limits_near_singular = 0;
  int not_found = 0;
  std::uint32_t problems = 0;
  double worst_residual() const noexcept {
    return worst_position_m > worst_rotation_rad ? worst_position_m : worst_rotation_rad;
  }
};

// The analytic results of one pose, as classify_pose reads them (tests hand-make them).
struct AnalyticSolutions {
  IkResult unlimited;  // inverse_kinematics without limits
  IkResult limited;    // with apply_joint_limits
};
AnalyticSolutions solve_analytic(const KinematicParameters& p, const Pose& X_0E);

struct NumericSolutions {
  NumericIkResult unlimited;  // on the torus, with the box's solutions (wrapped) added
  NumericIkResult limited;    // inside the joint-limit box
};
NumericSolutions solve_numeric(const KinematicParameters& p, const SweepSettings& s,
                               const PoseCase& pose);

// Classifies one pose; `numeric` null when the pose is not in the numeric subsample. The
// residuals are recomputed with the DH product (1.10), not read from the IkSolutions.
PoseRecord classify_pose(const KinematicParameters& p, const SweepSettings& s, const PoseCase& pose,
                         const AnalyticSolutions& analytic, const NumericSolutions* numeric);

// Counts over a set of poses.
struct Counts {
  std::int64_t poses = 0, solutions = 0, limited_solutions = 0;
  std::array<std::int64_t, kCategoryCount> category{};
  std::array<std::int64_t, 5> status{};          // by IkStatus
  std::array<std::int64_t, 10> limited_count{};  // 0..8 solutions inside the limits, [9] infinite
  std::int64_t with_tool = 0, q_within_limits = 0;
  std::int64_t wrong = 0, wrong_near_singular = 0, poses_with_wrong = 0;
  std::int64_t duplicate = 0, impossible_count = 0, reported_residual_mismatch = 0;
  std::int64_t not_recovered = 0, not_recovered_near_singular = 0;
  std::int64_t not_recovered_within_limits = 0, not_recovered_at_limit_edge = 0,
               not_recovered_within_limits_near_singular = 0;
  std::int64_t limit_filter_mismatch = 0;
  double worst_position_m = 0, worst_rotation_rad = 0;  // all poses
  double worst_residual = 0;                            // max of the two, one pose
  double worst_residual_generic = 0;                    // poses with proximity >= threshold
  std::int64_t worst_index = -1, worst_generic_index = -1;
  double worst_recovery_distance_generic_rad = 0;  // recovered generic poses
  // Numeric subsample.
  std::int64_t numeric_poses = 0, numeric_solutions = 0, numeric_limited_solutions = 0;
  std::array<std::array<std::int64_t, kCategoryCount>, kCategoryCount>
      agreement{};  // [analytic][numeric]
  std::int64_t category_mismatch = 0, category_mismatch_near_singular = 0;
  std::int64_t missing = 0, missing_near_singular = 0, poses_with_missing = 0;
  std::int64_t missing_within_limits = 0, missing_within_limits_at_edge = 0,
               missing_within_limits_near_singular = 0, poses_with_missing_within_limits = 0;
  std::int64_t not_found = 0, poses_with_not_found = 0;
};
// The analytic fields of a record (every pose) and the numeric ones (the subsample); the
// two touch disjoint members, so a total is merge(analytic, numeric).
void add_analytic(Counts& c, const PoseRecord& r, double near_singular_threshold);
void add_numeric(Counts& c, const PoseRecord& r);
void merge(Counts& into, const Counts& from);

struct SweepResult {
  SweepSettings settings;
  std::string model_origin;
  Counts all;
  std::array<Counts, kPoseSetCount> by_set{};
  std::vector<PoseRecord> worst;  // largest residual first (ties: lower index)
  // Poses with a finding: first those with a generic defect (kGenericDefects), then the
  // others, each group by index and at most settings.problem_cases long; the numeric
  // subsample's records (which repeat the analytic checks) replace the analytic-only ones.
  std::vector<PoseRecord> problems;
  double analytic_seconds = 0, numeric_seconds = 0;  // wall time, not part of the results
};

// Progress: (phase "analytic" or "numeric", done, total); called from worker threads under
// a lock, at most every few thousand poses.
using ProgressFn = std::function<void(const char* phase, std::int64_t done, std::int64_t total)>;

// Throws std::invalid_argument naming the bad setting (samples < 1, threads < 1, negative
// counts, non-positive tolerances, a non-finite tool length).
void validate_settings(const SweepSettings& s, int threads);

// The whole sweep on `threads` threads. Throws std::invalid_argument on bad settings.
SweepResult run_sweep(const Model& model, const SweepSettings& s, int threads,
                      const ProgressFn& progress = {});

// The indices of the numeric subsample: floor(k N / M) for k < M = min(numeric_samples, N).
std::vector<std::int64_t> numeric_subsample(std::int64_t samples, std::int64_t numeric_samples);

}  // namespace puma::ik_verify
