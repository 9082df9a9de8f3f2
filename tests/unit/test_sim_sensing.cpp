// The two readings of the thesis' environment (§1.4) and where its disturbance enters
// (SPEC.md, "Force sensing" and "The force disturbance"):
//  - the rigid surface: f = k_e delta, nothing moves, no impact;
//  - (1.85) with the environment mass moving: the sensor reads M_e x_dd + B_e x_d + k_e x,
//    which depends on the acceleration (the simulator closes that loop exactly);
//  - the square pulse as an output disturbance of the force loop (added to the reading) or as
//    f^p on the environment;
// and the simulator's rules that make a run independent of rounding: a start on the surface
// is not a touch, and fixed steps end on the controller's switching instants.
#include <cmath>

#include <gtest/gtest.h>

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/sim/simulate.hpp"
#include "support/contact_scene.hpp"

namespace puma {
namespace {

JointVector start_pose() { return test::contact_start_pose(); }

SimulationModel scene(EnvironmentDynamics dynamics, double gap_m = 1e-3) {
  return test::plane_below_start(gap_m, dynamics);
}

// Gravity compensation, joint damping, a push F_d along the inward normal and a
// proportional force feedback k_F (F_d - F_measured): affine in the measured force, like
// the hybrid laws.
class ForceFeedbackPush final : public Controller {
 public:
  ForceFeedbackPush(const DynamicModel& dm, double push_N, double k_F)
      : dm_(dm), push_N_(push_N), k_F_(k_F) {}
  JointVector torque(const ControllerInput& in) const override {
    const double F = push_N_ + k_F_ * (push_N_ - in.measured_force_N);
    const Matrix6 J = geometric_jacobian(dm_.kinematics, in.q_rad);
    const Eigen::Vector3d F_e = -F * Eigen::Vector3d::UnitZ();  // on the environment
    return gravity_torque(dm_, in.q_rad) + J.topRows<3>().transpose() * F_e - 10.0 * in.qd_rad_s;
  }

