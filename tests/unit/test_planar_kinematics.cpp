// The planar reduced model's forward and inverse kinematics, Annex D (D.1)-(D.9), checked
// against the 6-DOF library at theta1 = theta4 = theta6 = 0.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"
#include "puma560/planar/planar_inverse_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"
#include "support/angles.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<PlanarJoints> random_planar_configurations(int count, std::uint64_t seed) {
  std::vector<PlanarJoints> out;
  for (const auto& q : testing::random_configurations(default_model(), count, seed))
    out.push_back(planar_joints_of(q));
  return out;
}

double planar_angle_difference(const PlanarJoints& a, const PlanarJoints& b) {
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * kPi)));
  return worst;
}

PlanarIkOptions with_limits() {
  PlanarIkOptions o;
  o.apply_joint_limits = true;
  return o;
}

PlanarIkOptions with_seed(const PlanarJoints& seed) {
  PlanarIkOptions o;
  o.seed_rad = seed;
  return o;
}

PlanarIkOptions with_tolerance(double tol_m) {
  PlanarIkOptions o;
  o.singular_length_tolerance_m = tol_m;
  return o;
}

TEST(PlanarForwardKinematics, PoseEqualsSixDofDhProductWithLockedJoints) {
  for (double l6 : {0.0, 0.15}) {
    const KinematicParameters p = kinematic_parameters(default_model(), l6);
    const PlanarParameters pp = planar_parameters(p);
    for (const auto& q : random_planar_configurations(500, 101)) {
      const Pose planar = planar_pose_0E(pp, q);
      const Pose full = forward_kinematics_dh(p, embed_planar_joints(q));
      ASSERT_LT((planar.matrix() - full.matrix()).cwiseAbs().maxCoeff(), 1e-14) << q.transpose();
    }
  }
}

TEST(PlanarForwardKinematics, TaskCoordinatesAreTheSixDofPoseProjectedOnTheArmPlane) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.12);
  const PlanarParameters pp = planar_parameters(p);
  for (const auto& q : random_planar_configurations(500, 102)) {
    const Pose X = forward_kinematics(p, embed_planar_joints(q));
    const PlanarTask Xp = planar_forward_kinematics(pp, q);
    // The tool stays in the plane y0 = d2 + d3 and only turns about y0.
    EXPECT_NEAR(X.translation().y(), p.d2_m + p.d3_m, 1e-15);
    EXPECT_NEAR(X.linear()(1, 1), 1.0, 1e-15);
    EXPECT_NEAR(X.translation().x(), Xp[0], 1e-15);
    EXPECT_NEAR(X.translation().z(), Xp[1], 1e-15);
    // R = RotY(phi): r11 = cos phi, r13 = sin phi.
    const double phi = std::atan2(X.linear()(0, 2), X.linear()(0, 0));
    EXPECT_NEAR(std::remainder(phi - Xp[2], 2 * kPi), 0.0, 1e-14);
  }
}

TEST(PlanarForwardKinematics, WristCentreIsEqD2OfTheSixDofWristCentre) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.3);
  const PlanarParameters pp = planar_parameters(p);
  for (const auto& q : random_planar_configurations(300, 103)) {
    const Eigen::Vector3d w = wrist_centre(p, embed_planar_joints(q));
    const Eigen::Vector2d wp = planar_wrist_centre(pp, q);
    EXPECT_NEAR(w.x(), wp.x(), 1e-15);
    EXPECT_NEAR(w.z(), wp.y(), 1e-15);
  }
}

TEST(PlanarForwardKinematics, WristCentreAtQzIsTheSpecSanityValue) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model()));
  const Eigen::Vector2d w = planar_wrist_centre(pp, PlanarJoints::Zero());
  EXPECT_NEAR(w.x(), 0.4115, 1e-12);
  EXPECT_NEAR(w.y(), 0.4331, 1e-12);
  EXPECT_NEAR(pp.plane_y_m, 0.1501, 1e-12);
}

