// The simulator in contact with the mass-damper-spring environment (1.84): a constant push
// settles at f = k_e delta, a pull releases the contact, onset and release are located
// inside a step, the impact conserves the normal momentum.
#include <cmath>

#include <gtest/gtest.h>

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/planar/planar_parameters.hpp"
#include "puma560/sim/simulate.hpp"
#include "support/contact_scene.hpp"

namespace puma {
namespace {

JointVector start_pose() { return test::contact_start_pose(); }

// A horizontal plane 1 mm below the tool point at the start pose.
SimulationModel scene(double gap_m = 1e-3) { return test::plane_below_start(gap_m); }

// Gravity compensation, joint damping and J^T F: the tool pushes with F_d(t) along the
// inward normal. Without joint stiffness the only equilibrium in contact is f = F_d.
class PushController final : public Controller {
 public:
  PushController(const DynamicModel& dm, double push_N, double pull_time_s, double pull_N)
      : dm_(dm), push_N_(push_N), pull_time_s_(pull_time_s), pull_N_(pull_N) {}
  JointVector torque(const ControllerInput& in) const override {
    const double F = in.t_s < pull_time_s_ ? push_N_ : pull_N_;
    const Matrix6 J = geometric_jacobian(dm_.kinematics, in.q_rad);
    const Eigen::Vector3d F_e = -F * Eigen::Vector3d::UnitZ();  // on the environment
    return gravity_torque(dm_, in.q_rad) + J.topRows<3>().transpose() * F_e - 10.0 * in.qd_rad_s;
  }

 private:
  const DynamicModel& dm_;
  double push_N_, pull_time_s_, pull_N_;
};

SimulationResult push(const SimulationModel& sm, double end_s, double pull_time_s, double pull_N,
                      Integrator integrator = Integrator::rk4) {
  const PushController ctl(sm.robot, 10.0, pull_time_s, pull_N);
  SimulationOptions o;
  o.end_time_s = end_s;
  o.step_s = 2e-4;
  o.log_interval_s = 1e-2;
  o.integrator = integrator;
  o.absolute_tolerance = o.relative_tolerance = 1e-9;
  InitialState x0;
  x0.q_rad = start_pose();
  return simulate(sm, ctl, x0, o);
}

TEST(SimContact, ConstantPushSettlesAtTheSpringForce) {
  const SimulationModel sm = scene();
  const SimulationResult r = push(sm, 6.0, 1e9, 0);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_FALSE(r.summary.contact_events.empty());
  EXPECT_TRUE(r.summary.contact_events.front().onset);
  const TraceSample& end = r.trace.back();
  const double k_e = sm.environment->stiffness.at(end.t_s);
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.contact_force_N, 10.0, 1e-3);
  EXPECT_NEAR(end.measured_force_N, 10.0, 1e-3);
  EXPECT_NEAR(end.penetration_m, 10.0 / k_e, 1e-6);
  EXPECT_NEAR(end.contact_force_N, k_e * end.penetration_m, 1e-3);
  EXPECT_LT(end.qd_rad_s.norm(), 1e-3);
}

TEST(SimContact, DisturbanceAndStiffnessChangeMoveTheEquilibrium) {
  // With f^p = 5 N the push still settles at f = F_d = 10 N, now with k_e delta = F_d - f^p;
  // after k_e 2000 -> 4000 N/m the penetration halves.
  SimulationModel sm = scene();
  sm.environment->disturbance = SquarePulse{1.0, 100.0, 5.0};
  sm.environment->stiffness.steps = {{7.0, 4000.0}};
  const SimulationResult r = push(sm, 12.0, 1e9, 0);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const TraceSample* before = nullptr;
  for (const TraceSample& s : r.trace)
    if (s.t_s < 7.0 - 1e-9) before = &s;  // a log at the edge itself sees the new k_e
  ASSERT_NE(before, nullptr);
  ASSERT_TRUE(before->in_contact);
  EXPECT_NEAR(before->contact_force_N, 10.0, 1e-3);
  EXPECT_NEAR(before->penetration_m, 5.0 / 2000.0, 1e-6);
  EXPECT_NEAR(before->measured_force_N, 5.0, 2e-3);
  const TraceSample& end = r.trace.back();
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.contact_force_N, 10.0, 1e-3);
  EXPECT_NEAR(end.penetration_m, 5.0 / 4000.0, 1e-6);
}

