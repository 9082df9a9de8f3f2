// The hybrid force/position controllers of chapter 3 (lib/puma560/control), checked against their
// defining properties (derivations in proofs/hybrid_control.md):
//  - DNL with an exact model: the error obeys e_dd + K_v e_d + K_p e = 0 (3.21), compared
//    with the closed-form second-order response;
//  - Passive with an exact model: q_dd_r is the exact derivative of q_dot_r, and along the
//    closed loop V = 1/2 r^T A r has V_dot = -r^T K_D r (3.44)-(3.45), evaluated from the
//    plant's own accelerations;
//  - the steady-state errors under 100 % model error are the ones (3.26) and (3.49) predict;
//  - the force loop (3.28) drives the force to F^d, its integrator is frozen outside
//    contact, and the mode switch (S of (2.17)) happens at the planned contact time;
//  - the finding behind the 3-D DNL divergence: the force loop's mobility left by the
//    (S J_c)^+ position loop is near zero.
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(PUMA_SOURCE_DIR) + "/scenarios/" + name + ".json";
}

DynamicModel robot() {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics = kinematic_parameters(default_model(), 0.1);
  return dm;  // friction on (smooth sign), as in the experiments
}

JointVector planar_pose() {
  JointVector q = JointVector::Zero();
  q(1) = -0.9;
  q(2) = 2.4;
  q(4) = 0.5;  // elbow and wrist well away from singularities
  return q;
}

JointVector spatial_pose() {
  JointVector q;
  q << 0.4, -0.8, 2.2, 0.5, 0.9, -0.3;
  return q;
}

TaskVector constant(int m, double v) { return TaskVector::Constant(m, v); }

ControllerInput input(double t, const JointVector& q, const JointVector& qd, double integral = 0) {
  static thread_local std::vector<double> state(1);
  state[0] = integral;
  ControllerInput in;
  in.t_s = t;
  in.q_rad = q;
  in.qd_rad_s = qd;
  in.state = state;
  return in;
}

struct ArmCase {
  ControlSpace space;
  std::vector<int> free_joints;
  JointVector q_desired;
};

std::vector<ArmCase> setups() {
  return {{ControlSpace::planar, kPlanarFreeJoints, planar_pose()},
          {ControlSpace::spatial, kAllJoints, spatial_pose()}};
}

SimulationResult regulate(const DynamicModel& truth, const Controller& ctl, const ArmCase& s,
                          const JointVector& q0, double end_s, double log_s = 1e-3) {
  SimulationModel sm;
  sm.robot = truth;
  sm.free_joints = s.free_joints;
  SimulationOptions o;
  o.end_time_s = end_s;
  o.step_s = 1e-4;
  o.log_interval_s = log_s;
  InitialState x0;
  x0.q_rad = q0;
  return simulate(sm, ctl, x0, o);
}

TEST(HybridControl, DnlExactModelErrorFollowsTheSecondOrderEquation) {
  const DynamicModel dm = robot();
  const double Kp = 25000, Kv = 158;  // the thesis' gains: xi = 0.4997, w = 158.1 rad/s
  for (const ArmCase& s : setups()) {
    const int m = task_dimension(s.space);
    auto ref = std::make_shared<ConstantPoseReference>(
        s.space, forward_kinematics(dm.kinematics, s.q_desired));
    const HybridController ctl(dm, s.free_joints, ref, DnlGains{constant(m, Kp), constant(m, Kv)},
                               {});
    JointVector q0 = s.q_desired;
    for (int j : s.free_joints) q0(j) += 0.003 * (j % 2 == 0 ? 1 : -1);
    const SimulationResult r = regulate(dm, ctl, s, q0, 0.1, 1e-3);
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    // e(0) from the initial pose, e_dot(0) = 0 (at rest, constant reference).
    const TaskVector e0 = ctl.evaluate(input(0, q0, JointVector::Zero())).coordinates.e_X;
    ASSERT_GT(e0.cwiseAbs().minCoeff(), 1e-5);
    const double w = std::sqrt(Kp), xi = Kv / (2 * w), wd = w * std::sqrt(1 - xi * xi);
    double worst = 0;
    for (const TraceSample& ts : r.trace) {
      const double t = ts.t_s;
      const double response =
          std::exp(-xi * w * t) * (std::cos(wd * t) + xi * w / wd * std::sin(wd * t));
      const TaskVector e = ctl.evaluate(input(t, ts.q_rad, ts.qd_rad_s)).coordinates.e_X;
      worst = std::max(worst, ((e - e0 * response).cwiseQuotient(e0)).cwiseAbs().maxCoeff());
    }
    // RK4 at 1e-4 s (w h = 0.016): the analytic response to 1e-6 of e(0); a sign error in
    // any gain or a missing J_dot q_dot term shows as O(1).
    EXPECT_LT(worst, 1e-6) << (s.space == ControlSpace::planar ? "planar" : "spatial");
  }
}

