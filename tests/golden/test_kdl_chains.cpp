// The two KDL chains of tests/support/kdl_chain.hpp: built as specified from the model
// data, and the fast chain equivalent to the literal (oracle) one, kinematics and dynamics.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "golden/oracle_states.hpp"
#include "golden/tool_chains.hpp"
#include "support/kdl_chain.hpp"

namespace {

using puma::testing::kOracleTolerance;
using puma::testing::max_abs_difference;
using puma::testing::WorstCase;

TEST(KdlChains, OracleChainHasAFixedAndAJointSegmentPerJointThenTheTool) {
  const KDL::Chain chain = puma::testing::make_oracle_chain(puma::default_model(), 0.1);
  ASSERT_EQ(chain.getNrOfSegments(), 13u);
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  for (unsigned i = 0; i < 12; ++i)
    EXPECT_EQ(chain.getSegment(i).getJoint().getType(),
              i % 2 == 0 ? KDL::Joint::Fixed : KDL::Joint::RotZ)
        << "segment " << i;
  EXPECT_EQ(chain.getSegment(12).getJoint().getType(), KDL::Joint::Fixed);
  const KDL::Frame tool = chain.getSegment(12).getFrameToTip();
  EXPECT_EQ(tool.p, KDL::Vector(0, 0, 0.1));
  EXPECT_EQ(tool.M, KDL::Rotation::Identity());
}

TEST(KdlChains, OracleChainCarriesEachLinkInertiaInItsLinkFrame) {
  // The joint segments' tips are the modified-DH frames, so mass and COM read back as the
  // model data, and the inertia about the COM is recovered by the parallel-axis theorem.
  const puma::Model& model = puma::default_model();
  const KDL::Chain chain = puma::testing::make_oracle_chain(model, 0.0);
  for (int i = 0; i < puma::kDof; ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    const puma::LinkInertia& link = model.joints[i].link;
    const KDL::RigidBodyInertia& I = chain.getSegment(2 * i + 1).getInertia();
    EXPECT_EQ(I.getMass(), link.mass_kg);
    const Eigen::Vector3d c = link.com_m;
    if (link.mass_kg > 0) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(I.getCOG()(k), c(k), 1e-15);
    }
    Eigen::Matrix3d I_o;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) I_o(r, k) = I.getRotationalInertia().data[3 * r + k];
    const Eigen::Matrix3d I_c =
        I_o - link.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    EXPECT_LE(max_abs_difference(I_c, link.inertia_com_kg_m2), 1e-15);
  }
}

TEST(KdlChains, FastChainHasOneJointSegmentPerJoint) {
  const KDL::Chain chain = puma::testing::make_fast_chain(puma::default_model(), 0.1);
  ASSERT_EQ(chain.getNrOfSegments(), 6u);
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  for (unsigned i = 0; i < 6; ++i)
    EXPECT_EQ(chain.getSegment(i).getJoint().getType(), KDL::Joint::RotZ) << "segment " << i;
}

TEST(KdlChains, FastChainRejectsANonZeroFirstTwistOrLength) {
  puma::Model twisted = puma::default_model();
  twisted.joints[0].dh.alpha_prev_rad = 0.1;
  EXPECT_THROW(puma::testing::make_fast_chain(twisted, 0.0), std::invalid_argument);
  puma::Model offset = puma::default_model();
  offset.joints[0].dh.a_prev_m = 0.01;
  EXPECT_THROW(puma::testing::make_fast_chain(offset, 0.0), std::invalid_argument);
  // The literal chain has no such restriction.
  EXPECT_NO_THROW(puma::testing::make_oracle_chain(twisted, 0.0));
}

TEST(KdlChains, ChainsRejectANonFiniteToolLength) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(puma::testing::make_oracle_chain(puma::default_model(), nan), std::invalid_argument);
  EXPECT_THROW(puma::testing::make_fast_chain(puma::default_model(),
                                              std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

TEST(KdlChains, FastAndOracleChainsEndAtTheSameFrame) {
  const puma::Model& model = puma::default_model();
  for (const puma::testing::ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainFkSolverPos_recursive fk_oracle(tool.oracle), fk_fast(tool.fast);
    WorstCase worst;
    for (const auto& s : puma::testing::random_states(model)) {
      KDL::Frame a, b;
      ASSERT_GE(fk_oracle.JntToCart(puma::testing::to_kdl(s.q_rad), a), 0);
      ASSERT_GE(fk_fast.JntToCart(puma::testing::to_kdl(s.q_rad), b), 0);
      worst.update(max_abs_difference(puma::testing::from_kdl(a).matrix(),
                                      puma::testing::from_kdl(b).matrix()),
                   describe(s));
    }
    EXPECT_LE(worst.error, kOracleTolerance) << "worst at " << worst.where;
  }
}

TEST(KdlChains, FastAndOracleChainsHaveTheSameJointSpaceDynamics) {
  // Checks that moving each link inertia into the fast chain's tip frames kept the body:
  // inertia matrix, Coriolis/centrifugal vector and gravity vector agree.
  const puma::Model& model = puma::default_model();
  const KDL::Vector gravity(0, 0, -model.gravity_m_s2);
  const auto states = puma::testing::random_states(model);
  const auto rates = puma::testing::random_vectors(static_cast<int>(states.size()), 2.0, 7);
  for (const puma::testing::ToolChains& tool : puma::testing::tool_chains(model)) {
    SCOPED_TRACE(tool.trace());
    KDL::ChainDynParam dyn_oracle(tool.oracle, gravity), dyn_fast(tool.fast, gravity);
    WorstCase mass, coriolis, grav;
    KDL::JntSpaceInertiaMatrix M_a(6), M_b(6);
    KDL::JntArray c_a(6), c_b(6), g_a(6), g_b(6);
    for (std::size_t i = 0; i < states.size(); ++i) {
      const KDL::JntArray q = puma::testing::to_kdl(states[i].q_rad);
      const KDL::JntArray qd = puma::testing::to_kdl(rates[i]);
      ASSERT_GE(dyn_oracle.JntToMass(q, M_a), 0);
      ASSERT_GE(dyn_fast.JntToMass(q, M_b), 0);
      ASSERT_GE(dyn_oracle.JntToCoriolis(q, qd, c_a), 0);
      ASSERT_GE(dyn_fast.JntToCoriolis(q, qd, c_b), 0);
      ASSERT_GE(dyn_oracle.JntToGravity(q, g_a), 0);
      ASSERT_GE(dyn_fast.JntToGravity(q, g_b), 0);
      mass.update(max_abs_difference(M_a.data, M_b.data), describe(states[i]));
      coriolis.update(max_abs_difference(c_a.data, c_b.data), describe(states[i]));
      grav.update(max_abs_difference(g_a.data, g_b.data), describe(states[i]));
    }
    EXPECT_LE(mass.error, kOracleTolerance) << "inertia matrix, worst at " << mass.where;
    EXPECT_LE(coriolis.error, kOracleTolerance) << "Coriolis, worst at " << coriolis.where;
    EXPECT_LE(grav.error, kOracleTolerance) << "gravity, worst at " << grav.where;
  }
}

}  // namespace
