// The simulator without contact: energy conservation, the order of RK4, the error control
// of Dormand-Prince, joint locking against the reduced planar model, the zero-order hold
// and divergence reports.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/planar/planar_dynamics.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {
namespace {

DynamicModel robot(bool friction) {
  DynamicModel dm = dynamic_model(default_model());
  dm.options.include_friction = friction;
  return dm;
}

JointVector falling_pose() {
  JointVector q;
  q << 0.3, -1.0, 0.5, 0.2, 0.4, 0.1;
  return q;
}

const FunctionController kZeroTorque([](const ControllerInput&) {
  return JointVector::Zero().eval();
});

SimulationResult free_fall(Integrator integrator, double step, double end, double tol = 1e-8,
                           bool friction = false, double log_interval = 0) {
  SimulationModel sm;
  sm.robot = robot(friction);
  SimulationOptions o;
  o.integrator = integrator;
  o.step_s = step;
  o.end_time_s = end;
  o.log_interval_s = log_interval > 0 ? log_interval : end / 10;
  o.absolute_tolerance = o.relative_tolerance = tol;
  o.max_step_s = 0.1;  // let the error control, not the cap, choose the step
  InitialState x0;
  x0.q_rad = falling_pose();
  return simulate(sm, kZeroTorque, x0, o);
}

double state_error(const SimulationResult& a, const SimulationResult& b) {
  return std::max((a.q_rad - b.q_rad).cwiseAbs().maxCoeff(),
                  (a.qd_rad_s - b.qd_rad_s).cwiseAbs().maxCoeff());
}

TEST(SimFreeMotion, FreeFallConservesEnergyWithoutFriction) {
  const SimulationResult r = free_fall(Integrator::rk4, 1e-4, 1.0);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const DynamicModel dm = robot(false);
  const double E0 =
      mechanical_energy(dm, r.trace.front().q_rad, r.trace.front().qd_rad_s).total_J();
  double max_kinetic = 0, max_drift = 0;
  for (const TraceSample& s : r.trace) {
    const MechanicalEnergy e = mechanical_energy(dm, s.q_rad, s.qd_rad_s);
    max_kinetic = std::max(max_kinetic, e.kinetic_J);
    max_drift = std::max(max_drift, std::abs(e.total_J() - E0));
  }
  EXPECT_GT(max_kinetic, 1.0);  // the arm really fell
  EXPECT_LT(max_drift / max_kinetic, 1e-8);
}

TEST(SimFreeMotion, FrictionDissipatesEnergy) {
  // The same fall with friction loses energy: the conservation test can fail.
  const SimulationResult r = free_fall(Integrator::rk4, 2e-5, 0.2, 1e-8, true);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const DynamicModel dm = robot(true);
  const double E0 =
      mechanical_energy(dm, r.trace.front().q_rad, r.trace.front().qd_rad_s).total_J();
  const double E1 = mechanical_energy(dm, r.q_rad, r.qd_rad_s).total_J();
  EXPECT_LT(E1, E0 - 1e-3);
}

TEST(SimFreeMotion, Rk4ErrorDropsSixteenfoldWhenTheStepHalves) {
  // Steps that divide the logging interval (the whole run), so every step has the nominal size.
  auto run = [](double h) { return free_fall(Integrator::rk4, h, 1.0, 1e-8, false, 1.0); };
  const SimulationResult ref = run(2.5e-4);
  const double e1 = state_error(run(4e-2), ref);
  const double e2 = state_error(run(2e-2), ref);
  const double e3 = state_error(run(1e-2), ref);
  EXPECT_GT(e3, 1e3 * state_error(run(5e-4), ref));  // well above the reference's own error
  EXPECT_NEAR(e1 / e2, 16.0, 3.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 3.0) << e2 << " " << e3;
}

TEST(SimFreeMotion, AdaptiveIntegratorMeetsItsTolerance) {
  const SimulationResult ref = free_fall(Integrator::rk4, 2.5e-5, 0.5);
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    const SimulationResult r = free_fall(Integrator::dormand_prince, 1e-3, 0.5, tol, false, 0.5);
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    const double scale = std::max(r.q_rad.cwiseAbs().maxCoeff(), r.qd_rad_s.cwiseAbs().maxCoeff());
    const double err = state_error(r, ref);
    EXPECT_LT(err, 10 * tol * (1 + scale))
        << "tol " << tol << " steps " << r.summary.accepted_steps;
    if (tol == 1e-6) {
      EXPECT_GT(err, 1e-4 * tol);  // the step really is chosen by the error control
    }
  }
}

