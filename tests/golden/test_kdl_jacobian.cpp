// The geometric Jacobian (1.70), moved to the tool point (1.68), and its time derivative
// (1.72), against KDL's ChainJntToJacSolver and ChainJntToJacDotSolver.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarrayvel.hpp>

#include "golden/oracle_states.hpp"
#include "golden/tool_chains.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/kdl_chain.hpp"

namespace {

using puma::JacobianFrame;
using puma::JacobianPoint;
using puma::testing::kOracleTolerance;
using puma::testing::max_abs_difference;
using puma::testing::NamedState;
using puma::testing::ToolChains;
using puma::testing::WorstCase;

constexpr int kOracleSegmentsToFrameSix = 12;  // segments 0..11 end at frame 6

std::vector<NamedState> all_states() {
  return puma::testing::named_and_random_states(puma::default_model());
}

// J_0E (tool point, base frame) against KDL's Jacobian of both chains.
TEST(KdlOracle,
     ToolPointJacobianInTheBaseFrameAgreesAtNamedPosesAndRandomStatesInsideTheJointLimits) {
  const puma::Model& model = puma::default_model();
  const std::vector<NamedState> states = all_states();
  for (const ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainJntToJacSolver jac_oracle(tool.oracle), jac_fast(tool.fast);
    KDL::Jacobian J_oracle(puma::kDof), J_fast(puma::kDof);
    WorstCase vs_oracle, vs_fast;
    for (const NamedState& s : states) {
      const KDL::JntArray q = puma::testing::to_kdl(s.q_rad);
      ASSERT_GE(jac_oracle.JntToJac(q, J_oracle), 0);
      ASSERT_GE(jac_fast.JntToJac(q, J_fast), 0);
      const puma::Matrix6 J =
          puma::geometric_jacobian(tool.p, s.q_rad, JacobianPoint::tool, JacobianFrame::base);
      vs_oracle.update(max_abs_difference(J, puma::testing::from_kdl(J_oracle)), describe(s));
      vs_fast.update(max_abs_difference(J, puma::testing::from_kdl(J_fast)), describe(s));
    }
    EXPECT_LE(vs_oracle.error, kOracleTolerance) << "vs oracle chain, worst at " << vs_oracle.where;
    EXPECT_LE(vs_fast.error, kOracleTolerance) << "vs fast chain, worst at " << vs_fast.where;
  }
}

TEST(KdlOracle, WristPointJacobianAgreesWithTheOracleJacobianAtFrameSix) {
  const ToolChains tool = puma::testing::tool_chains_at(puma::default_model(), 0.1);
  KDL::ChainJntToJacSolver solver(tool.oracle);
  KDL::Jacobian J_kdl(puma::kDof);
  WorstCase worst;
  for (const NamedState& s : all_states()) {
    ASSERT_GE(solver.JntToJac(puma::testing::to_kdl(s.q_rad), J_kdl, kOracleSegmentsToFrameSix), 0);
    const puma::Matrix6 J =
        puma::geometric_jacobian(tool.p, s.q_rad, JacobianPoint::wrist, JacobianFrame::base);
    worst.update(max_abs_difference(J, puma::testing::from_kdl(J_kdl)), describe(s));
  }
  EXPECT_LE(worst.error, kOracleTolerance) << "worst at " << worst.where;
}

TEST(KdlOracle, ToolPointJacobianInTheToolFrameAgreesWithTheOracleRotatedIntoFrameE) {
  const ToolChains tool = puma::testing::tool_chains_at(puma::default_model(), 0.1);
  KDL::ChainJntToJacSolver solver(tool.oracle);
  KDL::ChainFkSolverPos_recursive fk(tool.oracle);
  KDL::Jacobian J_kdl(puma::kDof);
  WorstCase worst;
  for (const NamedState& s : all_states()) {
    const KDL::JntArray q = puma::testing::to_kdl(s.q_rad);
    KDL::Frame X_0E;
    ASSERT_GE(fk.JntToCart(q, X_0E), 0);
    ASSERT_GE(solver.JntToJac(q, J_kdl), 0);
    J_kdl.changeBase(X_0E.M.Inverse());  // both halves expressed in frame E
    const puma::Matrix6 J =
        puma::geometric_jacobian(tool.p, s.q_rad, JacobianPoint::tool, JacobianFrame::tool);
    worst.update(max_abs_difference(J, puma::testing::from_kdl(J_kdl)), describe(s));
  }
  EXPECT_LE(worst.error, kOracleTolerance) << "worst at " << worst.where;
}

TEST(KdlOracle, JacobianDerivativeAndJdotQdotAgreeAtRandomStatesAndRates) {
  // KDL's hybrid representation: base frame, reference point the chain tip (frame E).
  const puma::Model& model = puma::default_model();
  const auto states = puma::testing::random_states(model);
  const auto rates = puma::testing::random_vectors(static_cast<int>(states.size()), 2.0, 11);
  for (const ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainJntToJacDotSolver solver(tool.oracle);
    solver.setHybridRepresentation();
    KDL::Jacobian Jdot_kdl(puma::kDof);
    WorstCase worst_jdot, worst_jdot_qdot;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const KDL::JntArrayVel qv(puma::testing::to_kdl(states[i].q_rad),
                                puma::testing::to_kdl(rates[i]));
      KDL::Twist jdot_qdot_kdl;
      ASSERT_GE(solver.JntToJacDot(qv, Jdot_kdl), 0);
      ASSERT_GE(solver.JntToJacDot(qv, jdot_qdot_kdl), 0);
      puma::Vector6 a_kdl;
      for (int r = 0; r < 6; ++r) a_kdl[r] = jdot_qdot_kdl[r];  // vel, then rot
      const puma::Matrix6 Jdot = puma::geometric_jacobian_derivative(tool.p, states[i].q_rad,
                                                                     rates[i], JacobianPoint::tool);
      const puma::Vector6 a =
          puma::jdot_qdot(tool.p, states[i].q_rad, rates[i], JacobianPoint::tool);
      worst_jdot.update(max_abs_difference(Jdot, puma::testing::from_kdl(Jdot_kdl)),
                        describe(states[i]));
      worst_jdot_qdot.update(max_abs_difference(a, a_kdl), describe(states[i]));
    }
    EXPECT_LE(worst_jdot.error, kOracleTolerance) << "J_dot, worst at " << worst_jdot.where;
    EXPECT_LE(worst_jdot_qdot.error, kOracleTolerance)
        << "J_dot q_dot, worst at " << worst_jdot_qdot.where;
  }
}

}  // namespace
