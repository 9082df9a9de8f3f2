// The closed-form reduced dynamics (lib/puma560/planar/planar_dynamics) against the 6-DOF library
// (CRBA inertia, Christoffel Coriolis matrix, RNEA) at theta1 = theta4 = theta6 = 0.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/planar/planar_dynamics.hpp"
#include "puma560/planar/reduced_dynamics.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

std::vector<PlanarJoints> random_planar(const std::vector<JointVector>& v) {
  std::vector<PlanarJoints> out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(planar_joints_of(x));
  return out;
}

PlanarMatrix submatrix(const Matrix6& M) {
  PlanarMatrix B;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) B(r, c) = M(kPlanarJointIndex[r], kPlanarJointIndex[c]);
  return B;
}

double rel(const PlanarMatrix& a, const PlanarMatrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

DynamicModel model_with(bool rotor, bool friction, double l6) {
  Model m = default_model();
  m.tool_length_m = l6;
  DynamicModel dm = dynamic_model(m);
  dm.options.include_rotor_inertia = rotor;
  dm.options.include_friction = friction;
  return dm;
}

TEST(PlanarDynamics, InertiaEqualsThe235SubmatrixOfTheSixDofInertia) {
  for (bool rotor : {true, false}) {
    const DynamicModel dm = model_with(rotor, false, 0.1);
    const PlanarDynamicParameters dp = planar_dynamic_parameters(dm);
    for (const auto& q : random_planar(testing::random_configurations(default_model(), 300, 301))) {
      const PlanarMatrix A = planar_dynamic_terms(dp, q, PlanarJoints::Zero()).A;
      EXPECT_LT(rel(A, submatrix(joint_space_inertia(dm, embed_planar_joints(q)))), 1e-13)
          << q.transpose();
      EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(PlanarDynamics, CoriolisMatrixEqualsThe235SubmatrixOfTheSixDofChristoffelMatrix) {
  const DynamicModel dm = model_with(true, false, 0.1);
  const PlanarDynamicParameters dp = planar_dynamic_parameters(dm);
  const auto qs = random_planar(testing::random_configurations(default_model(), 300, 302));
  const auto qds = random_planar(testing::random_vectors(300, 3.0, 303));
  for (int i = 0; i < 300; ++i) {
    const PlanarMatrix C = planar_dynamic_terms(dp, qs[i], qds[i]).C;
    const Matrix6 C6 = coriolis_matrix(dm, embed_planar_joints(qs[i]), embed_planar_joints(qds[i]));
    EXPECT_LT(rel(C, submatrix(C6)), 1e-13);
    // And C q_dot is the velocity term of the Newton-Euler model.
    const JointVector h6 =
        coriolis_centrifugal_torque(dm, embed_planar_joints(qs[i]), embed_planar_joints(qds[i]));
    EXPECT_LT((C * qds[i] - planar_joints_of(h6)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PlanarDynamics, GravityEqualsRows235OfTheSixDofGravityTorque) {
  const DynamicModel dm = model_with(true, false, 0.1);
  const PlanarDynamicParameters dp = planar_dynamic_parameters(dm);
  for (const auto& q : random_planar(testing::random_configurations(default_model(), 300, 304))) {
    const PlanarJoints g = planar_dynamic_terms(dp, q, PlanarJoints::Zero()).g;
    EXPECT_LT(
        (g - planar_joints_of(gravity_torque(dm, embed_planar_joints(q)))).cwiseAbs().maxCoeff(),
        1e-12);
  }
}

TEST(PlanarDynamics, ExtractedReducedTermsEqualTheClosedForm) {
  const DynamicModel dm = model_with(true, true, 0.0);
  const PlanarDynamicParameters dp = planar_dynamic_parameters(dm);
  const PlanarJoints q(-1.1, 2.6, 0.7), qd(0.5, -1.2, 0.8);
  const PlanarDynamicTerms a = planar_dynamic_terms(dp, q, qd),
                           b = reduced_dynamic_terms(dm, q, qd);
  EXPECT_LT(rel(a.A, b.A), 1e-13);
  EXPECT_LT(rel(a.C, b.C), 1e-13);
  EXPECT_LT((a.g - b.g).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PlanarDynamics, InverseDynamicsEqualsRows235OfNewtonEulerWithFrictionAndToolWrench) {
  const DynamicModel dm = model_with(true, true, 0.1);
  const PlanarDynamicParameters dp = planar_dynamic_parameters(dm);
  const auto qs = random_planar(testing::random_configurations(default_model(), 200, 305));
  const auto qds = random_planar(testing::random_vectors(200, 2.0, 306));
  const auto qdds = random_planar(testing::random_vectors(200, 5.0, 307));
  const PlanarWrench F(3.0, -10.0, 0.4);  // (fx, fz, my) at E, frame 0
  ToolWrench F6;
  F6 << F[0], 0, F[1], 0, F[2], 0;
  for (int i = 0; i < 200; ++i) {
    const JointVector tau6 =
        inverse_dynamics(dm, embed_planar_joints(qs[i]), embed_planar_joints(qds[i]),
                         embed_planar_joints(qdds[i]), F6);
    const PlanarJoints tau = planar_inverse_dynamics(dp, qs[i], qds[i], qdds[i], F);
    EXPECT_LT((tau - planar_joints_of(tau6)).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(PlanarDynamics, InertiaDerivativeMinusTwiceCIsSkewSymmetric) {
  const PlanarDynamicParameters dp = planar_dynamic_parameters(model_with(true, false, 0.1));
  const auto qs = random_planar(testing::random_configurations(default_model(), 200, 308));
  const auto qds = random_planar(testing::random_vectors(200, 2.0, 309));
  const double h = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const PlanarMatrix Ad = (planar_dynamic_terms(dp, qs[i] + h * qds[i], qds[i]).A -
                             planar_dynamic_terms(dp, qs[i] - h * qds[i], qds[i]).A) /
                            (2 * h);
    const PlanarMatrix N = Ad - 2 * planar_dynamic_terms(dp, qs[i], qds[i]).C;
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(PlanarDynamics, ForwardDynamicsInvertsInverseDynamics) {
  const PlanarDynamicParameters dp = planar_dynamic_parameters(model_with(true, true, 0.1));
  const auto qs = random_planar(testing::random_configurations(default_model(), 100, 310));
  const auto qds = random_planar(testing::random_vectors(100, 2.0, 311));
  const auto qdds = random_planar(testing::random_vectors(100, 5.0, 312));
  const PlanarWrench F(-2.0, 7.0, 0.1);
  for (int i = 0; i < 100; ++i) {
    const PlanarJoints tau = planar_inverse_dynamics(dp, qs[i], qds[i], qdds[i], F);
    EXPECT_LT((planar_forward_dynamics(dp, qs[i], qds[i], tau, F) - qdds[i]).cwiseAbs().maxCoeff(),
              1e-9);
  }
}

TEST(PlanarDynamics, Joint1NeedsAHoldingTorqueWhileTheArmMovesJoints4And6DoNot) {
  // The thesis sets the torques of joints 1, 4, 6 to zero (§3.3). Rows 1, 4, 6 of the
  // 6-DOF Newton-Euler model say what holding those joints at zero really takes.
  const DynamicModel dm = model_with(true, false, 0.1);
  const PlanarJoints q(-1.1, 2.6, 0.7), qd(0.5, -1.2, 0.8), qdd(0.3, 0.2, -0.4);
  const Eigen::Vector3d moving = locked_joint_torques(dm, q, qd, qdd);
  const Eigen::Vector3d still =
      locked_joint_torques(dm, q, PlanarJoints::Zero(), PlanarJoints::Zero());
  EXPECT_GT(std::abs(moving[0]), 1e-3);  // joint 1: A_1j qdd_j and velocity coupling
  EXPECT_NEAR(moving[1], 0.0, 1e-12);
  EXPECT_NEAR(moving[2], 0.0, 1e-12);
  EXPECT_LT(still.cwiseAbs().maxCoeff(), 1e-12);  // gravity does not load joints 1, 4, 6
}

TEST(PlanarDynamics, RejectsNonFiniteInput) {
  const PlanarDynamicParameters dp = planar_dynamic_parameters(model_with(true, true, 0.1));
  const PlanarJoints ok(0.1, 0.2, 0.3), bad(0.1, std::numeric_limits<double>::infinity(), 0.3);
  EXPECT_THROW(planar_dynamic_terms(dp, bad, ok), std::invalid_argument);
  EXPECT_THROW(planar_dynamic_terms(dp, ok, bad), std::invalid_argument);
  EXPECT_THROW(planar_inverse_dynamics(dp, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(planar_forward_dynamics(dp, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(planar_inverse_dynamics(dp, ok, ok, ok, bad), std::invalid_argument);
}

}  // namespace
}  // namespace puma
