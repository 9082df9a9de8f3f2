// The ik_verify sweep: its pose generators put poses where they claim, and its per-pose
// classification catches hand-made defects (a wrong solution, a missing one, a broken limit
// filter) while passing the real analytic solver's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "ik_report.hpp"
#include "ik_sweep.hpp"
#include "puma560/kinematics/singularities.hpp"

namespace puma::ik_verify {
namespace {

constexpr double kPi = std::numbers::pi;

SweepSettings settings() {
  SweepSettings s;
  s.seed = 42;
  return s;
}

const SweepModel& model() {
  static const SweepModel m = make_sweep_model(default_model(), 0.1);
  return m;
}

PoseCase pose_of(const JointVector& q, bool with_tool = true) {
  PoseCase c;
  c.index = 7;
  c.with_tool = with_tool;
  c.q_rad = q;
  c.X_0E = forward_kinematics_dh(model().params(with_tool), q);
  return c;
}

JointVector generic_q() {
  JointVector q;
  q << 0.3, -0.8, 1.1, 0.4, 0.9, -0.5;
  return q;
}

struct Case {
  PoseCase pose;
  AnalyticSolutions analytic;
  NumericSolutions numeric;
};

Case solved(const JointVector& q) {
  Case c;
  c.pose = pose_of(q);
  const KinematicParameters& p = model().params(true);
  c.analytic = solve_analytic(p, c.pose.X_0E);
  c.numeric = solve_numeric(p, settings(), c.pose);
  return c;
}

PoseRecord classify(const Case& c, bool with_numeric = true) {
  return classify_pose(model().params(true), settings(), c.pose, c.analytic,
                       with_numeric ? &c.numeric : nullptr);
}

void remove_solution(IkResult& r, int i) {
  std::copy(r.solutions.begin() + i + 1, r.solutions.begin() + r.count, r.solutions.begin() + i);
  --r.count;
}

TEST(IkSweepClassification, TheAnalyticSolverPassesAGenericPose) {
  const Case c = solved(generic_q());
  const PoseRecord r = classify(c);
  EXPECT_EQ(r.problems, 0u) << problems_to_string(r.problems);
  EXPECT_EQ(r.category, Category::eight);
  EXPECT_EQ(r.numeric_category, Category::eight);
  EXPECT_EQ(r.count, 8);
  EXPECT_LE(r.worst_residual(), 1e-12);
  EXPECT_LE(r.recovery_distance_rad, 1e-12);
}

// Removes the first analytic solution that is (generating) or is not the configuration the
// pose was made from, within 1e-6 rad; false when there is none.
bool remove_analytic_solution(Case& c, bool generating) {
  IkResult& r = c.analytic.unlimited;
  for (int i = 0; i < r.count; ++i) {
    if (matches(r.solutions[i], c.pose.q_rad, 1e-6) == generating) {
      remove_solution(r, i);
      return true;
    }
  }
  return false;
}

TEST(IkSweepClassification, AWrongSolutionIsCountedAsWrong) {
  Case c = solved(generic_q());
  c.analytic.unlimited.solutions[3].q_rad[1] += 0.1;  // its stored residual still says 0
  const PoseRecord r = classify(c, false);
  EXPECT_EQ(r.wrong, 1);
  EXPECT_TRUE(r.problems & kWrongSolution);
  EXPECT_TRUE(r.problems & kReportedResidualMismatch);
  EXPECT_GT(r.worst_residual(), 1e-3);
  Counts counts;
  add_analytic(counts, r, settings().near_singular_threshold);
  EXPECT_EQ(counts.wrong, 1);
  EXPECT_EQ(counts.poses_with_wrong, 1);
}

TEST(IkSweepClassification, ARemovedSolutionIsCountedAsMissing) {
  Case c = solved(generic_q());
  // Remove one that is not the generating configuration.
  ASSERT_TRUE(remove_analytic_solution(c, /*generating=*/false));
  const PoseRecord r = classify(c);
  EXPECT_EQ(r.missing, 1);
  EXPECT_TRUE(r.problems & kMissingSolution);
  EXPECT_TRUE(r.problems & kImpossibleCount);  // 7 solutions
  EXPECT_TRUE(r.problems & kCategoryMismatch);
  EXPECT_FALSE(r.problems & kNotRecovered);
  Counts counts;
  add_numeric(counts, r);
  EXPECT_EQ(counts.missing, 1);
  EXPECT_EQ(counts.poses_with_missing, 1);
}

TEST(IkSweepClassification, RemovingTheGeneratingSolutionIsNotRecovered) {
  Case c = solved(generic_q());
  ASSERT_TRUE(remove_analytic_solution(c, /*generating=*/true));
  const PoseRecord r = classify(c, false);
  EXPECT_TRUE(r.problems & kNotRecovered);
  EXPECT_GT(r.recovery_distance_rad, 1e-2);
}

TEST(IkSweepClassification, ABrokenLimitFilterIsCaught) {
  Case c = solved(generic_q());
  ASSERT_GT(c.analytic.limited.count, 0);
  Case dropped = c;
  remove_solution(dropped.analytic.limited, 0);
  EXPECT_TRUE(classify(dropped, false).problems & kLimitFilterMismatch);
  EXPECT_TRUE(classify(dropped).problems & kMissingWithinLimits);
  Case outside = c;
  outside.analytic.limited.solutions[0].q_rad[4] = 3.0;  // beyond the +-100 degrees of joint 5
  EXPECT_TRUE(classify(outside, false).problems & kLimitFilterMismatch);
}

TEST(IkSweepClassification, WristSingularPoseHasInfinitelyManySolutionsBothWays) {
  JointVector q = generic_q();
  q[4] = 0;
  const Case c = solved(q);
  const PoseRecord r = classify(c);
  EXPECT_EQ(r.category, Category::infinite);
  EXPECT_EQ(r.numeric_category, Category::infinite);
  EXPECT_EQ(r.missing + r.missing_near_singular, 0);  // every numeric member is in a family
  EXPECT_LE(r.recovery_distance_rad, 1e-9);           // q is a member of its family
  EXPECT_FALSE(r.problems & kGenericDefects) << problems_to_string(r.problems);
}

TEST(IkSweepClassification, UnreachablePoseHasNoSolutionBothWays) {
  Case c;
  c.pose = pose_of(generic_q());
  // Wrist centre (0, 0.05, 0.1): inside the cylinder of radius d2 + d3 = 0.15 m about z0.
  c.pose.X_0E = Pose::Identity();
  c.pose.X_0E.translation() = Eigen::Vector3d(0.0, 0.05, 0.2);
  const KinematicParameters& p = model().params(true);
  c.analytic = solve_analytic(p, c.pose.X_0E);
  c.numeric = solve_numeric(p, settings(), c.pose);
  const PoseRecord r = classify(c);
  EXPECT_EQ(r.category, Category::zero);
  EXPECT_EQ(r.numeric_category, Category::zero);
  EXPECT_EQ(r.count, 0);
  EXPECT_TRUE(r.problems & kNotRecovered);  // the q we wrote in is not a solution of this pose
  EXPECT_FALSE(r.problems & (kMissingSolution | kCategoryMismatch | kWrongSolution));
}

TEST(IkSweepClassification, SameSolutionComparesModuloTwoPiAndFamiliesByTheirInvariant) {
  JointVector a = generic_q(), b = generic_q();
  b[5] += 2 * kPi;
  EXPECT_TRUE(same_solution(a, b, 1e-12));
  b[2] += 1e-3;
  EXPECT_FALSE(same_solution(a, b, 1e-4));
  IkSolution family;
  family.q_rad = generic_q();
  family.q_rad[4] = 0;
  family.flags = kIkWristSingular | kIkOneParameterFamily;
  JointVector member = family.q_rad;
  member[3] += 0.7;
  member[5] -= 0.7;
  EXPECT_TRUE(matches(family, member, 1e-9));
  member[5] += 0.1;
  EXPECT_FALSE(matches(family, member, 1e-9));
}

TEST(IkSweepGenerators, EachSetPutsItsPosesWhereItSays) {
  const SweepSettings s = settings();
  std::set<int> seen;
  for (std::int64_t i = 0; i < 3000; ++i) {
    const PoseCase c = generate_pose(model(), s, i);
    const KinematicParameters& p = model().params(c.with_tool);
    seen.insert(static_cast<int>(c.set));
    const SingularFactors f = singular_factors(p, c.q_rad);
    const double slack = std::abs(c.offset) * 2 + 1e-12;
    switch (c.set) {
      case PoseSet::random:
        for (int j = 0; j < kDof; ++j) {
          ASSERT_GE(c.q_rad[j], p.lower_limit_rad[j]);
          ASSERT_LE(c.q_rad[j], p.upper_limit_rad[j]);
        }
        break;
      case PoseSet::wrist_singular: ASSERT_LE(std::abs(f.wrist), slack) << i; break;
      case PoseSet::elbow_singular: ASSERT_LE(std::abs(f.elbow_m), slack) << i; break;
      case PoseSet::shoulder_singular: ASSERT_LE(std::abs(f.shoulder_m), slack) << i; break;
      case PoseSet::multi_singular: ASSERT_LE(std::abs(f.elbow_m), slack) << i; break;
      case PoseSet::joint_limit_edge: {
        bool at = false;
        for (int j = 0; j < kDof; ++j)
          at = at || c.q_rad[j] == p.lower_limit_rad[j] || c.q_rad[j] == p.upper_limit_rad[j];
        ASSERT_TRUE(at) << i;
        break;
      }
      case PoseSet::round_angles:
        for (int j = 0; j < kDof; ++j) {
          const double k = c.q_rad[j] / (kPi / 2);
          ASSERT_EQ(k, std::round(k)) << i;
        }
        break;
      case PoseSet::unreachable:
        ASSERT_FALSE(c.reachable);
        ASSERT_GT(c.offset, 0.0);
        // Beyond the solver's merge tolerance of 1e-10 m the pose has no solution.
        if (c.offset >= 1e-9) {
          ASSERT_EQ(inverse_kinematics(p, c.X_0E).count, 0) << i;
        }
        continue;
    }
    ASSERT_TRUE(c.reachable);
    // The target is the DH-product pose of the generating configuration.
    ASSERT_LE((c.X_0E.matrix() - forward_kinematics_dh(p, c.q_rad).matrix()).cwiseAbs().maxCoeff(),
              0.0);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kPoseSetCount));
}

TEST(IkSweepGenerators, APoseDependsOnlyOnSeedAndIndex) {
  const SweepSettings s = settings();
  const PoseCase a = generate_pose(model(), s, 12345), b = generate_pose(model(), s, 12345);
  EXPECT_EQ(a.q_rad, b.q_rad);
  EXPECT_EQ(a.set, b.set);
  SweepSettings other = s;
  other.seed = 43;
  EXPECT_NE(generate_pose(model(), other, 12345).q_rad, a.q_rad);
  EXPECT_NE(generate_pose(model(), s, 12346).q_rad, a.q_rad);
}

TEST(IkSweep, NumericSubsampleSpreadsOverTheIndexRange) {
  const std::vector<std::int64_t> idx = numeric_subsample(1000, 10);
  ASSERT_EQ(idx.size(), 10u);
  EXPECT_EQ(idx.front(), 0);
  EXPECT_EQ(idx.back(), 900);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  EXPECT_EQ(numeric_subsample(5, 10).size(), 5u);
  EXPECT_TRUE(numeric_subsample(5, 0).empty());
}

TEST(IkSweep, ResultDoesNotDependOnTheThreadCount) {
  SweepSettings s = settings();
  s.samples = 9000;  // three work chunks
  s.numeric_samples = 6;
  const SweepResult one = run_sweep(default_model(), s, 1);
  const SweepResult two = run_sweep(default_model(), s, 2);
  EXPECT_EQ(one.all.poses, 9000);
  EXPECT_EQ(sweep_json(one), sweep_json(two));
  EXPECT_EQ(worst_cases_csv(one), worst_cases_csv(two));
}

TEST(IkSweep, AnalyticSolverHasNoGenericDefectOnASmallSweep) {
  SweepSettings s = settings();
  s.samples = 4000;
  s.numeric_samples = 40;
  const SweepResult r = run_sweep(default_model(), s, 2);
  std::int64_t categories = 0;
  for (std::int64_t c : r.all.category) categories += c;
  EXPECT_EQ(categories, s.samples);
  EXPECT_EQ(r.all.category[static_cast<int>(Category::other)], 0);
  EXPECT_EQ(r.all.wrong, 0);
  EXPECT_EQ(r.all.not_recovered, 0);
  EXPECT_EQ(r.all.missing, 0);
  EXPECT_EQ(r.all.limit_filter_mismatch, 0);
  EXPECT_EQ(r.all.numeric_poses, 40);
  EXPECT_LE(r.all.worst_residual_generic, 1e-12);
}

TEST(IkSweep, RejectsBadSettings) {
  SweepSettings s = settings();
  s.samples = 0;
  EXPECT_THROW(validate_settings(s, 1), std::invalid_argument);
  EXPECT_THROW(validate_settings(settings(), 0), std::invalid_argument);
  s = settings();
  s.residual_tolerance = -1;
  EXPECT_THROW(run_sweep(default_model(), s, 1), std::invalid_argument);
}

}  // namespace
}  // namespace puma::ik_verify