// V_dot from the plant's accelerations: r^T A r_dot + 1/2 r^T A_dot r, r_dot = q_dd - q_dd_r.
double lyapunov_rate(const DynamicModel& dm, const std::vector<int>& fj, const JointVector& q,
                     const JointVector& qd, const Eigen::VectorXd& r, const Eigen::VectorXd& qdd,
                     const Eigen::VectorXd& qdd_r) {
  const Eigen::MatrixXd A = joint_space_inertia(dm, q)(fj, fj);
  const Eigen::MatrixXd Ad = inertia_time_derivative(dm, q, qd)(fj, fj);
  return r.dot(A * (qdd - qdd_r)) + 0.5 * r.dot(Ad * r);
}

TEST(HybridControl, PassiveExactModelLyapunovDerivativeIsMinusRKr) {
  const DynamicModel dm = robot();
  for (const ArmCase& s : setups()) {
    const int m = task_dimension(s.space);
    const auto n = static_cast<Eigen::Index>(s.free_joints.size());
    auto ref = std::make_shared<ConstantPoseReference>(
        s.space, forward_kinematics(dm.kinematics, s.q_desired));
    PassiveGains g{constant(m, 100), Eigen::VectorXd::Constant(n, 500)};
    const HybridController ctl(dm, s.free_joints, ref, g, {});
    JointVector q0 = s.q_desired;
    for (int j : s.free_joints) q0(j) += 0.02 * (j % 2 == 0 ? 1 : -1);
    const SimulationResult r = regulate(dm, ctl, s, q0, 0.3, 1e-3);
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    SimulationModel sm;
    sm.robot = dm;
    sm.free_joints = s.free_joints;
    double worst = 0, previous_V = INFINITY;
    int increases = 0;
    for (const TraceSample& ts : r.trace) {
      const HybridEvaluation ev = ctl.evaluate(input(ts.t_s, ts.q_rad, ts.qd_rad_s));
      const PlantRates pr = plant_rates(sm, ts.t_s, ts.q_rad, ts.qd_rad_s, 0, 0, false, ev.tau_N_m);
      const Eigen::VectorXd qdd = pr.qdd_rad_s2(s.free_joints);
      const double Vd = lyapunov_rate(dm, s.free_joints, ts.q_rad, ts.qd_rad_s, ev.r_rad_s, qdd,
                                      ev.qdd_reference_rad_s2);
      const double expected = -ev.r_rad_s.dot(g.K_D.cwiseProduct(ev.r_rad_s));
      worst = std::max(worst, std::abs(Vd - expected) / std::max(std::abs(expected), 1e-12));
      const Eigen::MatrixXd A = joint_space_inertia(dm, ts.q_rad)(s.free_joints, s.free_joints);
      const double V = 0.5 * ev.r_rad_s.dot(A * ev.r_rad_s);
      if (V > previous_V * (1 + 1e-9) + 1e-18) ++increases;
      previous_V = V;
    }
    EXPECT_LT(worst, 1e-6) << "V_dot = -r^T K_D r must hold pointwise";
    EXPECT_EQ(increases, 0) << "V must not increase along the simulated run";
    EXPECT_LT(previous_V, 1e-6);  // and it decays
  }
}

