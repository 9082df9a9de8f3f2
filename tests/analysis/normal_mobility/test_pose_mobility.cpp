// The pose study of normal_mobility (pose_mobility.hpp): the Wilson interval against published
// values, the tool-frame reference (z_c = z_E), the sample study and the slice independent of
// the thread count, and the sign structure the map reports (the inertia-weighted law never
// loses the force direction; the Euclidean one sometimes does).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pose_mobility.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "support/robot_with_tool.hpp"

namespace puma::normal_mobility {
namespace {

using puma::testing::robot_with_tool;

// Wilson (1927) score interval; reference values from the closed form evaluated by hand:
// k = 15, n = 100, z = 1.96: centre (0.15 + 0.019208) / 1.038416 = 0.1629482, half-width
// 1.96 / 1.038416 sqrt(0.001275 + 0.00009604) = 0.0698891: [0.0930591, 0.2328373] (the
// textbook [0.093, 0.233]).
TEST(NormalMobilityStudy, WilsonIntervalMatchesTheClosedForm) {
  const Proportion p = wilson_interval(15, 100, 1.96);
  EXPECT_DOUBLE_EQ(p.fraction, 0.15);
  EXPECT_NEAR(p.lower, 0.0930591, 2e-7);
  EXPECT_NEAR(p.upper, 0.2328373, 2e-7);
  const Proportion zero = wilson_interval(0, 50);
  EXPECT_EQ(zero.lower, 0);
  EXPECT_GT(zero.upper, 0.05);  // 0 of 50 does not prove a fraction below 5 %
  EXPECT_LT(zero.upper, 0.08);
}

TEST(NormalMobilityStudy, ToolFrameReferencePushesAlongTheToolAxis) {
  const DynamicModel dm = robot_with_tool();
  const JointVector q = (JointVector() << 0.2, -0.5, 0.8, 0.3, 0.9, -0.4).finished();
  const ReferenceSample ref = tool_frame_contact_reference(dm.kinematics, q);
  const Pose X = forward_kinematics(dm.kinematics, q);
  EXPECT_EQ(ref.mode, ControlMode::contact);
  EXPECT_LT((ref.R_c0.row(2).transpose() - X.linear().col(2)).norm(), 1e-15);
  EXPECT_LT((ref.desired.p_0E_m - X.translation()).norm(), 1e-15);
  const PoseMobility p = pose_mobility(dm, q);
  ASSERT_EQ(p.status, PoseStatus::evaluated);
  EXPECT_NEAR(p.ratio, p.mobility.euclidean_per_kg / p.mobility.unconstrained_per_kg, 1e-15);
  // At qz the tool axis is z0 (R_0E = RotY(theta2 + theta3 + theta5) = I): the Z-Y-Z Euler
  // angles of the 3-D control coordinates are singular there.
  EXPECT_EQ(pose_mobility(dm, JointVector::Zero()).status, PoseStatus::euler_singular);
}

TEST(NormalMobilityStudy, SampleStudyDoesNotDependOnTheThreadCount) {
  const DynamicModel dm = robot_with_tool();
  SampleStudyOptions a{.samples = 400, .seed = 3, .threads = 1};
  SampleStudyOptions b = a;
  b.threads = 3;
  const SampleStudy s1 = run_sample_study(dm, a), s2 = run_sample_study(dm, b);
  EXPECT_EQ(s1.evaluated, s2.evaluated);
  EXPECT_EQ(s1.nonpositive.k, s2.nonpositive.k);
  EXPECT_EQ(s1.min_mu_per_kg, s2.min_mu_per_kg);
  EXPECT_EQ(s1.ratio_quantiles, s2.ratio_quantiles);
  // The inertia-weighted law's mobility is positive everywhere; the Euclidean one is not.
  EXPECT_GT(s1.min_weighted_per_kg, 0);
  EXPECT_LT(s1.min_mu_per_kg, 0);
  EXPECT_GT(s1.nonpositive.k, 0);
  EXPECT_LT(s1.nonpositive.fraction, 0.5);
  EXPECT_LE(s1.nonpositive.lower, s1.nonpositive.fraction);
  EXPECT_GE(s1.nonpositive.upper, s1.nonpositive.fraction);
  EXPECT_THROW(run_sample_study(dm, SampleStudyOptions{.samples = 0}), std::invalid_argument);
}

TEST(NormalMobilityStudy, SliceCoversTheJointLimitBoxAndAgreesWithPointEvaluations) {
  const DynamicModel dm = robot_with_tool();
  SliceOptions o;
  o.grid = 12;
  o.theta4_rad = 0.5;
  o.theta5_rad = 0.8;
  o.threads = 2;
  const SliceMap m = run_slice_map(dm, o);
  ASSERT_EQ(m.cells.size(), 144u);
  EXPECT_DOUBLE_EQ(m.theta2_lower_rad, dm.kinematics.lower_limit_rad[1]);
  EXPECT_DOUBLE_EQ(m.theta3_upper_rad, dm.kinematics.upper_limit_rad[2]);
  int nonpositive = 0;
  for (const SliceCell& c : m.cells) {
    const JointVector q = (JointVector() << 0, c.theta2_rad, c.theta3_rad, 0.5, 0.8, 0).finished();
    const PoseMobility p = pose_mobility(dm, q);
    ASSERT_EQ(p.status, c.status);
    if (c.status != PoseStatus::evaluated) continue;
    EXPECT_EQ(p.mobility.euclidean_per_kg, c.mu_per_kg);
    if (c.mu_per_kg <= 0) ++nonpositive;
  }
  EXPECT_EQ(nonpositive, m.nonpositive);
  // Cell 13 is (i2, i3) = (1, 1): its centre is 1.5 cells from the lower corner.
  EXPECT_NEAR(m.cells[13].theta2_rad,
              m.theta2_lower_rad + 1.5 * (m.theta2_upper_rad - m.theta2_lower_rad) / 12, 1e-12);
  EXPECT_THROW(run_slice_map(dm, SliceOptions{.grid = 1}), std::invalid_argument);
}

}  // namespace
}  // namespace puma::normal_mobility
