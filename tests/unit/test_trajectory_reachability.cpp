// The scenario check: default task parameters are reachable, inside the joint limits and
// away from singularities; bad tasks are reported.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"
#include "puma560/planar/planar_inverse_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"
#include "puma560/trajectory/reachability.hpp"

namespace puma {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

ReachabilityOptions every(double dt_s) {
  ReachabilityOptions o;
  o.sample_period_s = dt_s;
  return o;
}

// A default task's report: reachable, meeting its margins on one IK branch: more than 10 deg
// from every joint limit, sigma_min (of the task's Jacobian, `sigma_min`) above 0.05, the
// Euler angles more than 15 deg from their singularity, IK residuals below 1e-9.
::testing::AssertionResult well_inside(const ReachabilityReport& r, double sigma_min) {
  const bool ok = r.reachable && meets(r) && r.branch_changes == 0 &&
                  r.min_limit_margin_rad > 10 * kDeg && sigma_min > 0.05 &&
                  r.min_euler_sin_beta > std::sin(15 * kDeg) && r.max_ik_residual < 1e-9;
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "sigma_min " << sigma_min << ", " << to_string(r);
}

TEST(TrajectoryReachability, DefaultPlanarTaskIsReachableInsideLimitsAndAwayFromSingularities) {
  const ReachabilityReport r = check_planar_task(default_model(), {}, every(0.002));
  EXPECT_TRUE(well_inside(r, r.min_sigma_min_planar));
  EXPECT_EQ(r.unreachable_count, 0);
  EXPECT_EQ(r.discontinuity_count, 0);
}

TEST(TrajectoryReachability, PlanarReportAgreesWithThePlanarInverseKinematics) {
  // Recompute the margins and sigma_min with lib/puma560/planar's IK (D.4)-(D.9), an algorithm
  // independent of the 6-DOF IK the checker uses.
  const PlanarTaskParameters params;
  const double dt = 0.01;
  const ReachabilityReport r = check_planar_task(default_model(), params, every(dt));
  const KinematicParameters p = kinematic_parameters(default_model(), params.tool_length_m);
  const PlanarParameters pp = planar_parameters(p);
  const PlanarTrajectory traj = make_planar_trajectory(params, pp.plane_y_m);
  PlanarIkOptions limits;
  limits.apply_joint_limits = true;
  double min_margin = 1e9, min_sigma = 1e9;
  for (int k = 0; k * dt <= traj.end_time_s + 1e-9; ++k) {
    const PlanarTask X = planar_task_sample(traj, std::min(k * dt, traj.end_time_s)).X;
    const PlanarIkResult ik = planar_inverse_kinematics(pp, X, limits);
    const PlanarIkSolution* up = nullptr;
    for (int i = 0; i < ik.count; ++i)
      if (ik.solutions[i].elbow == PlanarElbow::up) up = &ik.solutions[i];
    ASSERT_NE(up, nullptr) << k * dt;
    for (int j = 0; j < 3; ++j)
      min_margin = std::min(
          {min_margin, up->q_rad[j] - pp.lower_limit_rad[j], pp.upper_limit_rad[j] - up->q_rad[j]});
    const Eigen::MatrixXd J = planar_jacobian(pp, up->q_rad);
    min_sigma = std::min(min_sigma, singular_value_measures(J).sigma_min);
  }
  // Joints 1, 4, 6 sit at 0, well inside their limits, so the planar joints set the margin.
  EXPECT_NEAR(r.min_limit_margin_rad, min_margin, 1e-9);
  EXPECT_NEAR(r.min_sigma_min_planar, min_sigma, 1e-9);
}

TEST(TrajectoryReachability, DefaultSphereTaskIsReachableInsideLimitsAndAwayFromSingularities) {
  const ReachabilityReport r = check_sphere_task(default_model(), {}, every(0.002));
  EXPECT_TRUE(well_inside(r, r.min_sigma_min_J0E));
}

TEST(TrajectoryReachability, TaskOutOfReachIsReported) {
  PlanarTaskParameters far;
  far.centre_x_m = 1.5;
  const ReachabilityReport r = check_planar_task(default_model(), far, every(0.05));
  EXPECT_FALSE(r.reachable);
  EXPECT_FALSE(meets(r));
  EXPECT_EQ(r.unreachable_count, r.sample_count);
  EXPECT_NE(r.first_failure.find("unreachable"), std::string::npos) << r.first_failure;
}

TEST(TrajectoryReachability, JointLimitViolationIsReported) {
  // The default planar task needs theta3 up to about 200 deg; cap joint 3 at 190 deg.
  Model narrow = default_model();
  narrow.joints[2].upper_limit_rad = 190 * kDeg;
  const ReachabilityReport ok = check_planar_task(default_model(), {}, every(0.02));
  ASSERT_GT(ok.q_start_rad[2], 190 * kDeg);
  const ReachabilityReport r = check_planar_task(narrow, {}, every(0.02));
  EXPECT_FALSE(r.reachable);
  EXPECT_GT(r.unreachable_count, 0);
}

TEST(TrajectoryReachability, PathNearTheElbowSingularityFailsTheCriteria) {
  // A joint-space path to 0.5 deg short of the stretched arm, sampled as task poses.
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  const PlanarParameters pp = planar_parameters(p);
  const double theta3_stretched = planar_singular_theta3_rad(pp)[0];
  JointVector qa, qb;
  qa << 0, -1.2, 2.6, 0, 0.6, 0;
  qb << 0, -1.4, theta3_stretched + 0.5 * kDeg, 0, 0.6, 0;
  auto sampler = [&](double t) {
    TaskSample s;
    const Pose X = forward_kinematics(p, qa + t * (qb - qa));
    s.p_0E_m = X.translation();
    s.R_0E = X.linear();
    return s;
  };
  const ReachabilityReport r = check_reachability(p, sampler, 0.0, 1.0, every(0.01));
  EXPECT_TRUE(r.reachable) << to_string(r);
  const double sigma_end = singular_value_measures(geometric_jacobian(p, qb)).sigma_min;
  EXPECT_NEAR(r.min_sigma_min_J0E, sigma_end, 1e-9);
  EXPECT_LT(r.min_sigma_min_J0E, 0.02);
  EXPECT_FALSE(meets(r));
}

TEST(TrajectoryReachability, BranchJumpIsReportedAsADiscontinuity) {
  // Poses that jump between two configurations far apart in joint space.
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  JointVector qa, qb;
  qa << 0.1, -1.2, 2.6, 0.2, 0.6, 0.1;
  qb << 0.9, -0.5, 2.0, -0.6, 1.2, 0.8;
  auto sampler = [&](double t) {
    TaskSample s;
    const Pose X = forward_kinematics(p, t < 0.5 ? qa : qb);
    s.p_0E_m = X.translation();
    s.R_0E = X.linear();
    return s;
  };
  const ReachabilityReport r = check_reachability(p, sampler, 0.0, 1.0, every(0.1));
  EXPECT_FALSE(r.reachable);
  EXPECT_EQ(r.discontinuity_count, 1);
  EXPECT_NE(r.first_failure.find("joint step"), std::string::npos);
}

TEST(TrajectoryReachability, MarginIsTheDistanceToTheNearerLimitOfEachJoint) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  JointVector q;
  q << 0.2, p.lower_limit_rad[1] + 0.07, 2.6, p.upper_limit_rad[3] - 0.04, 0.6, 0.1;
  auto sampler = [&](double) {
    TaskSample s;
    const Pose X = forward_kinematics(p, q);
    s.p_0E_m = X.translation();
    s.R_0E = X.linear();
    return s;
  };
  ReachabilityOptions opt;
  opt.sample_period_s = 0.5;
  IkOptions seeded;
  seeded.seed_rad = q;
  opt.initial_branch = inverse_kinematics(p, forward_kinematics(p, q), seeded).solutions[0].branch;
  const ReachabilityReport r = check_reachability(p, sampler, 0.0, 1.0, opt);
  ASSERT_TRUE(r.reachable) << to_string(r);
  EXPECT_LT((r.q_start_rad - q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(r.min_limit_margin_per_joint_rad[1], 0.07, 1e-9);
  EXPECT_NEAR(r.min_limit_margin_per_joint_rad[3], 0.04, 1e-9);
  EXPECT_NEAR(r.min_limit_margin_rad, 0.04, 1e-9);
  EXPECT_EQ(r.min_limit_margin_joint, 4);
}

TEST(TrajectoryReachability, RejectsBadSampling) {
  const KinematicParameters p = kinematic_parameters(default_model());
  auto sampler = [](double) { return TaskSample{}; };
  EXPECT_THROW(check_reachability(p, sampler, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(check_reachability(p, sampler, 0.0, 1.0, every(0)), std::invalid_argument);
  PlanarTaskParameters bad;
  bad.radius_m = -1;
  EXPECT_THROW(check_planar_task(default_model(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace puma