TEST(HybridControl, PassiveReferenceAccelerationIsTheDerivativeOfTheReferenceVelocity) {
  // q_dot_r depends on (t, q) only; its derivative along (q_dot, 1) must equal q_dd_r, in
  // free-motion mode (S = I) and in contact mode (S drops z_c: the derivative of the
  // pseudo-inverse), on the 3-D task where the compliance frame turns with time.
  const Scenario sc = load_scenario_file(scenario_path("sphere_passive_case1"));
  const Experiment e = make_experiment(sc);
  const Scenario sp = load_scenario_file(scenario_path("planar_passive_case1"));
  const Experiment ep = make_experiment(sp);
  struct Case {
    const Experiment* e;
    double t;
  };
  for (const Case c : {Case{&e, 1.0}, Case{&e, 4.0}, Case{&ep, 2.0}, Case{&ep, 6.0}}) {
    const HybridController& ctl = *c.e->controller;
    const ReferenceSample ref = c.e->reference->sample(c.t);
    // A state near the desired one: the inverse kinematics at t = 0 moved a little.
    JointVector q = c.e->initial_state.q_rad, qd = JointVector::Zero();
    for (int j : c.e->plant.free_joints) {
      q(j) += 0.01 * (j + 1);
      qd(j) = 0.2 - 0.07 * j;
    }
    (void)ref;
    const double h = 1e-6;
    // After the planned arrival the sensor reports the touch: contact mode (at the switch,
    // the contact law alone gives q_dot_r).
    const bool touching = c.t > c.e->reference->planned_contact_time_s();
    auto at = [&](double t, const JointVector& qq) {
      ControllerInput in = input(t, qq, qd);
      in.in_contact = touching;
      return ctl.evaluate(in);
    };
    const HybridEvaluation ev = at(c.t, q);
    const HybridEvaluation ep1 = at(c.t + h, q + h * qd);
    const HybridEvaluation em1 = at(c.t - h, q - h * qd);
    ASSERT_EQ(ev.mode, touching ? ControlMode::contact : ControlMode::free_motion);
    ASSERT_EQ(ep1.coordinates.mode, em1.coordinates.mode);
    const Eigen::VectorXd fd = (ep1.qd_reference_rad_s - em1.qd_reference_rad_s) / (2 * h);
    const double scale = std::max(1.0, ev.qdd_reference_rad_s2.cwiseAbs().maxCoeff());
    EXPECT_LT((fd - ev.qdd_reference_rad_s2).cwiseAbs().maxCoeff(), 1e-6 * scale)
        << "t = " << c.t << "\nfd    " << fd.transpose() << "\nq_dd_r "
        << ev.qdd_reference_rad_s2.transpose();
  }
}

// The steady state of a held pose under "100 % model error" (every inertial parameter of the
// controller's model doubled), against the closed forms of (3.26) and (3.49) at rest.
TEST(HybridControl, DnlSteadyStateErrorUnderModelErrorMatches326) {
  const DynamicModel dm = robot();
  const DynamicModel est = scaled_model(dm, 1.0);
  for (const ArmCase& s : setups()) {
    const int m = task_dimension(s.space);
    auto ref = std::make_shared<ConstantPoseReference>(
        s.space, forward_kinematics(dm.kinematics, s.q_desired));
    const TaskVector Kp = constant(m, 25000);
    const HybridController ctl(est, s.free_joints, ref, DnlGains{Kp, constant(m, 158)}, {});
    const SimulationResult r = regulate(dm, ctl, s, s.q_desired, 1.5, 0.05);
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    const JointVector q = r.trace.back().q_rad;
    ASSERT_LT(r.trace.back().qd_rad_s.norm(), 1e-9) << "not at rest";
    const TaskCoordinates c = ctl.evaluate(input(1.5, q, JointVector::Zero())).coordinates;
    // (3.26) at rest: e_X = K_p^-1 J A_hat^-1 (H - H_hat), H = g.
    const Eigen::MatrixXd A_hat = joint_space_inertia(est, q)(s.free_joints, s.free_joints);
    const Eigen::VectorXd dg = (gravity_torque(dm, q) - gravity_torque(est, q))(s.free_joints);
    const Eigen::VectorXd predicted =
        Kp.cwiseInverse().asDiagonal() * (c.J * A_hat.ldlt().solve(dg));
    ASSERT_GT(predicted.cwiseAbs().maxCoeff(), 1e-5);  // a visible error
    EXPECT_LT((c.e_X - predicted).cwiseAbs().maxCoeff(), 1e-3 * predicted.cwiseAbs().maxCoeff())
        << "simulated " << c.e_X.transpose() << "\npredicted " << predicted.transpose();
  }
}

