// Joint-space computed torque (2.21)-(2.22) and the decentralised PID (2.25)-(2.26)
// (lib/puma560/control/computed_torque_controller, decentralised_pid), checked by their defining
// properties: the feedback form's exact linear error dynamics, the feed-forward form keeping
// a robot started on the trajectory on it (exact model), the a_j = max A_jj gain rule.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/decentralised_pid.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/model/model.hpp"
#include "puma560/sim/simulate.hpp"
#include "support/rk4.hpp"

namespace puma {
namespace {

DynamicModel robot() {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics = kinematic_parameters(default_model(), 0.1);
  return dm;  // friction on: the estimate carries the same friction, so it cancels exactly
}

std::shared_ptr<const JointReference> fast_motion() {
  JointVector q0, a, w;
  q0 << 0.2, -0.9, 1.2, 0.3, 0.6, -0.2;
  a << 0.4, 0.3, -0.4, 0.5, -0.4, 0.6;
  w << 3.0, 2.5, 3.5, 4.0, 4.5, 5.0;
  return std::make_shared<CosineJointReference>(q0, a, w);
}

SimulationOptions options(double t_end) {
  return {.end_time_s = t_end, .step_s = 5e-4, .log_interval_s = 0.01};
}

// e_dd + Kv e_d + Kp e + Ki z = 0, z_d = e, integrated with RK4 on a fine step (its own
// integration, independent of the simulator).
Eigen::Vector3d linear_error(double kp, double kv, double ki, double e0, double ed0, double t) {
  const Eigen::Vector3d x0(0, e0, ed0);  // (z, e, e_dot)
  const int steps = static_cast<int>(std::ceil(t / 1e-4));
  auto f = [&](const Eigen::Vector3d& s) {
    return Eigen::Vector3d(s[1], s[2], -ki * s[0] - kp * s[1] - kv * s[2]);
  };
  return puma::testing::rk4(f, x0, t / steps, steps);
}

TEST(ComputedTorque, FeedbackFormReproducesTheLinearErrorDynamics) {
  const DynamicModel dm = robot();
  SimulationModel sm;
  sm.robot = dm;
  const auto ref = fast_motion();
  const double kp = 100, kv = 20, ki = 200;
  const JointPidGains g{Eigen::VectorXd::Constant(6, kp), Eigen::VectorXd::Constant(6, kv),
                        Eigen::VectorXd::Constant(6, ki)};
  const ComputedTorqueController c(dm, kAllJoints, ref, g, ModelPoint::actual_state);
  InitialState x0;
  x0.q_rad = ref->sample(0).q_rad + JointVector::Constant(-0.01);  // e(0) = +0.01 rad, at rest
  const SimulationResult r = simulate(sm, c, x0, options(1.0));
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  double worst = 0;
  for (const TraceSample& s : r.trace) {
    const JointVector e = ref->sample(s.t_s).q_rad - s.q_rad;
    const double predicted = linear_error(kp, kv, ki, 0.01, 0.0 - 0.0, s.t_s)[1];
    // q_dot^d(0) = 0 for the cosine reference, so e_dot(0) = 0.
    worst = std::max(worst, (e.array() - predicted).abs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-7);  // against |e(0)| = 1e-2
}

TEST(ComputedTorque, DesiredStateFeedForwardKeepsARobotStartedOnTheTrajectoryOnIt) {
  const DynamicModel dm = robot();
  SimulationModel sm;
  sm.robot = dm;
  const auto ref = fast_motion();
  const JointPidGains g{Eigen::VectorXd::Constant(6, 400), Eigen::VectorXd::Constant(6, 40),
                        Eigen::VectorXd::Constant(6, 200)};
  InitialState x0;
  x0.q_rad = ref->sample(0).q_rad;
  auto max_error = [&](const DynamicModel& estimate) {
    const ComputedTorqueController c(estimate, kAllJoints, ref, g, ModelPoint::desired_state);
    const SimulationResult r = simulate(sm, c, x0, options(1.0));
    EXPECT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    double worst = 0;
    for (const TraceSample& s : r.trace)
      worst = std::max(worst, (ref->sample(s.t_s).q_rad - s.q_rad).cwiseAbs().maxCoeff());
    return worst;
  };
  EXPECT_LT(max_error(dm), 1e-8);                     // exact model: Gamma^d is the torque needed
  EXPECT_GT(max_error(scaled_model(dm, 0.5)), 1e-3);  // 50 % error: only the PID corrects
}

TEST(DecentralisedPid, MaxInertiaDiagonalBoundsEverySampleAndIsReached) {
  const DynamicModel dm = robot();
  const JointVector lo = default_model().lower_limits_rad(),
                    hi = default_model().upper_limits_rad();
  const InertiaDiagonalMaximum m = max_inertia_diagonal(dm, lo, hi);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> U(0, 1);
  double sampled_max[kDof] = {0, 0, 0, 0, 0, 0};
  for (int s = 0; s < 3000; ++s) {
    JointVector q;
    for (int j = 0; j < kDof; ++j) q[j] = lo[j] + (hi[j] - lo[j]) * U(rng);
    const JointVector d = joint_space_inertia(dm, q).diagonal();
    for (int j = 0; j < kDof; ++j) sampled_max[j] = std::max(sampled_max[j], d[j]);
  }
  for (int j = 0; j < kDof; ++j) {
    const JointVector& qa = m.argmax_rad[static_cast<std::size_t>(j)];
    EXPECT_NEAR(joint_space_inertia(dm, qa)(j, j), m.a_kg_m2[j], 1e-12 * m.a_kg_m2[j])
        << "joint " << j + 1;
    EXPECT_GE(m.a_kg_m2[j], sampled_max[j]) << "joint " << j + 1;
    EXPECT_TRUE(((qa - lo).array() >= 0).all() && ((hi - qa).array() >= 0).all());
  }
}

TEST(DecentralisedPid, GainsPlaceATriplePoleOfThePerJointModel) {
  const DynamicModel dm = robot();
  JointVector a;
  a << 3.0, 5.0, 1.2, 0.2, 0.2, 0.2;
  const Eigen::VectorXd w = (Eigen::VectorXd(6) << 10, 12, 15, 20, 20, 20).finished();
  const JointPidGains g = decentralised_pid_gains(dm, a, kAllJoints, w);
  for (int j = 0; j < kDof; ++j) {
    const double Fv = dm.friction[static_cast<std::size_t>(j)].viscous_N_m_s_rad;
    // Roots of a s^3 + (Fv + Kv) s^2 + Kp s + Ki, (2.26) closed by (2.25), by the companion matrix.
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    C(0, 0) = -(Fv + g.Kv[j]) / a[j];
    C(0, 1) = -g.Kp[j] / a[j];
    C(0, 2) = -g.Ki[j] / a[j];
    C(1, 0) = 1;
    C(2, 1) = 1;
    const Eigen::VectorXcd roots = Eigen::EigenSolver<Eigen::Matrix3d>(C).eigenvalues();
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(std::abs(roots[k] + w[j]), 0.0, 1e-3 * w[j]) << "joint " << j + 1;
  }
}

TEST(DecentralisedPid, IntegralActionRemovesTheGravityError) {
  DynamicModel dm = robot();
  // Friction off: its smooth Coulomb sign is a stiff damper near rest that makes the last
  // approach a creep; the property under test is the integral against gravity.
  dm.options.include_friction = false;
  SimulationModel sm;
  sm.robot = dm;
  sm.free_joints = kPlanarFreeJoints;
  JointVector qd = JointVector::Zero();
  qd[1] = -0.6;
  qd[2] = 1.4;
  qd[4] = 0.3;
  const auto ref = std::make_shared<HoldJointReference>(qd);
  const InertiaDiagonalMaximum m = max_inertia_diagonal(dm, default_model().lower_limits_rad(),
                                                        default_model().upper_limits_rad(), 500);
  const JointPidGains g =
      decentralised_pid_gains(dm, m.a_kg_m2, kPlanarFreeJoints, Eigen::Vector3d(15, 15, 15));
  const DecentralisedPidController c(kPlanarFreeJoints, ref, g);
  InitialState x0;
  x0.q_rad = qd;
  x0.q_rad[1] += 0.05;
  const SimulationResult r = simulate(sm, c, x0, options(4.0));
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  EXPECT_LT((r.q_rad - qd).cwiseAbs().maxCoeff(), 1e-4);
  // and without the integral the gravity torque leaves a proportional error
  JointPidGains pd = g;
  pd.Ki.setZero();
  const DecentralisedPidController c_pd(kPlanarFreeJoints, ref, pd);
  const SimulationResult r_pd = simulate(sm, c_pd, x0, options(4.0));
  EXPECT_GT((r_pd.q_rad - qd).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace puma
