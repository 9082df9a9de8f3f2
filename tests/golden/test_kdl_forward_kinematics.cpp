// Forward kinematics, closed form (1.11)-(1.13) and DH product (1.10), against KDL's
// ChainFkSolverPos_recursive on chains built from the model data alone.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include "golden/oracle_states.hpp"
#include "golden/tool_chains.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "support/kdl_chain.hpp"

namespace {

using puma::testing::kOracleTolerance;
using puma::testing::max_abs_difference;
using puma::testing::NamedState;
using puma::testing::ToolChains;
using puma::testing::WorstCase;

// X_0E from both of our forward kinematics against KDL on both chains, at every state.
TEST(KdlOracle, ForwardKinematicsAgreesAtNamedPosesAndRandomStatesInsideTheJointLimits) {
  const puma::Model& model = puma::default_model();
  const std::vector<NamedState> states = puma::testing::named_and_random_states(model);
  for (const ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainFkSolverPos_recursive fk_oracle(tool.oracle), fk_fast(tool.fast);
    WorstCase closed_vs_oracle, closed_vs_fast, dh_vs_oracle, dh_vs_fast;
    for (const NamedState& s : states) {
      KDL::Frame F_oracle, F_fast;
      ASSERT_GE(fk_oracle.JntToCart(puma::testing::to_kdl(s.q_rad), F_oracle), 0);
      ASSERT_GE(fk_fast.JntToCart(puma::testing::to_kdl(s.q_rad), F_fast), 0);
      const Eigen::Matrix4d X_oracle = puma::testing::from_kdl(F_oracle).matrix();
      const Eigen::Matrix4d X_fast = puma::testing::from_kdl(F_fast).matrix();
      const Eigen::Matrix4d X_closed = puma::forward_kinematics(tool.p, s.q_rad).matrix();
      const Eigen::Matrix4d X_dh = puma::forward_kinematics_dh(tool.p, s.q_rad).matrix();
      const std::string where = describe(s);
      closed_vs_oracle.update(max_abs_difference(X_closed, X_oracle), where);
      closed_vs_fast.update(max_abs_difference(X_closed, X_fast), where);
      dh_vs_oracle.update(max_abs_difference(X_dh, X_oracle), where);
      dh_vs_fast.update(max_abs_difference(X_dh, X_fast), where);
    }
    EXPECT_LE(closed_vs_oracle.error, kOracleTolerance)
        << "closed form vs oracle chain, worst at " << closed_vs_oracle.where;
    EXPECT_LE(closed_vs_fast.error, kOracleTolerance)
        << "closed form vs fast chain, worst at " << closed_vs_fast.where;
    EXPECT_LE(dh_vs_oracle.error, kOracleTolerance)
        << "DH product vs oracle chain, worst at " << dh_vs_oracle.where;
    EXPECT_LE(dh_vs_fast.error, kOracleTolerance)
        << "DH product vs fast chain, worst at " << dh_vs_fast.where;
  }
}

TEST(KdlOracle, EveryLinkFrameAgreesWithTheOracleSegmentFrames) {
  // Segment 2i+1 of the oracle chain ends at modified-DH frame i+1; the last at frame E.
  const puma::Model& model = puma::default_model();
  const std::vector<NamedState> states = puma::testing::named_and_random_states(model);
  for (const ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainFkSolverPos_recursive fk(tool.oracle);
    std::vector<KDL::Frame> segment_frames(tool.oracle.getNrOfSegments());
    std::vector<WorstCase> worst(puma::kDof + 1);
    for (const NamedState& s : states) {
      ASSERT_GE(fk.JntToCart(puma::testing::to_kdl(s.q_rad), segment_frames), 0);
      const puma::LinkFrames f = puma::link_frames(tool.p, s.q_rad);
      for (int i = 0; i <= puma::kDof; ++i) {
        const KDL::Frame& F = i < puma::kDof ? segment_frames[2 * i + 1] : segment_frames.back();
        worst[i].update(max_abs_difference(f.X_0i[i].matrix(), puma::testing::from_kdl(F).matrix()),
                        describe(s));
      }
    }
    for (int i = 0; i <= puma::kDof; ++i)
      EXPECT_LE(worst[i].error, kOracleTolerance)
          << (i < puma::kDof ? "X_0" + std::to_string(i + 1) : std::string("X_0E")) << ", worst at "
          << worst[i].where;
  }
}

TEST(KdlOracle, WristCentreIsTheOriginOfOracleFrameSix) {
  const puma::Model& model = puma::default_model();
  const std::vector<NamedState> states = puma::testing::named_and_random_states(model);
  const ToolChains tool = puma::testing::tool_chains_at(model, 0.1);
  KDL::ChainFkSolverPos_recursive fk(tool.oracle);
  WorstCase worst;
  for (const NamedState& s : states) {
    KDL::Frame F_06;
    ASSERT_GE(fk.JntToCart(puma::testing::to_kdl(s.q_rad), F_06, 12), 0);  // segments 0..11
    worst.update(max_abs_difference(puma::wrist_centre(tool.p, s.q_rad),
                                    puma::testing::from_kdl(F_06).translation()),
                 describe(s));
  }
  EXPECT_LE(worst.error, kOracleTolerance) << "worst at " << worst.where;
}

}  // namespace