TEST(SimContact, PlanarArmWithLockedJointsPushesOnAnInclinedPlane) {
  // The planar task's setting: joints 1, 4, 6 locked at 0, a plane inclined by 20 degrees in
  // the arm plane, pushed along its normal.
  SimulationModel sm = scene();
  sm.free_joints = kPlanarFreeJoints;
  JointVector q0 = JointVector::Zero();
  q0(1) = -0.6;
  q0(2) = 0.8;
  q0(4) = 0.7;
  const double tilt = 20.0 * M_PI / 180.0;
  const Eigen::Vector3d n(-std::sin(tilt), 0, std::cos(tilt));
  PlaneSurface plane;
  plane.outward_normal_0 = n;
  plane.point_0_m = forward_kinematics(sm.robot.kinematics, q0).translation() - 1e-3 * n;
  sm.environment->surface = plane;
  const DynamicModel& dm = sm.robot;
  const FunctionController ctl([&dm, n](const ControllerInput& in) {
    const Matrix6 J = geometric_jacobian(dm.kinematics, in.q_rad);
    return (gravity_torque(dm, in.q_rad) + J.topRows<3>().transpose() * (-10.0 * n) -
            10.0 * in.qd_rad_s)
        .eval();
  });
  SimulationOptions o;
  o.end_time_s = 6;
  o.step_s = 2e-4;
  o.log_interval_s = 1e-2;
  InitialState x0;
  x0.q_rad = q0;
  const SimulationResult r = simulate(sm, ctl, x0, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const TraceSample& end = r.trace.back();
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.contact_force_N, 10.0, 1e-3);
  EXPECT_NEAR(end.penetration_m, 10.0 / 2000.0, 1e-6);
  for (int j : kLockedJointIndex) EXPECT_EQ(end.q_rad(j), 0.0);
  EXPECT_NEAR(end.p_0E_m.y(), plane.point_0_m.y(), 1e-12);  // stays in the arm plane
}

TEST(SimContact, AdaptiveIntegratorSettlesAtTheSameForce) {
  const SimulationModel sm = scene();
  const SimulationResult r = push(sm, 6.0, 1e9, 0, Integrator::dormand_prince);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const TraceSample& end = r.trace.back();
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.contact_force_N, 10.0, 1e-3);
  EXPECT_NEAR(end.penetration_m, 10.0 / 2000.0, 1e-6);
}

TEST(SimContact, OnsetIsLocatedInsideTheStep) {
  const SimulationModel sm = scene();
  const SimulationResult r = push(sm, 0.5, 1e9, 0);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_FALSE(r.summary.contact_events.empty());
  const ContactEvent& onset = r.summary.contact_events.front();
  EXPECT_TRUE(onset.onset);
  // The step is 2e-4 s; the event is placed to 1e-10 s, so the gap there is ~ speed * 1e-10.
  EXPECT_GT(onset.gap_m, 0.0);
  EXPECT_LT(onset.gap_m, 1e-9);
  EXPECT_GT(std::fmod(onset.t_s, 2e-4), 1e-9);  // not at a grid point by luck
  EXPECT_GT(onset.normal_speed_m_s, 0.0);       // moving into the surface
  for (const TraceSample& s : r.trace)
    if (s.t_s < onset.t_s) {
      EXPECT_FALSE(s.in_contact) << s.t_s;
    } else {
      EXPECT_TRUE(s.in_contact) << s.t_s;
    }
}

