// The workspace geometry of the PUMA 560: the planar wrist centre against its analytic
// annulus, the quadrature references against the closed forms and against the inverse
// kinematics, the monotonicity of the volume in the joint box, sigma_min at singular
// configurations, the exact dexterity test against the IK, and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "reachability.hpp"
#include "sampling.hpp"
#include "workspace.hpp"

namespace {

using namespace puma;
using namespace puma::workspace;
constexpr double kPi = std::numbers::pi;

KinematicParameters params() { return kinematic_parameters(default_model(), 0.0); }

TEST(WorkspaceGeometry, ArmPlaneWristIsTheWristCentreAtThetaOneZero) {
  const KinematicParameters p = params();
  for (std::uint64_t i = 0; i < 200; ++i) {
    SplitMix64 g = sample_generator(3, Stream::test, i);
    JointVector q = uniform_joint_vector(free_arm_box(p), g);
    q[0] = 0;
    const Eigen::Vector3d w = wrist_centre(p, q);
    const Eigen::Vector2d a = arm_plane_wrist(p, q[1], q[2]);
    EXPECT_NEAR(w.x(), a.x(), 1e-14);
    EXPECT_NEAR(w.y(), p.shoulder_offset_m(), 1e-14);
    EXPECT_NEAR(w.z(), a.y(), 1e-14);
  }
}

TEST(WorkspaceGeometry, FreePlanarWristSamplesSpanTheAnalyticAnnulus) {
  const KinematicParameters p = params();
  const Annulus an = planar_wrist_annulus(p);
  const double L = std::hypot(p.a3_m, p.d4_m);
  EXPECT_DOUBLE_EQ(an.inner_m, std::abs(p.a2_m - L));
  EXPECT_DOUBLE_EQ(an.outer_m, p.a2_m + L);
  const std::vector<Eigen::Vector2d> pts =
      sample_arm_plane(p, free_arm_box(p), 1, Stream::test, 20000, 2);
  double lo = 1e9, hi = 0;
  for (const Eigen::Vector2d& x : pts) {
    lo = std::min(lo, x.norm());
    hi = std::max(hi, x.norm());
  }
  // Every sample in the annulus; the extremes reach its radii. Near a radius the distance is
  // quadratic in theta3 (coefficient a2 L / (2 r)), so 20000 samples come within about
  // 3e-6 m of the small inner radius and 1e-8 m of the outer one. (Taking L = d4, ignoring a3,
  // would move the inner radius by 5e-4 m.)
  EXPECT_GE(lo, an.inner_m - 1e-12);
  EXPECT_LE(hi, an.outer_m + 1e-12);
  EXPECT_NEAR(lo, an.inner_m, 2e-5);
  EXPECT_NEAR(hi, an.outer_m, 1e-6);
  // The alpha-shape area of the same samples is the annulus' within 1 %.
  const AlphaShape2 a = alpha_shape_2(pts, 0.05);
  EXPECT_NEAR(a.area_m2, an.area_m2(), 0.01 * an.area_m2());
}

TEST(WorkspaceGeometry, QuadratureReferencesReproduceTheClosedFormsWithJointsFree) {
  const KinematicParameters p = params();
  const JointBox free = free_arm_box(p);
  const Annulus an = planar_wrist_annulus(p);
  EXPECT_NEAR(arm_plane_area_reference(p, free, 1000), an.area_m2(), 1e-12);
  for (const double z : {-0.8, -0.4, -0.001, 0.0, 0.3, 0.86})
    EXPECT_NEAR(wrist_horizontal_area_reference(p, free, z, 20000),
                free_arm_wrist_horizontal_area(p, z), 2e-4 * an.area_m2())
        << "z = " << z;
  const double v = free_arm_wrist_volume(p);
  EXPECT_NEAR(v, 4 * kPi / 3 * (std::pow(an.outer_m, 3) - std::pow(an.inner_m, 3)), 1e-15);
  EXPECT_NEAR(wrist_volume_reference(p, free, 500, 4000, 2), v, 1e-3 * v);
}

TEST(WorkspaceGeometry, ClosedFormMembershipAgreesWithForwardSamplesUnderTheLimits) {
  const KinematicParameters p = params();
  const JointBox box = joint_limit_box(p);
  // Every forward image of the box is a member ...
  for (const Eigen::Vector2d& x : sample_arm_plane(p, box, 5, Stream::test, 5000, 1))
    EXPECT_TRUE(arm_plane_reachable(p, box, x.x(), x.y())) << x.transpose();
  // ... and a member is reached by the library's inverse kinematics within the limits.
  const KinematicParameters wrist = wrist_centre_parameters(p, box);
  int members = 0, agree = 0;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    SplitMix64 g = sample_generator(6, Stream::test, i);
    const double x = 0.9 * (2 * g.uniform() - 1), z = 0.9 * (2 * g.uniform() - 1);
    const bool member = arm_plane_reachable(p, box, x, z);
    // The arm-plane point (x, z) at theta1 = 0 is the base point (x, d2 + d3, z); the IK may
    // reach it with theta1 != 0 too, so compare only for the theta1 = 0 solutions.
    bool in_plane = false;
    for (const JointVector& q : wrist_centre_solutions(wrist, {x, p.shoulder_offset_m(), z}))
      in_plane = in_plane || std::abs(q[0]) < 1e-9;
    members += member ? 1 : 0;
    agree += member == in_plane ? 1 : 0;
  }
  EXPECT_GT(members, 1000);
  EXPECT_EQ(agree, 5000);
}