TEST(SimFreeMotion, LockedJointsFollowTheReducedPlanarModel) {
  SimulationModel sm;
  sm.robot = robot(false);
  sm.free_joints = kPlanarFreeJoints;
  JointVector q = JointVector::Zero(), qd = JointVector::Zero(), tau = JointVector::Zero();
  q(1) = -0.7;
  q(2) = 0.9;
  q(4) = 0.3;
  qd(1) = 0.5;
  qd(2) = -0.4;
  qd(4) = 1.1;
  tau << 7.0, 20.0, -5.0, 3.0, 0.4, -2.0;  // torques on locked joints are ignored
  const PlantRates pr = plant_rates(sm, 0, q, qd, 0, 0, false, tau);
  const PlanarJoints qdd =
      planar_forward_dynamics(planar_dynamic_parameters(sm.robot), planar_joints_of(q),
                              planar_joints_of(qd), planar_joints_of(tau));
  for (int r = 0; r < 3; ++r)
    EXPECT_NEAR(pr.qdd_rad_s2(kPlanarJointIndex[r]), qdd(r), 1e-9 * (1 + qdd.norm()));
  for (int j : kLockedJointIndex) EXPECT_EQ(pr.qdd_rad_s2(j), 0.0);

  SimulationOptions o;
  o.end_time_s = 0.3;
  InitialState x0{q, qd};
  const SimulationResult res = simulate(sm, kZeroTorque, x0, o);
  ASSERT_EQ(res.summary.status, SimulationStatus::completed) << res.summary.message;
  for (const TraceSample& s : res.trace)
    for (int j : kLockedJointIndex) {
      EXPECT_EQ(s.q_rad(j), 0.0);
      EXPECT_EQ(s.qd_rad_s(j), 0.0);
    }
}

