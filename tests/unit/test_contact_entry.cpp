// The rules the thesis leaves open that the hybrid laws implement as options
// (proofs/hybrid_control.md §8): how contact mode starts (on the clock with the full F^d, or
// on the sensed touch after a guarded move, F^d ramped from 0), and the passive law's damping
// (every joint, or the thesis' (3.53) through [S J_c]^+ only).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/experiment/experiment.hpp"

namespace puma {
namespace {

Experiment reference_experiment(const std::string& name) {
  return make_experiment(
      load_scenario_file(std::string(PUMA_SOURCE_DIR) + "/scenarios/" + name + ".json"));
}

// The law's input at time t with the tool on the desired path (q from the reachability
// check's start is enough for the mode logic: it does not depend on q).
struct Probe {
  std::vector<double> state;
  ControllerInput in;
  Probe(const Experiment& e, double t_s, bool in_contact, double since_touch_s = 0,
        double force_N = 0) {
    state.assign(static_cast<std::size_t>(e.controller->state_size()), 0.0);
    if (state.size() > 1) state[1] = since_touch_s;
    in.t_s = t_s;
    in.q_rad = e.initial_state.q_rad;
    in.in_contact = in_contact;
    in.measured_force_N = force_N;
    in.state = state;
  }
};

TEST(ContactEntry, TheQuinticRampStartsAndEndsFlat) {
  EXPECT_EQ(force_ramp(-1.0), 0.0);
  EXPECT_EQ(force_ramp(0.0), 0.0);
  EXPECT_DOUBLE_EQ(force_ramp(0.5), 0.5);
  EXPECT_EQ(force_ramp(1.0), 1.0);
  EXPECT_EQ(force_ramp(2.0), 1.0);
  const double h = 1e-6;
  for (double x : {0.0, 1.0}) {  // zero slope at both ends
    EXPECT_NEAR((force_ramp(x + h) - force_ramp(x - h)) / (2 * h), 0.0, 1e-5) << x;
  }
  EXPECT_NEAR((force_ramp(0.5 + h) - force_ramp(0.5 - h)) / (2 * h), 1.875, 1e-6);  // 30x^2(1-x)^2
}

TEST(ContactEntry, TheClockSwitchesAtThePlannedArrivalWithTheFullBracket) {
  // The literal reading: at T1+ the bracket of (3.28) is (1 + K_f) F^d = 1010 N whatever the
  // state (F = 0 before the touch, at rest, integral 0): the variant's torque peaks.
  const Experiment e = make_experiment(load_scenario_file(
      std::string(PUMA_SOURCE_DIR) + "/scenarios/variants/planar_dnl_case1_clock_entry.json"));
  ASSERT_EQ(e.controller->options().contact_entry.rule, ContactEntry::clock);
  const double T1 = e.reference->planned_contact_time_s();
  const Probe before(e, T1 - 1e-9, false), after(e, T1, false);
  EXPECT_EQ(e.controller->evaluate(before.in).mode, ControlMode::free_motion);
  const HybridEvaluation ev = e.controller->evaluate(after.in);
  EXPECT_EQ(ev.mode, ControlMode::contact);
  EXPECT_DOUBLE_EQ(ev.force_desired_N, 10.0);
  EXPECT_NEAR(ev.force_command_N, 1010.0, 1e-9);  // q_dot = 0: no K_fv term
}

TEST(ContactEntry, TheSensedTouchSwitchesOnlyOnContactInsideTheWindowAndIsBumpless) {
  const Experiment e = reference_experiment("planar_dnl_case1");
  const ContactTransition& ce = e.controller->options().contact_entry;
  ASSERT_EQ(ce.rule, ContactEntry::sensed_touch);
  ASSERT_EQ(e.controller->state_size(), 2);
  const double T1 = e.reference->planned_contact_time_s();
  // After T1 without a touch: still free motion, no force command.
  const HybridEvaluation waiting = e.controller->evaluate(Probe(e, T1 + 0.1, false).in);
  EXPECT_EQ(waiting.mode, ControlMode::free_motion);
  EXPECT_EQ(waiting.force_command_N, 0.0);
  // A touch long before the planned arrival is a collision, not the planned contact.
  EXPECT_EQ(e.controller->evaluate(Probe(e, T1 - ce.touch_window_s - 0.1, true).in).mode,
            ControlMode::free_motion);
  // The touch: contact mode, F^d = 0 and the integral 0, so the bracket is -K_fv x_n_dot
  // (0 at rest): no jump.
  const HybridEvaluation touch = e.controller->evaluate(Probe(e, T1 + 0.2, true).in);
  EXPECT_EQ(touch.mode, ControlMode::contact);
  EXPECT_EQ(touch.force_desired_N, 0.0);
  EXPECT_NEAR(touch.force_command_N, 0.0, 1e-12);
  // Half-way up the ramp F^d is half its value; after a release the mode stays contact.
  const HybridEvaluation ramp =
      e.controller->evaluate(Probe(e, T1 + 0.3, false, 0.5 * ce.force_ramp_s).in);
  EXPECT_EQ(ramp.mode, ControlMode::contact);
  EXPECT_DOUBLE_EQ(ramp.force_desired_N, 5.0);
  EXPECT_DOUBLE_EQ(ramp.force_command_N, 5.0 + 100.0 * 5.0);  // F^d + K_f (F^d - 0)
  // The time since the touch runs only in contact mode; the integral only while touching.
  std::vector<double> rate(2);
  e.controller->state_rate(Probe(e, T1 + 0.1, false).in, rate);
  EXPECT_EQ(rate[0], 0.0);
  EXPECT_EQ(rate[1], 0.0);
  e.controller->state_rate(Probe(e, T1 + 0.3, true, 0.5 * ce.force_ramp_s, 2.0).in, rate);
  EXPECT_DOUBLE_EQ(rate[0], 5.0 - 2.0);
  EXPECT_EQ(rate[1], 1.0);
}

TEST(ContactEntry, TheGuardedMoveAdvancesTheDesiredPointAlongTheInwardNormalOnly) {
  // Between T1 and the touch the desired point moves on along z_c at the approach speed: the
  // normal control coordinate of the error grows by v dt, the tangential ones follow the
  // reference alone (compared with the clock-free reading of the same instant).
  const Experiment e = reference_experiment("planar_dnl_case1");
  const double T1 = e.reference->planned_contact_time_s();
  const double v = e.controller->options().contact_entry.approach_speed_m_s;
  ASSERT_GT(v, 0);
  for (double dt : {0.05, 0.2}) {
    const HybridEvaluation ev = e.controller->evaluate(Probe(e, T1 + dt, false).in);
    const TaskCoordinates& c = ev.coordinates;
    // The unshifted reference: its desired position from the reference itself.
    const ReferenceSample ref = e.reference->sample(T1 + dt);
    const Eigen::Vector3d p =
        forward_kinematics(e.truth.kinematics, e.initial_state.q_rad).translation();
    const Eigen::Vector3d e_unshifted_c = ref.R_c0 * (ref.desired.p_0E_m - p);
    const TaskVector e_c = c.P * c.e_X;  // planar: (x_c, z_c, phi)
    // s = v (dt - 0.025 s) once the 0.05 s smooth start is over.
    EXPECT_NEAR(e_c[c.normal_row] - e_unshifted_c[2], v * (dt - 0.025), 1e-12) << dt;
    EXPECT_NEAR(e_c[0] - e_unshifted_c[0], 0.0, 1e-12) << dt;
  }
}

TEST(ContactEntry, AnUnderestimatedModelDoesNotLatchTheSurfaceBeforeTheGenuineTouch) {
  // The configuration before issue 17 (variant planar_dnl_case2_minus50_latched): the free
  // phase started on the plane, and with the model 20 % or 50 % too light the arm sagged into
  // it at t = 0 and the bilateral environment stayed glued to the tool (divergence at 0.75 s,
  // "onset" at 35-60 us). In the reference configuration the only onset is the touch after
  // the guarded move, from outside, slowly.
  for (double percent : {-20.0, -50.0}) {
    Scenario s =
        load_scenario_file(std::string(PUMA_SOURCE_DIR) + "/scenarios/planar_dnl_case2.json");
    s.model_error = ModelErrorSpec{ModelErrorKind::scaled, percent, 0};
    s.simulation.end_time_s = 4.0;
    const Experiment e = make_experiment(s);
    const ExperimentResult r = run_experiment(e);
    ASSERT_EQ(r.summary.simulation.status, SimulationStatus::completed)
        << percent << ": " << r.summary.simulation.message;
    const double T1 = e.reference->planned_contact_time_s();
    ASSERT_FALSE(r.summary.simulation.contact_events.empty()) << percent;
    const ContactEvent& first = r.summary.simulation.contact_events.front();
    EXPECT_TRUE(first.onset);
    EXPECT_GT(first.t_s, T1) << percent;
    EXPECT_LT(first.t_s, T1 + 0.5) << percent;
    // From outside at about the guarded-move speed (4 mm/s): far below 5 % of the free
    // phase's peak speed (0.14 m/s).
    EXPECT_GT(first.normal_speed_m_s, 0.0) << percent;
    EXPECT_LT(first.normal_speed_m_s, 0.05 * 0.1 * M_PI / 2.25) << percent;
    EXPECT_EQ(r.summary.contact_releases, 0) << percent;
  }
}

TEST(PassiveDamping, TheThesisReadingDampsOnlyThePositionControlledDirections) {
  // (3.53): -K_D [S J_c]^+ (S J_c q_dot - v_x) = -K_D B^+ B r. For r in ker B (the force
  // direction) it is zero, for r in the row space of B it equals the consistent -K_D r.
  Scenario s =
      load_scenario_file(std::string(PUMA_SOURCE_DIR) + "/scenarios/planar_passive_case1.json");
  const Experiment joint = make_experiment(s);
  s.controller.passive_damping = PassiveDamping::position_directions;
  const Experiment thesis = make_experiment(s);
  const double t = joint.reference->planned_contact_time_s() + 1.0;
  Probe probe(joint, t, true, 1.0, 10.0);
  const HybridEvaluation at_rest = joint.controller->evaluate(probe.in);
  ASSERT_EQ(at_rest.mode, ControlMode::contact);
  const TaskCoordinates& c = at_rest.coordinates;
  const TaskJacobian Jc = c.P * c.J;
  std::vector<int> rows;
  for (int i = 0; i < c.m; ++i)
    if (c.selection[i] != 0) rows.push_back(i);
  const TaskJacobian B = Jc(rows, Eigen::all);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullV);
  const Eigen::VectorXd null = svd.matrixV().col(B.cols() - 1);  // ker B (B is 2 x 3)
  ASSERT_LT((B * null).norm(), 1e-12);
  const Eigen::VectorXd row_space = B.transpose() * Eigen::VectorXd::Ones(B.rows());
  const Eigen::VectorXd K_D = Eigen::Map<const Eigen::VectorXd>(s.controller.gains.K_D.data(), 3);
  for (int k = 0; k < 2; ++k) {
    const bool force_direction = k == 0;
    const Eigen::VectorXd dir = force_direction ? null : row_space;
    Probe moving = probe;
    moving.in.state = moving.state;
    moving.in.qd_rad_s(joint.plant.free_joints) = at_rest.qd_reference_rad_s + 0.01 * dir;
    const HybridEvaluation a = joint.controller->evaluate(moving.in);
    const HybridEvaluation b = thesis.controller->evaluate(moving.in);
    ASSERT_LT((a.r_rad_s - 0.01 * dir).norm(), 1e-12);
    const Eigen::VectorXd extra = b.tau_position_N_m - a.tau_position_N_m;  // = K_D r - K_D B+B r
    const Eigen::VectorXd expected =
        force_direction ? Eigen::VectorXd(K_D.cwiseProduct(a.r_rad_s)) : Eigen::VectorXd::Zero(3);
    EXPECT_LT((extra - expected).norm(), 1e-9 * std::max(1.0, expected.norm()))
        << "extra " << extra.transpose() << " expected " << expected.transpose();
  }
}

}  // namespace
}  // namespace puma