TEST(PlanarInverseKinematics,
     BothElbowSolutionsReproduceThePoseAndOneIsTheGeneratingConfiguration) {
  for (double l6 : {0.0, 0.1}) {
    const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), l6));
    for (const auto& q : random_planar_configurations(2000, 104)) {
      const PlanarTask X = planar_forward_kinematics(pp, q);
      const PlanarIkResult r = planar_inverse_kinematics(pp, X);
      ASSERT_EQ(r.status, PlanarIkStatus::regular) << q.transpose();
      ASSERT_EQ(r.count, 2);
      EXPECT_NE(r.solutions[0].elbow, r.solutions[1].elbow);
      bool found = false;
      for (int i = 0; i < r.count; ++i) {
        // Independent FK: the 6-DOF DH product.
        const Pose Xs = forward_kinematics_dh(kinematic_parameters(default_model(), l6),
                                              embed_planar_joints(r.solutions[i].q_rad));
        EXPECT_LT((Xs.matrix() - planar_task_pose_0E(pp, X).matrix()).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_LT(r.solutions[i].position_error_m, 1e-9);
        EXPECT_LT(r.solutions[i].orientation_error_rad, 1e-9);
        found = found || planar_angle_difference(r.solutions[i].q_rad, q) < 1e-8;
      }
      EXPECT_TRUE(found) << q.transpose();
    }
  }
}

TEST(PlanarInverseKinematics, EverySolutionIsASixDofSolutionWithJoints146AtZero) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  const PlanarParameters pp = planar_parameters(p);
  for (const auto& q : random_planar_configurations(500, 105)) {
    const PlanarIkResult r = planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q));
    const IkResult full = inverse_kinematics(p, planar_pose_0E(pp, q));
    for (int i = 0; i < r.count; ++i) {
      const JointVector q6 = embed_planar_joints(r.solutions[i].q_rad);
      bool found = false;
      for (int k = 0; k < full.count; ++k)
        found = found || testing::max_angle_difference(full.solutions[k].q_rad, q6) < 1e-8;
      EXPECT_TRUE(found) << q6.transpose();
    }
  }
}

TEST(PlanarInverseKinematics, ElbowLabelMatchesTheGeometryAndTheSixDofLabel) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  const PlanarParameters pp = planar_parameters(p);
  int checked = 0;
  for (const auto& q : random_planar_configurations(1000, 106)) {
    const PlanarIkResult r = planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q));
    for (int i = 0; i < r.count; ++i) {
      const JointVector q6 = embed_planar_joints(r.solutions[i].q_rad);
      const LinkFrames f = link_frames(p, q6);
      const Eigen::Vector3d elbow = f.X_0i[2].translation(), wrist = f.X_0i[3].translation();
      // Elbow to the left of the shoulder-wrist line seen with x0 right and z0 up.
      const double cross = wrist.x() * elbow.z() - wrist.z() * elbow.x();
      EXPECT_EQ(r.solutions[i].elbow == PlanarElbow::up, cross > 0);
      if (wrist.x() <= 0.01) continue;  // the 6-DOF label is relative to the shoulder side
      const IkResult full = inverse_kinematics(p, forward_kinematics(p, q6));
      for (int k = 0; k < full.count; ++k) {
        if (testing::max_angle_difference(full.solutions[k].q_rad, q6) > 1e-8) continue;
        EXPECT_EQ(full.solutions[k].branch.shoulder, Shoulder::left);
        EXPECT_EQ(full.solutions[k].branch.elbow == Elbow::up,
                  r.solutions[i].elbow == PlanarElbow::up);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

// The wrist centre at distance `radius_m` from the shoulder axis, with the tool beyond it.
PlanarTask tool_point_with_wrist_at(const PlanarParameters& pp, double radius_m, double angle_rad,
                                    double phi_rad) {
  return {radius_m * std::cos(angle_rad) + pp.tool_length_m * std::sin(phi_rad),
          radius_m * std::sin(angle_rad) + pp.tool_length_m * std::cos(phi_rad), phi_rad};
}

TEST(PlanarInverseKinematics, WristOutsideTheReachAnnulusIsUnreachable) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const double rho = std::hypot(pp.a3_m, pp.d4_m);
  for (double angle : {-2.0, 0.3, 1.2}) {
    for (double radius : {pp.a2_m + rho + 1e-6, std::abs(pp.a2_m - rho) - 1e-6, 2.0}) {
      const PlanarIkResult r =
          planar_inverse_kinematics(pp, tool_point_with_wrist_at(pp, radius, angle, 0.4));
      EXPECT_EQ(r.status, PlanarIkStatus::unreachable) << radius;
      EXPECT_EQ(r.count, 0);
    }
    for (double radius : {pp.a2_m + rho - 1e-6, std::abs(pp.a2_m - rho) + 1e-6}) {
      const PlanarIkResult r =
          planar_inverse_kinematics(pp, tool_point_with_wrist_at(pp, radius, angle, 0.4));
      EXPECT_EQ(r.status, PlanarIkStatus::regular) << radius;
      EXPECT_EQ(r.count, 2);
    }
  }
}

TEST(PlanarInverseKinematics, StretchedArmIsElbowSingularWithOneSolution) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  for (double theta3 : planar_singular_theta3_rad(pp)) {
    const PlanarJoints q(-0.7, theta3, 0.5);
    const PlanarTask X = planar_forward_kinematics(pp, q);
    const PlanarIkResult r = planar_inverse_kinematics(pp, X, with_tolerance(1e-9));
    EXPECT_EQ(r.status, PlanarIkStatus::elbow_singular);
    ASSERT_EQ(r.count, 1);
    EXPECT_TRUE(r.solutions[0].flags & kPlanarIkElbowSingular);
    EXPECT_LT(planar_angle_difference(r.solutions[0].q_rad, q), 1e-6);
    EXPECT_LT(r.solutions[0].position_error_m, 1e-9);
  }
}