TEST(HybridControl, PassiveSteadyStateErrorUnderModelErrorMatches349) {
  const DynamicModel dm = robot();
  const DynamicModel est = scaled_model(dm, 1.0);
  for (const ArmCase& s : setups()) {
    const int m = task_dimension(s.space);
    const auto n = static_cast<Eigen::Index>(s.free_joints.size());
    auto ref = std::make_shared<ConstantPoseReference>(
        s.space, forward_kinematics(dm.kinematics, s.q_desired));
    const PassiveGains g{constant(m, 100), Eigen::VectorXd::Constant(n, 500)};
    const HybridController ctl(est, s.free_joints, ref, g, {});
    const SimulationResult r = regulate(dm, ctl, s, s.q_desired, 2.0, 0.05);
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    const JointVector q = r.trace.back().q_rad;
    ASSERT_LT(r.trace.back().qd_rad_s.norm(), 1e-9) << "not at rest";
    const TaskCoordinates c = ctl.evaluate(input(2.0, q, JointVector::Zero())).coordinates;
    // At rest q_dot_r = K_D^-1 (g - g_hat), and q_dot_r = J^-1 Lambda e: e = Lambda^-1 J K_D^-1 (g
    // - g_hat).
    const Eigen::VectorXd dg = (gravity_torque(dm, q) - gravity_torque(est, q))(s.free_joints);
    const Eigen::VectorXd predicted =
        g.Lambda.cwiseInverse().asDiagonal() * (c.J * g.K_D.cwiseInverse().asDiagonal() * dg);
    ASSERT_GT(predicted.cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LT((c.e_X - predicted).cwiseAbs().maxCoeff(), 1e-3 * predicted.cwiseAbs().maxCoeff())
        << "simulated " << c.e_X.transpose() << "\npredicted " << predicted.transpose();
  }
}

// The planar experiment with a 7 s rest on the surface before sliding: at the end of the
// rest the force is F^d, by the integral action alone (the bracket of (3.28) is zero at
// equilibrium with the J^T F_e compensation, so the integral holds -F^d / K_fi). The
// integral mode is the slow pole s = -K_fi / (1 + K_f) ~ -1 /s: after 7 s it is within
// e^-8 ~ 3e-4 of its end value.
void expect_force_converges(const std::string& name) {
  Scenario s = load_scenario_file(scenario_path(name));
  auto task = std::get<PlanarTaskParameters>(s.task);
  task.contact_dwell_s = 8.5;  // the touch comes ~0.25 s after T1 (the guarded move)
  s.task = task;
  s.simulation.end_time_s = task.free_duration_s + task.contact_dwell_s;
  const Experiment e = make_experiment(s);
  const ExperimentResult r = run_experiment(e);
  ASSERT_EQ(r.summary.simulation.status, SimulationStatus::completed)
      << r.summary.simulation.message;
  const ExperimentRow& end = r.rows.back();
  ASSERT_TRUE(end.in_contact);
  EXPECT_NEAR(end.measured_force_N, s.controller.gains.F_desired_N, 2e-3);
  EXPECT_NEAR(end.contact_force_N, s.controller.gains.F_desired_N, 2e-3);
  EXPECT_NEAR(end.force_integral_N_s, -s.controller.gains.F_desired_N / s.controller.gains.K_fi,
              2e-4);
  EXPECT_NEAR(end.penetration_m, s.controller.gains.F_desired_N / 2000.0, 1e-6);
}

TEST(HybridControl, ForceConvergesToTheDesiredForceDnl) {
  EXPECT_NO_FATAL_FAILURE(expect_force_converges("planar_dnl_case1"));
}
TEST(HybridControl, ForceConvergesToTheDesiredForcePassive) {
  EXPECT_NO_FATAL_FAILURE(expect_force_converges("planar_passive_case1"));
}

TEST(HybridControl, ForceIntegratorIsFrozenOutsideContact) {
  // The clock rule (contact mode from the planned arrival T1 = 3 s on; the sensed-touch rule
  // of the reference runs is tested in test_contact_entry.cpp).
  const Experiment e =
      make_experiment(load_scenario_file(scenario_path("variants/planar_dnl_case1_clock_entry")));
  const HybridController& ctl = *e.controller;
  const JointVector q = e.initial_state.q_rad;
  std::vector<double> rate(1);
  ControllerInput in = input(1.0, q, JointVector::Zero());  // free-motion mode
  in.in_contact = true;
  in.measured_force_N = 3;
  ctl.state_rate(in, rate);
  EXPECT_EQ(rate[0], 0.0) << "free-motion mode: no integration even if touching";
  const HybridEvaluation free_ev = ctl.evaluate(in);
  EXPECT_EQ(free_ev.coordinates.selection, TaskVector::Ones(3));
  EXPECT_EQ(free_ev.tau_force_N_m.norm(), 0.0);
  in = input(3.5, q, JointVector::Zero());  // contact mode, not touching
  ctl.state_rate(in, rate);
  EXPECT_EQ(rate[0], 0.0) << "contact mode before the touch: no wind-up";
  const HybridEvaluation ev = ctl.evaluate(in);
  EXPECT_EQ(ev.coordinates.selection[1], 0.0);  // S drops z_c
  EXPECT_EQ(ev.coordinates.selection[0], 1.0);
  EXPECT_GT(ev.tau_force_N_m.norm(), 0.0);
  in.in_contact = true;
  in.measured_force_N = 3;
  ctl.state_rate(in, rate);
  EXPECT_DOUBLE_EQ(rate[0], 10.0 - 3.0);
  // Along the simulated experiment the integral stays exactly 0 until the onset.
  Experiment short_e = e;
  short_e.scenario.simulation.end_time_s = 3.2;
  const ExperimentResult r = run_experiment(short_e);
  ASSERT_GE(r.summary.contact_onset_time_s, 0);
  for (const ExperimentRow& row : r.rows) {
    if (row.t_s < r.summary.contact_onset_time_s) {
      ASSERT_EQ(row.force_integral_N_s, 0.0) << "t = " << row.t_s;
      ASSERT_EQ(row.mode == ControlMode::contact, row.t_s >= 3.0) << "t = " << row.t_s;
    }
  }
  EXPECT_NE(r.rows.back().force_integral_N_s, 0.0);
}

TEST(HybridControl, BadGainsAndSingularConfigurationsAreReported) {
  const DynamicModel dm = robot();
  auto ref = std::make_shared<ConstantPoseReference>(
      ControlSpace::planar, forward_kinematics(dm.kinematics, planar_pose()));
  EXPECT_THROW(
      HybridController(dm, kPlanarFreeJoints, ref, DnlGains{constant(2, 1), constant(3, 1)}, {}),
      std::invalid_argument);
  EXPECT_THROW(
      HybridController(dm, kPlanarFreeJoints, ref, DnlGains{constant(3, -1), constant(3, 1)}, {}),
      std::invalid_argument);
  EXPECT_THROW(HybridController(dm, kAllJoints, ref, DnlGains{constant(3, 1), constant(3, 1)}, {}),
               std::invalid_argument);
  ForceLoopGains bad;
  bad.K_fi = NAN;
  EXPECT_THROW(
      HybridController(dm, kPlanarFreeJoints, ref, DnlGains{constant(3, 1), constant(3, 1)}, bad),
      std::invalid_argument);
  // The elbow singularity of the planar arm: d4 c3 - a3 s3 = 0 (D.19).
  const HybridController ctl(dm, kPlanarFreeJoints, ref,
                             DnlGains{constant(3, 25000), constant(3, 158)}, {});
  JointVector q = planar_pose();
  q(2) = std::atan2(dm.kinematics.d4_m, dm.kinematics.a3_m);
  EXPECT_THROW(ctl.evaluate(input(0, q, JointVector::Zero())), std::domain_error);
  // ... and the simulator turns it into a failed run with its time, not a NaN trace.
  const SimulationResult r = regulate(dm, ctl, setups()[0], q, 0.01);
  EXPECT_EQ(r.summary.status, SimulationStatus::failed);
  EXPECT_NE(r.summary.message.find("singular"), std::string::npos) << r.summary.message;
}

// With a unilateral contact the thesis' force loop (F^d + K_f (F^d - F) = 1010 N at the
// touch) drives the tool in faster than the environment (sqrt(k_e / M_e) = 82 rad/s) can
// follow: the contact separates and re-impacts in a rapid sequence. The simulator stops
// such a run as failed ("contact chattering") instead of integrating a Zeno sequence.
TEST(HybridControl, UnilateralContactUnderTheThesisForceGainsChattersAndIsReported) {
  // The configuration before issue 17 (moving environment mass, contact on the clock with F^d
  // at once); the reference runs' rigid surface and sensed touch do not chatter.
  Scenario s = load_scenario_file(scenario_path("variants/planar_dnl_case1_unilateral"));
  ASSERT_EQ(s.environment.contact, ContactLaw::unilateral);
  s.simulation.end_time_s = 3.5;
  s.simulation.max_contact_events = 100;
  const ExperimentResult r = run_experiment(make_experiment(s));
  EXPECT_EQ(r.summary.simulation.status, SimulationStatus::failed) << r.summary.simulation.message;
  EXPECT_EQ(r.summary.simulation.quantity, "contact events");
  EXPECT_NE(r.summary.simulation.message.find("contact chattering"), std::string::npos);
  EXPECT_GE(r.summary.contact_releases, 1);
  EXPECT_GT(r.summary.simulation.contact_events.size(), 50u);  // touch-and-go impacts
  EXPECT_LT(r.summary.simulation.end_time_s, 3.1);             // right after the touch at t = 3 s
  s.environment.contact = ContactLaw::bilateral;               // the thesis' reading: no separation
  const ExperimentResult b = run_experiment(make_experiment(s));
  EXPECT_EQ(b.summary.simulation.status, SimulationStatus::completed)
      << b.summary.simulation.message;
  EXPECT_EQ(b.summary.contact_releases, 0);
}

// Why the 3-D DNL runs diverge (proofs/hybrid_control.md, section 7): with a high-gain
// position loop through (S J_c)^+, the only joint motion the position loop leaves to the
// force loop is the null space N of B = S' J_c (Euclidean metric). The force torque J_n^T w
// then moves the tool along the normal with the mobility mu = (J_n N)(N^T A^-1 J_n^T) (a
// point mass 1/mu), against J_n A^-1 J_n^T without the position loop. The force loop on a
// mass m with the bilateral environment, m s^3 + K_fv s^2 + K_f k_e s + K_fi k_e (with the
// J^T F_e compensation), is stable (Routh) iff m < K_fv K_f / K_fi, i.e. mu > K_fi / (K_fv K_f)
// = 2e-3 for the thesis' gains. The planar arrival pose is above that, the old sphere
// placement's (scenarios/variants/*_old_placement.json) below; the reference sphere placement
// was chosen to keep it above (tests/analysis/normal_mobility/test_reference_spheres.cpp).
double force_mobility(const Experiment& e, const JointVector& q, double t) {
  const ReferenceSample ref = e.reference->sample(t);
  const TaskCoordinates c =
      task_coordinates(e.truth.kinematics, e.plant.free_joints, e.reference->space(), ref, q,
                       JointVector::Zero(), false);
  const Eigen::MatrixXd Jc = c.P * c.J;
  std::vector<int> rows;
  for (int i = 0; i < c.m; ++i)
    if (i != c.normal_row) rows.push_back(i);
  const Eigen::MatrixXd B = Jc(rows, Eigen::all);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullV);
  const Eigen::VectorXd N = svd.matrixV().col(c.n - 1);
  const Eigen::RowVectorXd Jn = Jc.row(c.normal_row);
  const Eigen::MatrixXd A =
      joint_space_inertia(e.truth, q)(e.plant.free_joints, e.plant.free_joints);
  return Jn.dot(N) * N.dot(A.ldlt().solve(Jn.transpose()));
}