 private:
  const DynamicModel& dm_;
  double push_N_, k_F_;
};

SimulationOptions options(double end_s, double log_s = 1e-2) {
  SimulationOptions o;
  o.end_time_s = end_s;
  o.step_s = 2e-4;
  o.log_interval_s = log_s;
  return o;
}

InitialState at_start() {
  InitialState x0;
  x0.q_rad = start_pose();
  return x0;
}

TEST(RigidSurface, ContactForceIsTheSpringOfThePenetrationOnly) {
  EnvironmentParameters env;
  env.dynamics = EnvironmentDynamics::rigid_surface;
  Penetration pen;
  pen.delta_m = 0.005;
  pen.delta_dot_m_s = 0.2;    // B_e would add 0.2 N
  pen.delta_ddot_m_s2 = 1.0;  // M_e would add 0.3 N
  EXPECT_DOUBLE_EQ(contact_force_N(env, 0.0, pen), 2000.0 * 0.005);
  env.dynamics = EnvironmentDynamics::mass_damper_spring;
  EXPECT_DOUBLE_EQ(contact_force_N(env, 0.0, pen), 0.3 * 1.0 + 1.0 * 0.2 + 2000.0 * 0.005);
}

TEST(RigidSurface, APushSettlesAtTheSpringForceWithoutMovingTheEnvironment) {
  const SimulationModel sm = scene(EnvironmentDynamics::rigid_surface);
  const ForceFeedbackPush ctl(sm.robot, 10.0, 0.0);
  const SimulationResult r = simulate(sm, ctl, at_start(), options(6.0));
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_EQ(r.summary.contact_events.size(), 1u);
  const TraceSample& end = r.trace.back();
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.penetration_m, 10.0 / 2000.0, 1e-6);
  EXPECT_NEAR(end.contact_force_N, 10.0, 2e-3);
  EXPECT_NEAR(end.measured_force_N, 2000.0 * end.penetration_m, 1e-9);
  // No environment mass: no impact, the joint rates are continuous through the onset.
  for (const TraceSample& s : r.trace) EXPECT_LT(std::abs(s.environment_displacement_m), 0.05);
}

TEST(RigidSurface, AnInteractionForceSensorOnARigidSurfaceIsRejected) {
  EnvironmentParameters env;
  env.dynamics = EnvironmentDynamics::rigid_surface;
  env.sensor = ForceSensor::interaction_force;
  EXPECT_THROW(validate(env), std::invalid_argument);
}

TEST(ForceDisturbance, AnOutputDisturbanceReachesTheMeasuredForceUnattenuated) {
  // Open force loop (k_F = 0): the tool pushes 10 N whatever the sensor says, so the reading
  // during the pulse is k_e delta + 5 N exactly and the physical force does not change.
  SimulationModel sm = scene(EnvironmentDynamics::rigid_surface);
  sm.environment->disturbance = SquarePulse{3.0, 1.0, 5.0};
  sm.environment->disturbance_input = DisturbanceInput::measured_force;
  const ForceFeedbackPush ctl(sm.robot, 10.0, 0.0);
  const SimulationResult r = simulate(sm, ctl, at_start(), options(5.0));
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  int inside = 0;
  for (const TraceSample& s : r.trace) {
    if (!s.in_contact || s.t_s < 2.0) continue;
    const double pulse = (s.t_s >= 3.0 && s.t_s < 4.0) ? 5.0 : 0.0;
    EXPECT_NEAR(s.measured_force_N - 2000.0 * s.penetration_m, pulse, 1e-9) << s.t_s;
    EXPECT_NEAR(s.contact_force_N, 10.0, 2e-2) << s.t_s;
    inside += pulse > 0;
  }
  EXPECT_GT(inside, 90);
}

TEST(ForceDisturbance, TheForceLoopActsOnAnOutputDisturbanceButNotOnAnEnvironmentOne) {
  // With feedback (k_F = 5) an output disturbance d makes the loop push less: the physical
  // force settles at F_d - k_F d / (1 + k_F); as f^p on a rigid surface it adds to the
  // reaction and the reading k_e delta settles back at F_d minus f^p.
  for (DisturbanceInput input : {DisturbanceInput::measured_force, DisturbanceInput::environment}) {
    SimulationModel sm = scene(EnvironmentDynamics::rigid_surface);
    sm.environment->disturbance = SquarePulse{2.0, 100.0, 6.0};
    sm.environment->disturbance_input = input;
    const double k_F = 5.0;
    const ForceFeedbackPush ctl(sm.robot, 10.0, k_F);
    const SimulationResult r = simulate(sm, ctl, at_start(), options(6.0));
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    const TraceSample& end = r.trace.back();
    ASSERT_TRUE(end.in_contact);
    if (input == DisturbanceInput::measured_force) {
      EXPECT_NEAR(end.contact_force_N, 10.0 - k_F * 6.0 / (1 + k_F), 1e-3);
      EXPECT_NEAR(end.measured_force_N, end.contact_force_N + 6.0, 1e-6);
    } else {
      // Balance on the tool: push 10 + k_F (10 - k_e delta) = reaction k_e delta + 6.
      const double spring = (10.0 + k_F * 10.0 - 6.0) / (1 + k_F);
      EXPECT_NEAR(end.measured_force_N, spring, 1e-3);
      EXPECT_NEAR(end.contact_force_N, spring + 6.0, 1e-3);
    }
  }
}

TEST(InteractionForceSensor, ReadsTheEnvironmentEquationWithItsAcceleration) {
  // (1.85): the reading is M_e x_dd + B_e x_d + k_e x, checked against a central finite
  // difference of the logged penetration (an oracle independent of the loop solution), during
  // the transient after the touch when M_e x_dd is not negligible.
  SimulationModel sm = scene(EnvironmentDynamics::mass_damper_spring);
  sm.environment->sensor = ForceSensor::interaction_force;
  sm.environment->contact = ContactLaw::bilateral;
  const ForceFeedbackPush ctl(sm.robot, 10.0, 2.0);
  const double dt = 1e-4;
  SimulationOptions o = options(0.4, dt);
  o.step_s = 1e-5;
  const SimulationResult r = simulate(sm, ctl, at_start(), o);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  double largest_inertial_N = 0;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < r.trace.size(); ++i) {
    const TraceSample &a = r.trace[i - 1], &b = r.trace[i], &c = r.trace[i + 1];
    if (!(a.in_contact && b.in_contact && c.in_contact)) continue;
    const double xd = (c.penetration_m - a.penetration_m) / (2 * dt);
    const double xdd = (c.penetration_m - 2 * b.penetration_m + a.penetration_m) / (dt * dt);
    const double f_m = 0.3 * xdd + 1.0 * xd + 2000.0 * b.penetration_m;
    EXPECT_NEAR(b.measured_force_N, f_m, 2e-3 * std::max(1.0, std::abs(0.3 * xdd))) << b.t_s;
    EXPECT_NEAR(b.measured_force_N, b.contact_force_N, 1e-9) << b.t_s;  // f^p = 0
    largest_inertial_N = std::max(largest_inertial_N, std::abs(0.3 * xdd));
    ++checked;
  }
  EXPECT_GT(checked, 1000);            // of the 4000 samples
  EXPECT_GT(largest_inertial_N, 0.1);  // the test saw the acceleration term
}