TEST(PlanarInverseKinematics, JointLimitsKeepOnlyInLimitSolutionsAliasedIntoRange) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  // theta2 = -200 deg is inside [-225, 45] deg, but atan2 (D.8) returns +160 deg.
  const PlanarJoints q(-200 * kPi / 180, 200 * kPi / 180, -0.3);
  const PlanarIkResult r =
      planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q), with_limits());
  bool found = false;
  for (int i = 0; i < r.count; ++i) {
    const PlanarIkSolution& s = r.solutions[i];
    EXPECT_TRUE(s.flags & kPlanarIkWithinLimits);
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(s.q_rad[j], pp.lower_limit_rad[j]);
      EXPECT_LE(s.q_rad[j], pp.upper_limit_rad[j]);
    }
    if ((s.q_rad - q).cwiseAbs().maxCoeff() < 1e-8) {
      found = true;
      EXPECT_TRUE(s.flags & kPlanarIkAliased);
    }
  }
  EXPECT_TRUE(found);
}

TEST(PlanarInverseKinematics, NoSolutionInsideTheLimitsIsReported) {
  PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const PlanarJoints q(-1.0, 2.5, 0.4);
  const PlanarIkResult free = planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q));
  ASSERT_EQ(free.count, 2);
  // A theta2 window that neither solution (nor any 2 pi alias) falls in.
  pp.lower_limit_rad[0] = free.solutions[0].q_rad[0] + 0.5;
  pp.upper_limit_rad[0] = pp.lower_limit_rad[0] + 0.01;
  for (int i = 0; i < 2; ++i)
    ASSERT_GT(std::abs(std::remainder(free.solutions[i].q_rad[0] - pp.lower_limit_rad[0] - 0.005,
                                      2 * kPi)),
              0.01);
  const PlanarIkResult r =
      planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q), with_limits());
  EXPECT_EQ(r.status, PlanarIkStatus::outside_joint_limits);
  EXPECT_EQ(r.count, 0);
  EXPECT_EQ(r.rejected_by_limits, 2);
}

TEST(PlanarInverseKinematics, SeedOrdersSolutionsAndPicksTheNearestAlias) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  for (const auto& q : random_planar_configurations(200, 107)) {
    const PlanarJoints seed = q + PlanarJoints(2 * kPi, -2 * kPi, 4 * kPi);
    const PlanarIkResult r =
        planar_inverse_kinematics(pp, planar_forward_kinematics(pp, q), with_seed(seed));
    ASSERT_GE(r.count, 1);
    EXPECT_LT((r.solutions[0].q_rad - seed).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(PlanarInverseKinematics, RejectsNonFiniteInput) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(planar_inverse_kinematics(pp, PlanarTask(0.5, nan, 0)), std::invalid_argument);
  EXPECT_THROW(
      planar_inverse_kinematics(pp, PlanarTask(0.5, 0.2, 0), with_seed(PlanarJoints(0, nan, 0))),
      std::invalid_argument);
  EXPECT_THROW(planar_inverse_kinematics(pp, PlanarTask(0.5, 0.2, 0), with_tolerance(-1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace puma