TEST(SimContact, ContactReleasesWhenPulled) {
  const SimulationModel sm = scene();
  const double pull_time = 3.0;
  const SimulationResult r = push(sm, 4.0, pull_time, -10.0);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_GE(r.summary.contact_events.size(), 2u);
  const ContactEvent& release = r.summary.contact_events.back();
  EXPECT_FALSE(release.onset);
  EXPECT_GE(release.t_s, pull_time);
  EXPECT_LT(release.t_s, pull_time + 0.3);  // the spring unloads in about a quarter period
  EXPECT_LE(release.force_N, 0.0);
  EXPECT_GT(release.force_N, -1e-3);  // located where f crosses 0
  const TraceSample& end = r.trace.back();
  EXPECT_FALSE(end.in_contact);
  EXPECT_EQ(end.contact_force_N, 0.0);
  EXPECT_EQ(end.measured_force_N, 0.0);
  EXPECT_LT(end.penetration_m, -1e-3);  // the tool has left the surface
  for (const TraceSample& s : r.trace)
    if (s.t_s > 1.0 && s.t_s < pull_time) {
      EXPECT_TRUE(s.in_contact) << s.t_s;
    }
}

TEST(SimContact, SphereContactForceIncludesTheCurvatureTerm) {
  // The same check on a sphere with tangential velocity: delta_dd has the -|v_t|^2 / r term.
  SimulationModel sm = scene();
  const JointVector q = start_pose();
  const Eigen::Vector3d p = forward_kinematics(sm.robot.kinematics, q).translation();
  SphereSurface sphere;
  sphere.radius_m = 0.2;
  sphere.centre_0_m = p - Eigen::Vector3d(0.1, -0.05, 0.17).normalized() * (0.2 - 2e-3);
  sm.environment->surface = sphere;
  JointVector qd, tau;
  qd << 0.4, 0.8, -0.6, 0.4, -0.5, 0.2;
  tau << 5, 40, 10, 1, 0.5, -0.2;
  const PlantRates pr = plant_rates(sm, 0.1, q, qd, 0, 0, true, tau);
  const Matrix6 J = geometric_jacobian(sm.robot.kinematics, q);
  const Eigen::Vector3d v = J.topRows<3>() * qd;
  const Eigen::Vector3d a =
      J.topRows<3>() * pr.qdd_rad_s2 + jdot_qdot(sm.robot.kinematics, q, qd).head<3>();
  const Penetration pen = penetration(sm.environment->surface, p, v, a);
  EXPECT_NEAR(pen.delta_m, 2e-3, 1e-12);
  EXPECT_LT(pen.curvature_term_m_s2, -1e-3);  // the term is exercised
  EXPECT_NEAR(pr.contact_force_N, contact_force_N(*sm.environment, 0.1, pen), 1e-9);
  ToolWrench F_e = ToolWrench::Zero();
  F_e.head<3>() = -pr.contact_force_N * pen.outward_normal_0;
  const JointVector Gamma = inverse_dynamics(sm.robot, q, qd, pr.qdd_rad_s2, F_e);
  EXPECT_LT((Gamma - tau).norm(), 1e-9 * (1 + tau.norm()));
}