TEST(InteractionForceSensor, AControllerNotAffineInTheReadingFailsTheRunWithAMessage) {
  SimulationModel sm = scene(EnvironmentDynamics::mass_damper_spring);
  sm.environment->sensor = ForceSensor::interaction_force;
  sm.environment->contact = ContactLaw::bilateral;
  const FunctionController ctl([&](const ControllerInput& in) {
    const Matrix6 J = geometric_jacobian(sm.robot.kinematics, in.q_rad);
    const double F = 10.0 + 0.01 * in.measured_force_N * in.measured_force_N;  // quadratic
    return JointVector(gravity_torque(sm.robot, in.q_rad) +
                       J.topRows<3>().transpose() * Eigen::Vector3d(0, 0, -F) - 10.0 * in.qd_rad_s);
  });
  const SimulationResult r = simulate(sm, ctl, at_start(), options(1.0));
  EXPECT_EQ(r.summary.status, SimulationStatus::failed);
  EXPECT_NE(r.summary.message.find("not affine in the measured force"), std::string::npos)
      << r.summary.message;
}

TEST(ContactOnset, AStartOnTheSurfaceWithinRoundingIsNotATouch) {
  // The planar task starts on the plane: with the bilateral (1.84) a sub-nanometre dip at
  // t = 0 used to glue the environment to the tool for the whole free phase. A tool that
  // starts on the surface and moves away never touches it.
  for (double gap_m : {0.0, -1e-12, 1e-12}) {
    SimulationModel sm = scene(EnvironmentDynamics::mass_damper_spring, gap_m);
    sm.environment->contact = ContactLaw::bilateral;
    const FunctionController lift([&](const ControllerInput& in) {
      const Matrix6 J = geometric_jacobian(sm.robot.kinematics, in.q_rad);
      return JointVector(gravity_torque(sm.robot, in.q_rad) +
                         J.topRows<3>().transpose() * Eigen::Vector3d(0, 0, 5.0) -
                         10.0 * in.qd_rad_s);
    });
    const SimulationResult r = simulate(sm, lift, at_start(), options(0.5));
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    EXPECT_TRUE(r.summary.contact_events.empty()) << "gap " << gap_m;
    for (const TraceSample& s : r.trace) EXPECT_FALSE(s.in_contact) << gap_m << " " << s.t_s;
    EXPECT_GT(r.trace.back().p_0E_m.z() - r.trace.front().p_0E_m.z(), 1e-3);
  }
}

// A torque step at t_b in free space: with the step declared as a breakpoint the RK4 result
// matches a 100x finer integration to RK4 accuracy; without it a step straddles the jump.
class TorqueStep final : public Controller {
 public:
  TorqueStep(const DynamicModel& dm, double t_b_s, bool declare)
      : dm_(dm), t_b_s_(t_b_s), declare_(declare) {}
  JointVector torque(const ControllerInput& in) const override {
    JointVector tau = gravity_torque(dm_, in.q_rad) - 5.0 * in.qd_rad_s;
    if (in.t_s >= t_b_s_) tau(1) += 20.0;
    return tau;
  }
  std::vector<double> breakpoints() const override {
    return declare_ ? std::vector<double>{t_b_s_} : std::vector<double>{};
  }

 private:
  const DynamicModel& dm_;
  double t_b_s_;
  bool declare_;
};

TEST(Breakpoints, FixedStepsLandOnTheControllersSwitchingTimes) {
  SimulationModel sm;
  sm.robot = dynamic_model(default_model());
  sm.robot.options.include_friction = false;
  const double t_b = 0.01234;
  auto final_q = [&](bool declare, double step_s) {
    const TorqueStep ctl(sm.robot, t_b, declare);
    SimulationOptions o = options(0.05, 0.05);
    o.step_s = step_s;
    const SimulationResult r = simulate(sm, ctl, at_start(), o);
    EXPECT_EQ(r.summary.status, SimulationStatus::completed);
    return r.q_rad;
  };
  const JointVector fine = final_q(true, 1e-5);
  const double err_with = (final_q(true, 1e-3) - fine).norm();
  const double err_without = (final_q(false, 1e-3) - fine).norm();
  EXPECT_LT(err_with, 1e-9);
  EXPECT_GT(err_without, 1e-7);
  EXPECT_LT(err_with, 1e-3 * err_without);
}

}  // namespace
}  // namespace puma