TEST(WorkspaceGeometry, HorizontalAreaByQuadratureMatchesTheIkMonteCarloEstimate) {
  const KinematicParameters p = params();
  const JointBox box = joint_limit_box(p);
  const double half = 0.9, square = 4 * half * half;
  for (const double z : {-0.4, 0.2}) {
    const PlaneSample s = sample_horizontal_plane(p, box, z, half, 1, 20000, 2);
    double hits = 0;
    for (const char r : s.reachable) hits += r;
    const double f = hits / 20000, mc = f * square,
                 stderr_ = square * std::sqrt(f * (1 - f) / 20000);
    const double ref = wrist_horizontal_area_reference(p, box, z, 100000);
    EXPECT_NEAR(mc, ref, 4 * stderr_) << "z = " << z;
    EXPECT_LT(ref, free_arm_wrist_horizontal_area(p, z));  // the limits remove part of the slice
  }
}

TEST(WorkspaceGeometry, VolumeIsMonotoneInTheJointBox) {
  const KinematicParameters p = params();
  const JointBox full = joint_limit_box(p);
  JointBox sub = full;
  sub.lower[1] = -kPi / 2;  // theta2 in [-90, 45] deg instead of [-225, 45] deg
  sub.upper[2] = kPi / 2;   // theta3 in [-45, 90] deg instead of [-45, 225] deg
  // Reference volumes: sub-box <= model limits <= joints free (= the closed form).
  const double v_sub = wrist_volume_reference(p, sub, 250, 2000, 2);
  const double v_full = wrist_volume_reference(p, full, 250, 2000, 2);
  EXPECT_LT(v_sub, v_full);
  EXPECT_LE(v_full, free_arm_wrist_volume(p) * (1 + 1e-3));
  // Convex hulls: the full-box samples that fall in the sub-box are a subset, so their hull
  // volume is less or equal exactly.
  const std::vector<Eigen::Vector3d> pts = sample_wrist_centres(p, full, 2, Stream::test, 20000, 2);
  std::vector<Eigen::Vector3d> in_sub;
  for (std::uint64_t i = 0; i < pts.size(); ++i) {
    SplitMix64 g = sample_generator(2, Stream::test, i);
    const JointVector q = uniform_joint_vector(full, g);
    if (q[1] >= sub.lower[1] && q[2] <= sub.upper[2]) in_sub.push_back(pts[i]);
  }
  ASSERT_GT(in_sub.size(), 1000u);
  const AlphaShape3 a_full = alpha_shape_3(pts, 0.1, false);
  const AlphaShape3 a_in_sub = alpha_shape_3(in_sub, 0.1, false);
  EXPECT_LE(a_in_sub.hull_volume_m3, a_full.hull_volume_m3);
  // Alpha shapes with the same sample count in each box: the sub-box gives less.
  const AlphaShape3 a_sub =
      alpha_shape_3(sample_wrist_centres(p, sub, 2, Stream::test, 20000, 2), 0.1, false);
  EXPECT_LE(a_sub.volume_m3, a_full.volume_m3);
  EXPECT_LE(a_sub.volume_m3, v_sub * 1.01);
}

TEST(WorkspaceGeometry, SigmaMinVanishesAtSingularConfigurationsOnly) {
  const KinematicParameters p = params();
  const double elbow = std::atan2(p.d4_m, p.a3_m);  // d4 c3 - a3 s3 = 0: arm stretched
  JointVector wrist_singular, elbow_singular, regular;
  wrist_singular << 0.3, -0.7, 1.2, 0.4, 0.0, -0.5;  // theta5 = 0
  elbow_singular << 0.3, -0.7, elbow, 0.4, kPi / 2, -0.5;
  regular << 0.3, -0.7, 1.2, 0.4, kPi / 2, -0.5;
  EXPECT_LT(sigma_min_wrist(p, wrist_singular), 1e-12);
  EXPECT_LT(sigma_min_wrist(p, elbow_singular), 1e-12);
  EXPECT_LT(sigma_min_wrist(p, qr()), 1e-12);  // qr has theta5 = 0
  EXPECT_GT(sigma_min_wrist(p, regular), 1e-2);
}

