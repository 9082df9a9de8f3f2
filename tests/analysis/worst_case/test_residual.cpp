// The residual of residual.hpp against independent computations: the regressor-linear part
// against perturbed_model + inverse_dynamics (Newton-Euler), the DNL residual (3.25) and the
// passive identity against the closed-loop acceleration of the real controller and plant, the
// analytic gradients against central differences.
#include <gtest/gtest.h>

#include <memory>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/plant.hpp"
#include "residual.hpp"
#include "states.hpp"
#include "support/robot_with_tool.hpp"

namespace puma::worst_case {
namespace {

using puma::testing::robot_with_tool;

struct Case {
  ControlSpace space;
  std::vector<int> free_joints;
  JointVector q, qd, qdd;
};

std::vector<Case> cases() {
  Case planar{ControlSpace::planar, kPlanarFreeJoints, JointVector::Zero(), JointVector::Zero(),
              JointVector::Zero()};
  planar.q << 0, -0.9, 2.4, 0, 0.5, 0;
  planar.qd << 0, 0.7, -1.1, 0, 0.4, 0;
  planar.qdd << 0, 2.0, 3.0, 0, -1.5, 0;
  Case spatial{ControlSpace::spatial, kAllJoints, JointVector::Zero(), JointVector::Zero(),
               JointVector::Zero()};
  spatial.q << 0.4, -0.8, 2.2, 0.5, 0.9, -0.3;
  spatial.qd << 0.3, -0.6, 0.8, 1.1, -0.7, 0.5;
  spatial.qdd << 1.0, -2.0, 1.5, 3.0, -2.5, 2.0;
  return {planar, spatial};
}

Eigen::VectorXd some_delta(int n, double scale) {
  Eigen::VectorXd d(n);
  for (int k = 0; k < n; ++k) d(k) = scale * std::sin(1.7 * k + 0.3);
  return d;
}

ArmState state_of(const DynamicModel& dm, const Case& c) {
  const ReferenceSample ref =
      ConstantPoseReference(c.space, forward_kinematics(dm.kinematics, c.q)).sample(0);
  return arm_state(dm.kinematics, c.free_joints, c.space, ref, c.q, c.qd, c.qdd);
}

// A constant-pose reference 0.01 rad per free joint away from the case's q, so that e != 0
// (P = I).
std::shared_ptr<ConstantPoseReference> reference_near(const DynamicModel& dm, const Case& c) {
  JointVector q_target = c.q;
  for (int j : c.free_joints) q_target(j) += 0.01;
  return std::make_shared<ConstantPoseReference>(c.space,
                                                 forward_kinematics(dm.kinematics, q_target));
}

// The real controller on the real plant `dm` at the case's q, q_dot (controller state 0):
// what the controller computes and the joint acceleration its torque gives the plant.
struct ClosedLoop {
  HybridEvaluation evaluation;
  JointVector qdd_rad_s2;
};

ClosedLoop closed_loop(const HybridController& ctl, const DynamicModel& dm, const Case& c) {
  const std::vector<double> state(1, 0.0);
  ControllerInput in;
  in.q_rad = c.q;
  in.qd_rad_s = c.qd;
  in.state = state;
  SimulationModel sm;
  sm.robot = dm;
  sm.free_joints = c.free_joints;
  return {ctl.evaluate(in), plant_rates(sm, 0, c.q, c.qd, 0, 0, false, ctl.torque(in)).qdd_rad_s2};
}

TEST(WorstCaseResidual, RegressorLinearPartEqualsInverseDynamicsOfThePerturbedModel) {
  DynamicModel dm = robot_with_tool();
  dm.options.include_friction = false;
  for (const Case& c : cases()) {
    ResidualSetup s{dm, c.free_joints, PositionLaw::dnl, {}, nonzero_parameters(dm)};
    const ResidualAtState r(s, state_of(dm, c));
    const Eigen::VectorXd d = some_delta(r.dimension(), 0.7);
    // Y (chi - chi_hat) by Newton-Euler on the two models, no regressor involved.
    const JointVector direct =
        inverse_dynamics(dm, c.q, c.qd, c.qdd) -
        inverse_dynamics(perturbed_model(dm, full_delta(s, d)), c.q, c.qd, c.qdd);
    const Eigen::VectorXd expected = direct(c.free_joints);
    EXPECT_LT((r.W() * d - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
    ASSERT_GT(expected.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(WorstCaseResidual, ZeroParametersAreExcludedAndTheRestCount) {
  const DynamicModel dm = robot_with_tool();
  const std::vector<int> k = nonzero_parameters(dm);
  const ParameterVector chi = parameter_vector(dm);
  int zeros = 0;
  for (int i = 0; i < kParameterCount; ++i) zeros += chi(i) == 0.0 ? 1 : 0;
  EXPECT_EQ(static_cast<int>(k.size()) + zeros, kParameterCount);
  EXPECT_GT(zeros, 0);  // link 1 has no mass: its first moments are exactly zero
  for (int i : k) EXPECT_NE(chi(i), 0.0);
}

// (3.25) re-derived: with the real DNL controller (perturbed estimate) and the real plant at
// a random state, the closed-loop P e_dd + K_v P e_d + K_p P e equals f.
TEST(WorstCaseResidual, DnlResidualIsTheClosedLoopErrorDynamicsOfTheRealController) {
  const DynamicModel dm =
      robot_with_tool();  // friction on, compensated by the estimate (scenarios)
  for (const Case& c : cases()) {
    ResidualSetup s{dm, c.free_joints, PositionLaw::dnl, {}, nonzero_parameters(dm)};
    const Eigen::VectorXd d = some_delta(static_cast<int>(s.active.size()), 0.5);
    const DynamicModel est = estimate_for(s, d);
    const auto ref = reference_near(dm, c);
    const int m = task_dimension(c.space);
    const TaskVector Kp = TaskVector::Constant(m, 25000), Kv = TaskVector::Constant(m, 158);
    const HybridController ctl(est, c.free_joints, ref, DnlGains{Kp, Kv}, {});
    const auto [ev, qdd] = closed_loop(ctl, dm, c);
    const TaskCoordinates& tc = ev.coordinates;
    const Eigen::VectorXd qdd_f = qdd(c.free_joints);
    const TaskVector e_dd = tc.Xd_ddot - (tc.J * qdd_f + tc.J_dot_qdot);
    const TaskVector lhs = e_dd + Kv.cwiseProduct(tc.e_X_dot) + Kp.cwiseProduct(tc.e_X);
    // f at the plant's own acceleration.
    const ResidualAtState r(
        s, arm_state(dm.kinematics, c.free_joints, c.space, ref->sample(0), c.q, c.qd, qdd));
    const Eigen::VectorXd f = r.residual(d);
    EXPECT_LT((lhs - f).cwiseAbs().maxCoeff(), 1e-8 * f.cwiseAbs().maxCoeff())
        << "lhs " << lhs.transpose() << "\nf   " << f.transpose();
    ASSERT_GT(f.cwiseAbs().maxCoeff(), 0.1);
  }
}

// The passive law: A_hat r_d + (C_hat + K_D) r = -W delta exactly, with r_d = q_dd - q_dd_r
// from the real controller and plant; so the quasi-static f = P J (C_hat + K_D)^-1 W delta.
TEST(WorstCaseResidual, PassiveResidualSatisfiesTheReferenceErrorDynamicsOfTheRealController) {
  const DynamicModel dm = robot_with_tool();
  for (const Case& c : cases()) {
    const auto n = static_cast<Eigen::Index>(c.free_joints.size());
    const Eigen::VectorXd K_D = Eigen::VectorXd::Constant(n, 500);
    ResidualSetup s{dm, c.free_joints, PositionLaw::passive, K_D, nonzero_parameters(dm)};
    const Eigen::VectorXd d = some_delta(static_cast<int>(s.active.size()), 0.5);
    const DynamicModel est = estimate_for(s, d);
    const auto ref = reference_near(dm, c);
    const int m = task_dimension(c.space);
    const HybridController ctl(est, c.free_joints, ref,
                               PassiveGains{TaskVector::Constant(m, 100), K_D}, {});
    const auto [ev, qdd] = closed_loop(ctl, dm, c);
    const Eigen::VectorXd rdot = Eigen::VectorXd(qdd(c.free_joints)) - ev.qdd_reference_rad_s2;
    const Eigen::MatrixXd A_hat = joint_space_inertia(est, c.q)(c.free_joints, c.free_joints);
    const ResidualAtState r(
        s, arm_state(dm.kinematics, c.free_joints, c.space, ref->sample(0), c.q, c.qd, qdd));
    const Eigen::VectorXd lhs = A_hat * rdot + r.matrix(d) * ev.r_rad_s;
    const Eigen::VectorXd rhs = -(r.W() * d);
    EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), 1e-8 * rhs.cwiseAbs().maxCoeff());
    ASSERT_GT(rhs.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(WorstCaseResidual, GradientsMatchCentralDifferences) {
  const DynamicModel dm = robot_with_tool();
  for (const Case& c : cases())
    for (PositionLaw law : {PositionLaw::dnl, PositionLaw::passive}) {
      const auto n = static_cast<Eigen::Index>(c.free_joints.size());
      ResidualSetup s{dm, c.free_joints, law, Eigen::VectorXd::Constant(n, 300),
                      nonzero_parameters(dm)};
      const ResidualAtState r(s, state_of(dm, c));
      const Eigen::VectorXd d = some_delta(r.dimension(), 0.4);
      for (int i = 0; i < r.directions(); ++i) {
        Eigen::VectorXd g;
        r.component(i, d, &g);
        Eigen::VectorXd gr;
        r.inertia_ratio(d, &gr);
        double worst = 0, worst_rho = 0;
        const double h = 1e-6;
        for (int k = 0; k < r.dimension(); ++k) {
          Eigen::VectorXd dp = d, dm_ = d;
          dp(k) += h;
          dm_(k) -= h;
          worst = std::max(
              worst,
              std::abs((r.component(i, dp, nullptr) - r.component(i, dm_, nullptr)) / (2 * h) -
                       g(k)));
          worst_rho = std::max(
              worst_rho,
              std::abs((r.inertia_ratio(dp, nullptr) - r.inertia_ratio(dm_, nullptr)) / (2 * h) -
                       gr(k)));
        }
        EXPECT_LT(worst, 1e-6 * std::max(1.0, g.cwiseAbs().maxCoeff()))
            << to_string(law) << " direction " << i;
        EXPECT_LT(worst_rho, 1e-6);
        ASSERT_GT(g.cwiseAbs().maxCoeff(), 1e-6);
      }
    }
}

}  // namespace
}  // namespace puma::worst_case