TEST(SimFreeMotion, SampledControllerHoldsItsTorqueBetweenSamples) {
  SimulationModel sm;
  sm.robot = robot(false);
  const DynamicModel dm = sm.robot;
  const FunctionController pd([&dm](const ControllerInput& in) {
    return (gravity_torque(dm, in.q_rad) - 20.0 * in.qd_rad_s - 50.0 * (in.q_rad - falling_pose()))
        .eval();
  });
  SimulationOptions o;
  o.end_time_s = 0.1;
  o.step_s = 1e-4;
  o.controller_timing = ControllerTiming::sampled;
  o.sample_period_s = 1e-2;
  o.log_interval_s = 1e-3;
  InitialState x0;
  x0.q_rad = falling_pose() + JointVector::Constant(0.05);
  const SimulationResult r = simulate(sm, pd, x0, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  ASSERT_EQ(r.trace.size(), 101u);
  for (std::size_t i = 0; i + 1 < r.trace.size(); ++i) {
    const long period_i = std::lround(std::floor(r.trace[i].t_s / 1e-2 + 1e-9));
    const long period_n = std::lround(std::floor(r.trace[i + 1].t_s / 1e-2 + 1e-9));
    if (period_i == period_n) {
      EXPECT_EQ(r.trace[i].tau_N_m, r.trace[i + 1].tau_N_m) << r.trace[i].t_s;
    } else {
      EXPECT_NE(r.trace[i].tau_N_m, r.trace[i + 1].tau_N_m) << r.trace[i].t_s;
    }
  }
}

TEST(SimFreeMotion, NegativeDampingIsReportedAsDivergedAtItsTime) {
  // Only joint 1 moves (the others locked), gravity does not act on it: A11 qdd = K qd with
  // A11 constant, so |qd| = qd0 exp(K t / A11) crosses the bound at t* = A11/K ln(bound/qd0).
  SimulationModel sm;
  sm.robot = robot(false);
  sm.free_joints = {0};
  const double K = 20, qd0 = 0.01, bound = 10;
  const FunctionController unstable(
      [K](const ControllerInput& in) { return (K * in.qd_rad_s).eval(); });
  InitialState x0;
  x0.q_rad = falling_pose();
  x0.qd_rad_s(0) = qd0;
  const double A11 = joint_space_inertia(sm.robot, x0.q_rad)(0, 0);
  const double t_star = A11 / K * std::log(bound / qd0);
  SimulationOptions o;
  o.end_time_s = 3 * t_star;
  o.step_s = 1e-4;
  o.max_joint_speed_rad_s = bound;
  const SimulationResult r = simulate(sm, unstable, x0, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::diverged);
  EXPECT_NE(r.summary.quantity.find("q_dot[1]"), std::string::npos) << r.summary.quantity;
  EXPECT_NEAR(r.summary.end_time_s, t_star, 2e-4) << r.summary.message;
  EXPECT_GT(std::abs(r.summary.value), bound);
  EXPECT_NE(r.summary.message.find("t = "), std::string::npos);
  for (const TraceSample& s : r.trace) {
    EXPECT_TRUE(s.q_rad.allFinite() && s.qd_rad_s.allFinite());
    EXPECT_LE(s.t_s, r.summary.end_time_s);
  }
}

TEST(SimFreeMotion, TooHighGainForTheSamplePeriodDivergesWhileContinuousIsStable) {
  // Sampled velocity feedback on joint 1: qd_{k+1} = (1 - Kd Ts / A11) qd_k, unstable when
  // Kd Ts / A11 > 2. The same gain evaluated continuously is merely strong damping.
  SimulationModel sm;
  sm.robot = robot(false);
  sm.free_joints = {0};
  InitialState x0;
  x0.q_rad = falling_pose();
  x0.qd_rad_s(0) = 0.1;
  const double A11 = joint_space_inertia(sm.robot, x0.q_rad)(0, 0);
  const double Ts = 1e-2, Kd = 3.0 * A11 / Ts;
  const FunctionController damping(
      [Kd](const ControllerInput& in) { return (-Kd * in.qd_rad_s).eval(); });
  SimulationOptions o;
  o.end_time_s = 2;
  o.step_s = 1e-5;
  o.max_joint_speed_rad_s = 10;
  o.controller_timing = ControllerTiming::sampled;
  o.sample_period_s = Ts;
  const SimulationResult sampled = simulate(sm, damping, x0, o);
  EXPECT_EQ(sampled.summary.status, SimulationStatus::diverged);
  EXPECT_GT(sampled.summary.end_time_s, 0.0);
  EXPECT_LT(sampled.summary.end_time_s, o.end_time_s);
  o.controller_timing = ControllerTiming::continuous;
  const SimulationResult continuous = simulate(sm, damping, x0, o);
  EXPECT_EQ(continuous.summary.status, SimulationStatus::completed) << continuous.summary.message;
  EXPECT_LT(std::abs(continuous.qd_rad_s(0)), 1e-6);
}

// A controller whose one state integrates t: its state is t^2 / 2 when evaluated
// continuously (RK4 is exact on it) and the left Riemann sum Ts^2 N (N - 1) / 2 when sampled
// with zero-order hold (the rate held over each period).
class ClockIntegrator final : public Controller {
 public:
  int state_size() const override { return 1; }
  std::vector<double> initial_state() const override { return {0.0}; }
  JointVector torque(const ControllerInput&) const override { return JointVector::Zero(); }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    rate[0] = in.t_s;
  }
};

TEST(SimFreeMotion, ControllerStateIsIntegratedWithThePlant) {
  SimulationModel sm;
  sm.robot = robot(false);
  SimulationOptions o;
  o.end_time_s = 0.5;
  o.step_s = 1e-3;
  InitialState x0;
  x0.q_rad = falling_pose();
  const ClockIntegrator ctl;
  const SimulationResult c = simulate(sm, ctl, x0, o);
  ASSERT_EQ(c.controller_state.size(), 1u);
  EXPECT_NEAR(c.controller_state[0], 0.125, 1e-12);
  o.controller_timing = ControllerTiming::sampled;
  o.sample_period_s = 0.05;
  const SimulationResult z = simulate(sm, ctl, x0, o);
  EXPECT_NEAR(z.controller_state[0], 0.05 * 0.05 * 10 * 9 / 2.0, 1e-12);
  EXPECT_NEAR(z.trace.back().controller_state[0], z.controller_state[0], 0);
}

TEST(SimFreeMotion, AnExceptionDuringTheRunIsReportedNotThrown) {
  SimulationModel sm;
  sm.robot = robot(false);
  const FunctionController failing([](const ControllerInput& in) -> JointVector {
    if (in.t_s > 0.1) throw std::runtime_error("controller lost its sensor");
    return JointVector::Zero();
  });
  SimulationOptions o;
  o.end_time_s = 1;
  InitialState x0;
  x0.q_rad = falling_pose();
  SimulationResult r;
  ASSERT_NO_THROW(r = simulate(sm, failing, x0, o));
  EXPECT_EQ(r.summary.status, SimulationStatus::failed);
  EXPECT_NEAR(r.summary.end_time_s, 0.1, 1e-3);
  EXPECT_NE(r.summary.message.find("lost its sensor"), std::string::npos) << r.summary.message;
  EXPECT_TRUE(r.q_rad.allFinite());
  const FunctionController at_once(
      [](const ControllerInput&) -> JointVector { throw std::runtime_error("no"); });
  ASSERT_NO_THROW(r = simulate(sm, at_once, x0, o));
  EXPECT_EQ(r.summary.status, SimulationStatus::failed);
  EXPECT_EQ(r.summary.end_time_s, 0.0);
}