TEST(WristDexterity, TheApproachMakesAngleThetaFiveWithTheFourthAxis) {
  const KinematicParameters p = params();
  for (std::uint64_t i = 0; i < 200; ++i) {
    SplitMix64 g = sample_generator(8, Stream::test, i);
    const JointVector q = uniform_joint_vector(joint_limit_box(p), g);
    const LinkFrames f = link_frames(p, q);
    const double c = f.X_0i[3].linear().col(2).dot(f.X_06().linear().col(2));
    EXPECT_NEAR(std::acos(std::clamp(c, -1.0, 1.0)), std::abs(q[4]), 1e-7);
  }
}

// A rotation whose third column (the approach z6) is d.
Eigen::Matrix3d with_approach(const Eigen::Vector3d& d, double spin) {
  const Eigen::Vector3d z = d.normalized();
  const Eigen::Vector3d x0 =
      (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
          .cross(z)
          .normalized();
  Eigen::Matrix3d R;
  R.col(0) = std::cos(spin) * x0 + std::sin(spin) * z.cross(x0);
  R.col(2) = z;
  R.col(1) = z.cross(R.col(0));
  return R;
}

TEST(WristDexterity, TheWitnessApproachIsUnreachableWhereTheTestSaysNotDexterous) {
  const KinematicParameters p = params();
  int tested = 0;
  for (std::uint64_t i = 0; i < 300; ++i) {
    SplitMix64 g = sample_generator(9, Stream::test, i);
    const Eigen::Vector3d w = wrist_centre(p, uniform_joint_vector(joint_limit_box(p), g));
    const WristDexterity d = wrist_dexterity_exact(p, w);
    ASSERT_GE(d.arm_solutions, 1);
    ASSERT_FALSE(d.dexterous);  // the model's limits leave no dexterous wrist position
    if (d.margin > -1e-6) continue;
    ++tested;
    for (const double spin : {0.0, 1.0, 2.5, 4.0})
      EXPECT_FALSE(pose_reachable(p, with_approach(d.unreachable_approach, spin), w))
          << "sample " << i;
  }
  EXPECT_GT(tested, 250);
}

TEST(WristDexterity, WithTheElbowFreeFoldedArmsAreDexterousAndEveryOrientationIsReached) {
  // With theta3 free the folded arm is allowed, where the two elbow solutions have nearly
  // opposite fourth axes: the test must find dexterous positions, and there the IK must
  // reach every one of 200 random orientations.
  KinematicParameters p = params();
  p.lower_limit_rad[2] = -kPi;
  p.upper_limit_rad[2] = kPi;
  const std::vector<Eigen::Matrix3d> R = test_orientations(4, 200);
  int found = 0;
  for (std::uint64_t i = 0; i < 4000 && found < 5; ++i) {
    SplitMix64 g = sample_generator(10, Stream::test, i);
    const Eigen::Vector3d w = wrist_centre(p, uniform_joint_vector(joint_limit_box(p), g));
    const WristDexterity d = wrist_dexterity_exact(p, w);
    if (d.margin < 0.02) continue;  // well inside, away from the boundary of the region
    ++found;
    EXPECT_EQ(reachable_orientation_count(p, w, R), 200)
        << "sample " << i << ", margin " << d.margin;
  }
  EXPECT_EQ(found, 5);
}

TEST(WristDexterity, RefusesLimitsWithoutTheWristStructure) {
  KinematicParameters p = params();
  p.lower_limit_rad[4] = -1.0;  // theta5 range no longer symmetric
  EXPECT_THROW(wrist_dexterity_exact(p, {0.5, 0.15, 0.2}), std::invalid_argument);
}

TEST(WorkspaceSampling, SamplesDoNotDependOnTheThreadCount) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  const JointBox box = joint_limit_box(p);
  EXPECT_EQ(sample_tool_points(p, box, 3, Stream::tool, 10000, 1),
            sample_tool_points(p, box, 3, Stream::tool, 10000, 3));
  const PlaneSample a = sample_horizontal_plane(p, box, 0.1, 0.9, 3, 3000, 1);
  const PlaneSample b = sample_horizontal_plane(p, box, 0.1, 0.9, 3, 3000, 2);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.reachable, b.reachable);
  EXPECT_EQ(wrist_volume_reference(p, box, 64, 200, 1), wrist_volume_reference(p, box, 64, 200, 2));
  // A different seed gives different samples.
  EXPECT_NE(sample_tool_points(p, box, 4, Stream::tool, 10, 1),
            sample_tool_points(p, box, 3, Stream::tool, 10, 1));
}

}  // namespace