TEST(HybridControl, DnlSphereForceMobilityThroughThePseudoInverseIsBelowTheStabilityBound) {
  const Experiment sphere =
      make_experiment(load_scenario_file(scenario_path("variants/sphere_dnl_case1_old_placement")));
  const Experiment planar = make_experiment(load_scenario_file(scenario_path("planar_dnl_case1")));
  // The arrival poses (end of the free phase), by the simulated runs themselves.
  auto arrival = [](const Experiment& e, double t) {
    Experiment x = e;
    x.scenario.simulation.end_time_s = t;
    x.scenario.simulation.log_interval_s = t;
    return run_experiment(x).rows.back().q_rad;
  };
  const ControllerGains& g = sphere.scenario.controller.gains;
  const double mu_critical = g.K_fi / (g.K_fv * g.K_f);
  ASSERT_NEAR(mu_critical, 2e-3, 1e-15);
  const double ts = std::get<SphereTaskParameters>(sphere.scenario.task).approach_duration_s;
  const double tp = std::get<PlanarTaskParameters>(planar.scenario.task).free_duration_s;
  const double mu_sphere = force_mobility(sphere, arrival(sphere, ts), ts);
  const double mu_planar = force_mobility(planar, arrival(planar, tp), tp);
  RecordProperty("mobility_sphere", std::to_string(mu_sphere));
  RecordProperty("mobility_planar", std::to_string(mu_planar));
  EXPECT_LT(mu_sphere, 0.5 * mu_critical) << "sphere: " << mu_sphere;
  EXPECT_GT(mu_planar, 5 * mu_critical) << "planar: " << mu_planar;
}

