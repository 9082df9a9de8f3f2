// The planar task trajectory of §3.3, (3.1)-(3.16) made consistent (proofs/trajectories.md).
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/task_sample_checks.hpp"

#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/trajectory/planar_task.hpp"
#include "support/error_message.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPlaneY = 0.1501;  // d2 + d3 of the default model (SPEC.md)

using puma::testing::euler_rate_is_central_difference;
using puma::testing::rates_are_central_differences;
using puma::testing::times_away_from_switches;

PlanarTrajectory with_dwell(double dwell_s) {
  PlanarTaskParameters p;
  p.contact_dwell_s = dwell_s;
  return make_planar_trajectory(p, kPlaneY);
}

// The semicircle's alpha profile, then the sliding r profile.
std::vector<double> switching_times(const PlanarTrajectory& t) {
  return puma::testing::two_phase_switching_times(t.alpha, t.contact_time_s, t.r, t.sliding_start_s,
                                                  t.end_time_s);
}

TEST(TrajectoryPlanarTask, VelocitiesAndAccelerationsAreFiniteDifferencesIncludingAngular) {
  for (double dwell : {0.0, 0.5}) {
    const PlanarTrajectory traj = with_dwell(dwell);
    const double h = 1e-5;
    for (double t : times_away_from_switches(switching_times(traj), traj.end_time_s, h, 400, 501)) {
      const PlanarTaskSample s = planar_task_sample(traj, t);
      const PlanarTaskSample sp = planar_task_sample(traj, t + h),
                             sm = planar_task_sample(traj, t - h);
      EXPECT_LT(((sp.X - sm.X) / (2 * h) - s.Xd).cwiseAbs().maxCoeff(), 1e-8) << t;
      EXPECT_LT(((sp.Xd - sm.Xd) / (2 * h) - s.Xdd).cwiseAbs().maxCoeff(), 1e-7) << t;
      const TaskSample &c = s.cartesian, &cp = sp.cartesian, &cm = sm.cartesian;
      EXPECT_TRUE(rates_are_central_differences(c, cp, cm, h)) << t;
      ASSERT_TRUE(c.euler_defined);
      EXPECT_TRUE(euler_rate_is_central_difference(c, cp, cm, h, 1e-8)) << t;
      EXPECT_LT((rotation_from_euler_zyz(c.euler) - c.R_0E).cwiseAbs().maxCoeff(), 1e-14);
    }
  }
}