TEST(SimFreeMotion, IsDeterministic) {
  const SimulationResult a = free_fall(Integrator::dormand_prince, 1e-3, 0.3, 1e-8);
  const SimulationResult b = free_fall(Integrator::dormand_prince, 1e-3, 0.3, 1e-8);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  EXPECT_EQ(a.q_rad, b.q_rad);
  EXPECT_EQ(a.qd_rad_s, b.qd_rad_s);
  EXPECT_EQ(a.summary.accepted_steps, b.summary.accepted_steps);
}

// Every way of asking for unbounded work is refused before the run: a step, a sample period,
// a largest adaptive step or a log interval of 1e-300 s once ran for ever, and 1e-7 s of
// logging grew the trace without limit.
TEST(SimFreeMotion, ARunBeyondTheStepOrTraceLimitIsRefusedBeforeItStarts) {
  SimulationModel sm;
  sm.robot = robot(false);
  const auto refused = [&](const SimulationOptions& o, const std::string& what) {
    try {
      (void)simulate(sm, kZeroTorque, InitialState{}, o);
      ADD_FAILURE() << "accepted; expected: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  SimulationOptions o;
  o.end_time_s = 10;
  o.step_s = 1e-300;
  refused(o, "more than max_steps = 2000000");
  o = SimulationOptions{};
  o.controller_timing = ControllerTiming::sampled;
  o.sample_period_s = 1e-300;
  refused(o, "more than max_steps");
  o = SimulationOptions{};
  o.integrator = Integrator::dormand_prince;
  o.max_step_s = 1e-300;
  refused(o, "more than max_steps");
  o = SimulationOptions{};
  o.log_interval_s = 1e-300;
  refused(o, "more than max_steps");
  o = SimulationOptions{};
  o.end_time_s = 1e5;  // at the default 1e-4 s step: 1e9 steps
  refused(o, "more than max_steps");
  o = SimulationOptions{};
  o.end_time_s = 10;
  o.log_interval_s = 2.5e-5;  // 4e5 + 2 samples (5e5 steps: within the step limit)
  refused(o, "more than max_trace_samples = 200000");
  // Raised on purpose, the same run is accepted (checked here without running it).
  o.max_trace_samples = 500'000;
  EXPECT_NO_THROW(validate(o));
  EXPECT_NEAR(predicted_trace_samples(o), 4e5 + 2, 1.0);
}

// An adaptive step that collapses (a tolerance no step can meet) stops at max_steps with a
// failed status naming the limit, instead of running until the 1e-14 s floor.
TEST(SimFreeMotion, ARunThatReachesTheStepLimitStopsAsFailed) {
  SimulationModel sm;
  sm.robot = robot(false);
  SimulationOptions o;
  o.integrator = Integrator::dormand_prince;
  o.end_time_s = 1.0;
  o.log_interval_s = 0.1;
  o.absolute_tolerance = o.relative_tolerance = 1e-15;
  o.max_steps = 200;
  InitialState x0;
  x0.q_rad = falling_pose();
  const SimulationResult r = simulate(sm, kZeroTorque, x0, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::failed) << r.summary.message;
  EXPECT_EQ(r.summary.accepted_steps + r.summary.rejected_steps, 200);
  EXPECT_NE(r.summary.message.find("max_steps = 200"), std::string::npos) << r.summary.message;
  EXPECT_LT(r.summary.end_time_s, 1.0);
}

TEST(SimFreeMotion, RejectsInvalidOptions) {
  SimulationModel sm;
  sm.robot = robot(false);
  SimulationOptions o;
  o.step_s = 0;
  EXPECT_THROW(simulate(sm, kZeroTorque, InitialState{}, o), std::invalid_argument);
  o = SimulationOptions{};
  sm.free_joints = {2, 1};
  EXPECT_THROW(simulate(sm, kZeroTorque, InitialState{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace puma