TEST(SimContact, ASampledTorqueJumpThatPullsReleasesAtTheSampleInstant) {
  // A hard pull applied at a sample instant makes f jump below zero (through M_e delta_dd):
  // the contact releases exactly there, not one step later and not never.
  SimulationModel sm = scene();
  sm.environment->mass_kg = 50;  // comparable to the arm's reflected mass along the normal
  const PushController ctl(sm.robot, 10.0, 3.0, -400.0);
  const SimulationOptions o{.end_time_s = 3.05,
                            .step_s = 2e-4,
                            .controller_timing = ControllerTiming::sampled,
                            .sample_period_s = 1e-3,
                            .log_interval_s = 1e-2,
                            .max_joint_speed_rad_s = 1e3};
  const SimulationResult r = simulate(sm, ctl, {.q_rad = start_pose()}, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_GE(r.summary.contact_events.size(), 2u);
  const ContactEvent& release = r.summary.contact_events.back();
  EXPECT_FALSE(release.onset);
  EXPECT_NEAR(release.t_s, 3.0, 1e-12);
  EXPECT_LT(release.force_N, -1.0);
  EXPECT_FALSE(r.trace.back().in_contact);
}

TEST(SimContact, PenetrationBeyondItsBoundIsReportedAsDiverged) {
  // 1000 N against k_e = 2000 N/m would settle 0.5 m deep: past the 0.05 m bound.
  const SimulationModel sm = scene();
  const PushController ctl(sm.robot, 1000.0, 1e9, 0);
  const SimulationOptions o{.end_time_s = 2, .step_s = 2e-4, .max_joint_speed_rad_s = 1e3};
  const SimulationResult r = simulate(sm, ctl, {.q_rad = start_pose()}, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::diverged) << r.summary.message;
  EXPECT_NE(r.summary.quantity.find("penetration"), std::string::npos) << r.summary.quantity;
  EXPECT_GT(r.summary.value, 0.05);
  EXPECT_LT(r.summary.value, 0.051);  // stopped at the first step past the bound
  EXPECT_GT(r.summary.end_time_s, 0.0);
  EXPECT_LT(r.summary.end_time_s, 1.0);
}

TEST(SimContact, ImpactConservesTheNormalMomentumAndLosesEnergy) {
  SimulationModel sm = scene();
  const JointVector q = start_pose();
  JointVector qd;
  qd << 0.1, 0.3, -0.2, 0.4, -0.5, 0.2;
  const double x_d = 0.05;  // the environment mass moving into the material
  const JointVector qd_plus = impact_rates(sm, q, qd, x_d);
  const Matrix6 A = joint_space_inertia(sm.robot, q);
  const Matrix6 J = geometric_jacobian(sm.robot.kinematics, q);
  const JointVector Jd = -(J.topRows<3>().transpose() * Eigen::Vector3d::UnitZ());
  const double M_e = sm.environment->mass_kg;
  // Generalised momentum of robot + environment mass, before and after.
  const JointVector before = A * qd + Jd * (M_e * x_d);
  const JointVector after = A * qd_plus + Jd * (M_e * Jd.dot(qd_plus));
  EXPECT_LT((before - after).norm(), 1e-10 * before.norm());
  const double E_before = 0.5 * qd.dot(A * qd) + 0.5 * M_e * x_d * x_d;
  const double E_after = 0.5 * qd_plus.dot(A * qd_plus) + 0.5 * M_e * std::pow(Jd.dot(qd_plus), 2);
  EXPECT_LT(E_after, E_before);
}

TEST(SimContact, ContactForceSatisfiesTheEnvironmentEquation) {
  // In contact, the f the plant returns is (1.84) evaluated with the delta_ddot implied by q_dd:
  // check against the Penetration of environment/ with a = J_v q_dd + (J_dot q_dot)_v.
  SimulationModel sm = scene(-2e-3);  // tool 2 mm inside the material
  const JointVector q = start_pose();
  JointVector qd, tau;
  qd << 0.1, 0.3, -0.2, 0.4, -0.5, 0.2;
  tau << 5, 40, 10, 1, 0.5, -0.2;
  const PlantRates pr = plant_rates(sm, 0.1, q, qd, 0, 0, true, tau);
  const Matrix6 J = geometric_jacobian(sm.robot.kinematics, q);
  const Eigen::Vector3d a =
      J.topRows<3>() * pr.qdd_rad_s2 + jdot_qdot(sm.robot.kinematics, q, qd).head<3>();
  const Eigen::Vector3d p = forward_kinematics(sm.robot.kinematics, q).translation();
  const Penetration pen = penetration(sm.environment->surface, p, J.topRows<3>() * qd, a);
  EXPECT_NEAR(pen.delta_m, 2e-3, 1e-12);
  EXPECT_NEAR(pr.contact_force_N, contact_force_N(*sm.environment, 0.1, pen), 1e-9);
  // And the robot equation: A q_dd + H = Gamma - J^T F_e with F_e = -f n on the environment.
  ToolWrench F_e = ToolWrench::Zero();
  F_e.head<3>() = -pr.contact_force_N * Eigen::Vector3d::UnitZ();
  const JointVector Gamma = inverse_dynamics(sm.robot, q, qd, pr.qdd_rad_s2, F_e);
  EXPECT_LT((Gamma - tau).norm(), 1e-9 * (1 + tau.norm()));
}

}  // namespace
}  // namespace puma