TEST(TrajectoryPlanarTask, SemicircleEndsAtRestWhereTheSlidingStartsWithTheSameOrientation) {
  const PlanarTrajectory traj = with_dwell(0.0);
  const PlanarTaskSample end_free = planar_task_sample(traj, traj.contact_time_s - 1e-12);
  const PlanarTaskSample start_slide = planar_task_sample(traj, traj.contact_time_s);
  EXPECT_EQ(end_free.cartesian.phase, TaskPhase::free_motion);
  EXPECT_EQ(start_slide.cartesian.phase, TaskPhase::contact);
  EXPECT_LT((end_free.X - start_slide.X).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(end_free.Xd.cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(start_slide.Xd.cwiseAbs().maxCoeff(), 1e-15);
  // Both at A, the end of the diameter at r = rho.
  const ContactPlane plane = planar_contact_plane(traj);
  EXPECT_LT((end_free.cartesian.p_0E_m - plane.point_0_m).norm(), 1e-10);
}

TEST(TrajectoryPlanarTask, FreeMotionStartsAndEndsAtRestAndContactBeginsWithZeroNormalVelocity) {
  const PlanarTrajectory traj = with_dwell(0.0);
  const ContactPlane plane = planar_contact_plane(traj);
  for (double t : {-1.0, 0.0, traj.contact_time_s - 1e-12, traj.contact_time_s}) {
    const PlanarTaskSample s = planar_task_sample(traj, t);
    EXPECT_LT(s.Xd.cwiseAbs().maxCoeff(), 1e-10) << t;
    EXPECT_NEAR(s.cartesian.v_0E_m_s.dot(plane.normal_0), 0.0, 1e-12) << t;
  }
  // Approaching A the normal velocity goes to zero linearly (bang-bang deceleration).
  const double dt = 1e-3;
  const double vn =
      planar_task_sample(traj, traj.contact_time_s - dt).cartesian.v_0E_m_s.dot(plane.normal_0);
  EXPECT_LT(vn, 0.0);  // moving towards the plane
  EXPECT_LT(std::abs(vn), 1e-3);
}

TEST(TrajectoryPlanarTask, PositionAndVelocityAreContinuousAtEveryPhaseBoundary) {
  for (double dwell : {0.0, 0.7}) {
    const PlanarTrajectory traj = with_dwell(dwell);
    for (double ts : switching_times(traj)) {
      const PlanarTaskSample l = planar_task_sample(traj, ts - 1e-9),
                             r = planar_task_sample(traj, ts + 1e-9);
      EXPECT_LT((l.X - r.X).cwiseAbs().maxCoeff(), 1e-8) << ts;
      EXPECT_LT((l.Xd - r.Xd).cwiseAbs().maxCoeff(), 1e-8) << ts;
    }
  }
}

TEST(TrajectoryPlanarTask, AccelerationsStayWithinTheBangBangBounds) {
  const PlanarTrajectory traj = with_dwell(0.3);
  const PlanarTaskParameters& p = traj.params;
  const double a_alpha = std::abs(traj.alpha.acceleration),
               v_alpha = std::abs(traj.alpha.cruise_rate);
  EXPECT_NEAR(v_alpha, kPi / (p.free_duration_s - p.free_acceleration_time_s), 1e-14);
  const double a_r = std::abs(traj.r.acceleration);
  for (int i_t = 0; - 0.1 + i_t * 1e-3 < traj.end_time_s + 0.1; ++i_t) {
    const double t = -0.1 + i_t * 1e-3;
    const PlanarTaskSample s = planar_task_sample(traj, t);
    if (s.cartesian.phase == TaskPhase::free_motion) {
      // |p_ddot| <= rho (alpha_dot^2 + |alpha_ddot|), |phi_ddot| = |alpha_ddot| / 2.
      EXPECT_LE(s.Xdd.head<2>().norm(), p.radius_m * (v_alpha * v_alpha + a_alpha) * (1 + 1e-12));
      EXPECT_LE(std::abs(s.Xdd[2]), 0.5 * a_alpha * (1 + 1e-12));
      EXPECT_LE(std::abs(s.Xd[2]), 0.5 * v_alpha * (1 + 1e-12));
    } else {
      EXPECT_LE(s.Xdd.head<2>().norm(), a_r * (1 + 1e-12));
      EXPECT_EQ(s.Xdd[2], 0.0);
    }
  }
}

TEST(TrajectoryPlanarTask, PathRunsClockwiseOnTheSemicircleFromBToAThenOnThePlane) {
  const PlanarTrajectory traj = with_dwell(0.0);
  const PlanarTaskParameters& p = traj.params;
  const ContactPlane plane = planar_contact_plane(traj);
  const Eigen::Vector3d O(p.centre_x_m, kPlaneY, p.centre_z_m);
  const Eigen::Vector3d B = O - p.radius_m * plane.tangent_0;
  EXPECT_LT((planar_task_sample(traj, 0).cartesian.p_0E_m - B).norm(), 1e-14);
  double previous_angle = std::numeric_limits<double>::infinity();
  for (int i_t = 0; i_t * 0.01 <= traj.end_time_s; ++i_t) {
    const double t = i_t * 0.01;
    const Eigen::Vector3d pE = planar_task_sample(traj, t).cartesian.p_0E_m;
    EXPECT_NEAR(pE.y(), kPlaneY, 1e-15);
    const double height = (pE - plane.point_0_m).dot(plane.normal_0);
    if (t < traj.contact_time_s) {
      EXPECT_NEAR((pE - O).norm(), p.radius_m, 1e-14);
      EXPECT_GE(height, -1e-14);  // free motion stays on the free side of the plane
      // Polar angle about O, unwrapped from beta0 + pi: never increases (clockwise).
      const Eigen::Vector3d d = pE - O;
      double angle = std::atan2(d.z(), d.x());
      while (angle < p.plane_angle_rad - 1e-9) angle += 2 * kPi;
      EXPECT_LE(angle, previous_angle + 1e-12);
      previous_angle = angle;
    } else {
      EXPECT_NEAR(height, 0.0, 1e-14);  // on the inclined plane
    }
  }
  EXPECT_NEAR((planar_task_sample(traj, traj.end_time_s).cartesian.p_0E_m - O).dot(plane.tangent_0),
              p.sliding_end_r_m, 1e-14);
}

TEST(TrajectoryPlanarTask, OrientationFollowsEq32AndTheToolIsAlongTheInwardNormalInContact) {
  const PlanarTrajectory traj = with_dwell(0.2);
  const PlanarTaskParameters& p = traj.params;
  const ContactPlane plane = planar_contact_plane(traj);
  for (int i_t = 0; i_t * 0.01 <= traj.end_time_s; ++i_t) {
    const double t = i_t * 0.01;
    const PlanarTaskSample s = planar_task_sample(traj, t);
    const Eigen::Vector3d zE = s.cartesian.R_0E.col(2);
    // The planar angle is the rotation about y0: R = RotY(phi), z_E = (sin phi, 0, cos phi).
    EXPECT_NEAR(zE.x(), std::sin(s.X[2]), 1e-15);
    EXPECT_NEAR(zE.z(), std::cos(s.X[2]), 1e-15);
    const double beta = std::atan2(zE.z(), zE.x());  // polar angle of the tool axis
    if (s.cartesian.phase == TaskPhase::free_motion) {
      double alpha = std::atan2(s.X[1] - p.centre_z_m, s.X[0] - p.centre_x_m);
      while (alpha < p.plane_angle_rad - 1e-9) alpha += 2 * kPi;  // alpha in [beta0, beta0 + pi]
      EXPECT_NEAR(std::remainder(beta - 0.5 * (alpha + p.plane_angle_rad - kPi), 2 * kPi), 0.0,
                  1e-12);  // (3.2)
    } else {
      EXPECT_LT((zE + plane.normal_0).norm(), 1e-15);
      EXPECT_NEAR(std::remainder(beta - (p.plane_angle_rad - kPi / 2), 2 * kPi), 0.0,
                  1e-14);  // (3.14)
    }
    EXPECT_LT((s.cartesian.surface_normal_0 - plane.normal_0).norm(), 1e-15);
  }
}

TEST(TrajectoryPlanarTask, DwellHoldsTheToolAtRestAtA) {
  const PlanarTrajectory traj = with_dwell(0.8);
  const ContactPlane plane = planar_contact_plane(traj);
  for (int i_t = 0; traj.contact_time_s + i_t * 0.05 <= traj.sliding_start_s; ++i_t) {
    const double t = traj.contact_time_s + i_t * 0.05;
    const PlanarTaskSample s = planar_task_sample(traj, t);
    EXPECT_EQ(s.cartesian.phase, TaskPhase::contact);
    EXPECT_LT((s.cartesian.p_0E_m - plane.point_0_m).norm(), 1e-15);
    EXPECT_EQ(s.Xd.cwiseAbs().maxCoeff(), 0.0);
  }
}

::testing::AssertionResult rejected_naming(const PlanarTaskParameters& p,
                                           const std::string& field) {
  return testing::throws_naming<std::invalid_argument>([&] { make_planar_trajectory(p, kPlaneY); },
                                                       field);
}

TEST(TrajectoryPlanarTask, BadParametersAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](auto change) {
    PlanarTaskParameters p;
    change(p);
    return p;
  };
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.radius_m = 0; }), "radius_m"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.tool_length_m = -0.1; }), "tool_length_m"));
  EXPECT_TRUE(rejected_naming(with([=](auto& p) { p.centre_x_m = nan; }), "centre_x_m"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.free_duration_s = 0; }), "free_duration_s"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.free_acceleration_time_s = 2.0; }),
                              "free_acceleration_time_s"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.sliding_acceleration_time_s = 0; }),
                              "sliding_acceleration_time_s"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.contact_dwell_s = -1; }), "contact_dwell_s"));
  EXPECT_TRUE(rejected_naming(with([](auto& p) { p.plane_angle_rad = 4.0; }), "plane_angle_rad"));
  EXPECT_TRUE(rejected_naming(with([=](auto& p) { p.sliding_end_r_m = nan; }), "sliding_end_r_m"));
  EXPECT_THROW(make_planar_trajectory({}, nan), std::invalid_argument);
  // The whole message: the struct, the field, what it must be, the value it got.
  EXPECT_EQ(testing::error_message<std::invalid_argument>(
                [&] { make_planar_trajectory(with([](auto& p) { p.radius_m = -0.1; }), kPlaneY); }),
            "planar task parameters: radius_m must be finite and > 0 (got -0.100000)");
  EXPECT_EQ(testing::error_message<std::invalid_argument>([&] {
              make_planar_trajectory(with([](auto& p) {
                                       p.free_duration_s = 3;
                                       p.free_acceleration_time_s = 2;
                                     }),
                                     kPlaneY);
            }),
            "planar task parameters: free_acceleration_time_s must be in (0, free_duration_s / 2] "
            "= (0, 1.500000] (got 2.000000)");
}

}  // namespace
}  // namespace puma