// The remedy (not in the thesis): the DNL loop through the inertia-weighted inverse
// A^-1 B^T (B A^-1 B^T)^-1 puts the position torques in the range of B^T, so the force loop
// keeps the positive operational-space mobility along the normal. The thesis' (S J_c)^+
// diverges on the same run (the old sphere placement, where its mobility is negative) before
// t = 4.5 s.
TEST(HybridControl, InertiaWeightedInverseRestoresThe3dDnlForceLoop) {
  Scenario thesis = load_scenario_file(scenario_path("variants/sphere_dnl_case1_old_placement"));
  Scenario remedy = load_scenario_file(scenario_path("variants/sphere_dnl_case1_inertia_weighted"));
  ASSERT_EQ(thesis.controller.pseudo_inverse, PseudoInverse::euclidean);
  ASSERT_EQ(remedy.controller.pseudo_inverse, PseudoInverse::inertia_weighted);
  thesis.simulation.end_time_s = remedy.simulation.end_time_s = 4.5;
  const ExperimentResult a = run_experiment(make_experiment(thesis));
  EXPECT_EQ(a.summary.simulation.status, SimulationStatus::diverged)
      << a.summary.simulation.message;
  const ExperimentResult b = run_experiment(make_experiment(remedy));
  ASSERT_EQ(b.summary.simulation.status, SimulationStatus::completed)
      << b.summary.simulation.message;
  EXPECT_LT(b.summary.contact.settled_max_force_error_N, 0.5);
  EXPECT_LT(b.summary.contact.settled_max_abs_compliance_error_m.head<2>().maxCoeff(),
            1e-4);  // x_c, y_c
  EXPECT_LT(b.summary.contact.settled_max_abs_orientation_error_deg.maxCoeff(), 0.05);
  // Free motion (S = I): both inverses are J_c^-1, the runs agree.
  EXPECT_NEAR(a.summary.free_motion.max_position_error_m,
              b.summary.free_motion.max_position_error_m, 1e-12);
}

}  // namespace
}  // namespace puma
