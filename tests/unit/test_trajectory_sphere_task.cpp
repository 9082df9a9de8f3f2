// The 3-D task trajectory of §3.4: free approach, then the spherical path (3.54)-(3.55).
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/task_sample_checks.hpp"

#include "puma560/trajectory/sphere_task.hpp"
#include "support/error_message.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;

using puma::testing::euler_rate_is_central_difference;
using puma::testing::rates_are_central_differences;
using puma::testing::times_away_from_switches;

// The straight approach's profile, then the (u, v) path's (both share one time law).
std::vector<double> switching_times(const SphereTrajectory& t) {
  return puma::testing::two_phase_switching_times(t.approach, t.contact_time_s, t.u, t.path_start_s,
                                                  t.end_time_s);
}

SphereTrajectory default_with_dwell(double dwell) {
  SphereTaskParameters p;
  p.contact_dwell_s = dwell;
  return make_sphere_trajectory(p);
}

TEST(TrajectorySphereTask, VelocitiesAndAccelerationsAreFiniteDifferencesIncludingAngular) {
  for (double dwell : {0.0, 0.4}) {
    const SphereTrajectory traj = default_with_dwell(dwell);
    const double h = 1e-5;
    for (double t : times_away_from_switches(switching_times(traj), traj.end_time_s, h, 400, 601)) {
      const TaskSample c = sphere_task_sample(traj, t), cp = sphere_task_sample(traj, t + h),
                       cm = sphere_task_sample(traj, t - h);
      EXPECT_TRUE(rates_are_central_differences(c, cp, cm, h)) << t;
      EXPECT_LT((c.R_0E.transpose() * c.R_0E - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                1e-14);
      // Euler angles (canonical, no wrap on the default path) and their derivatives.
      ASSERT_TRUE(c.euler_defined && cp.euler_defined && cm.euler_defined) << t;
      EXPECT_TRUE(euler_rate_is_central_difference(c, cp, cm, h, 1e-7)) << t;
      EXPECT_LT(
          ((cp.euler_rate_rad_s - cm.euler_rate_rad_s) / (2 * h) - c.euler_acceleration_rad_s2)
              .cwiseAbs()
              .maxCoeff(),
          1e-6)
          << t;
    }
  }
}

TEST(TrajectorySphereTask, ContactPathLiesOnTheSphereWithTheToolAlongTheInwardNormal) {
  const SphereTrajectory traj = default_with_dwell(0.0);
  const SphereTaskParameters& p = traj.params;
  for (int i_t = 0; traj.contact_time_s + i_t * 0.01 <= traj.end_time_s + 0.5; ++i_t) {
    const double t = traj.contact_time_s + i_t * 0.01;
    const TaskSample s = sphere_task_sample(traj, t);
    EXPECT_EQ(s.phase, TaskPhase::contact);
    const Eigen::Vector3d d = s.p_0E_m - p.sphere_centre_0_m;
    EXPECT_NEAR(d.norm(), p.sphere_radius_m, 1e-14);
    EXPECT_LT((s.R_0E.col(2) + d / d.norm()).norm(), 1e-14);  // z_E = -n
    EXPECT_LT((s.surface_normal_0 - d / d.norm()).norm(), 1e-14);
    EXPECT_NEAR(s.v_0E_m_s.dot(d), 0.0, 1e-14);  // tangent to the sphere
  }
}

TEST(TrajectorySphereTask, Eq355EulerAnglesAreTheCanonicalTriple) {
  // (v, u + pi, v) and (v + pi, pi - u, v + pi) are the same rotation; the samples carry
  // the canonical one (beta in (0, pi)) with rates (v_dot, -u_dot, v_dot).
  const SphereTrajectory traj = default_with_dwell(0.0);
  for (int i_t = 0; traj.path_start_s + 0.013 + i_t * 0.1 < traj.end_time_s; ++i_t) {
    const double t = traj.path_start_s + 0.013 + i_t * 0.1;
    const TaskSample s = sphere_task_sample(traj, t);
    const ProfileSample u = evaluate(traj.u, t), v = evaluate(traj.v, t);
    EXPECT_LT((rotation_from_euler_zyz({v.s, u.s + kPi, v.s}) - s.R_0E).cwiseAbs().maxCoeff(),
              1e-14);
    EXPECT_NEAR(std::remainder(s.euler.alpha_rad - (v.s + kPi), 2 * kPi), 0.0, 1e-12);
    EXPECT_NEAR(s.euler.beta_rad, kPi - u.s, 1e-12);
    EXPECT_NEAR(std::remainder(s.euler.gamma_rad - (v.s + kPi), 2 * kPi), 0.0, 1e-12);
    EXPECT_NEAR(s.euler_rate_rad_s[0], v.s_dot, 1e-12);
    EXPECT_NEAR(s.euler_rate_rad_s[1], -u.s_dot, 1e-12);
    EXPECT_NEAR(s.euler_rate_rad_s[2], v.s_dot, 1e-12);
    EXPECT_GE(std::sin(s.euler.beta_rad), std::sin(traj.params.euler_margin_rad) - 1e-15);
  }
}

TEST(TrajectorySphereTask, ApproachEndsAtRestAtThePoseWhereThePathStarts) {
  const SphereTrajectory traj = default_with_dwell(0.0);
  const TaskSample end = sphere_task_sample(traj, traj.contact_time_s - 1e-12);
  const TaskSample start = sphere_task_sample(traj, traj.contact_time_s);
  EXPECT_LT((end.p_0E_m - start.p_0E_m).norm(), 1e-12);
  EXPECT_LT((end.R_0E - start.R_0E).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(end.twist_0E().cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(start.twist_0E().cwiseAbs().maxCoeff(), 1e-15);
  // And starts at rest at the given start pose.
  const TaskSample t0 = sphere_task_sample(traj, 0.0);
  EXPECT_LT((t0.p_0E_m - traj.params.approach_start_0_m).norm(), 1e-15);
  EXPECT_LT((t0.R_0E - rotation_from_euler_zyz(traj.params.approach_start_orientation))
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
  EXPECT_EQ(t0.twist_0E().cwiseAbs().maxCoeff(), 0.0);
}

TEST(TrajectorySphereTask, PositionAndVelocityAreContinuousAtEveryPhaseBoundary) {
  for (double dwell : {0.0, 0.4}) {
    const SphereTrajectory traj = default_with_dwell(dwell);
    for (double ts : switching_times(traj)) {
      const TaskSample l = sphere_task_sample(traj, ts - 1e-9),
                       r = sphere_task_sample(traj, ts + 1e-9);
      EXPECT_LT((l.p_0E_m - r.p_0E_m).norm(), 1e-8) << ts;
      EXPECT_LT((l.R_0E - r.R_0E).cwiseAbs().maxCoeff(), 1e-8) << ts;
      EXPECT_LT((l.twist_0E() - r.twist_0E()).cwiseAbs().maxCoeff(), 1e-8) << ts;
    }
  }
}

TEST(TrajectorySphereTask, ApproachStaysOutsideTheSphereAndTurnsAboutOneAxis) {
  const SphereTrajectory traj = default_with_dwell(0.0);
  const SphereTaskParameters& p = traj.params;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  for (int i_t = 0; i_t * 0.01 < traj.contact_time_s; ++i_t) {
    const double t = i_t * 0.01;
    const TaskSample s = sphere_task_sample(traj, t);
    EXPECT_GE((s.p_0E_m - p.sphere_centre_0_m).norm(), p.sphere_radius_m - 1e-12);
    if (s.w_0E_rad_s.norm() > 1e-6) {
      if (axis.isZero()) axis = s.w_0E_rad_s.normalized();
      EXPECT_LT((s.w_0E_rad_s.normalized() - axis).norm(), 1e-12);
    }
  }
  EXPECT_GT(traj.approach_angle_rad, 0.1);  // the default exercises the rotation
}

::testing::AssertionResult rejected_naming(const SphereTaskParameters& p,
                                           const std::string& field) {
  return testing::throws_naming<std::invalid_argument>([&] { make_sphere_trajectory(p); }, field);
}

TEST(TrajectorySphereTask, BadParametersAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](auto change) {
    SphereTaskParameters p;
    change(p);
    return p;
  };
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.sphere_radius_m = -0.1; }), "sphere_radius_m"));
  EXPECT_TRUE(rejected_naming(with([=](auto& p) { p.sphere_centre_0_m.y() = nan; }),
                              "sphere_centre_0_m[1]"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.u_start_rad = 0.05; }),
                              "u_start_rad"));  // near the pole
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.u_end_rad = kPi - 0.01; }),
                              "u_end_rad"));  // near the other pole
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.path_acceleration_time_s = 4.0; }),
                              "path_acceleration_time_s"));
  EXPECT_TRUE(
      rejected_naming(with([](auto& p) { p.approach_duration_s = 0; }), "approach_duration_s"));
  EXPECT_TRUE(rejected_naming(with([=](auto& p) { p.approach_start_orientation.beta_rad = nan; }),
                              "beta_rad"));
  // A start point behind the tangent plane: the straight approach would cross the sphere.
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.approach_start_0_m = p.sphere_centre_0_m; }),
                              "approach_start_0_m"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.euler_margin_rad = 0; }), "euler_margin_rad"));
  EXPECT_EQ(testing::error_message<std::invalid_argument>(
                [&] { make_sphere_trajectory(with([](auto& p) { p.sphere_radius_m = -0.1; })); }),
            "sphere task parameters: sphere_radius_m must be finite and > 0 (got -0.100000)");
}

}  // namespace
}  // namespace puma
