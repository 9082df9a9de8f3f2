// The KDL conventions tests/support/kdl_chain.cpp relies on, pinned on one- and two-segment
// chains whose answers are worked out by hand below. If a KDL upgrade changed one of them,
// these fail before any oracle comparison silently goes wrong.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

#include "support/kdl_chain.hpp"

namespace {

constexpr double kExact = 1e-14;

TEST(KdlConventions, RigidBodyInertiaTakesTheInertiaAboutTheCom) {
  // A body of mass m with its COM at c from the reference point and inertia I_c about the
  // COM must report, about the reference point, I_o = I_c + m (|c|^2 1 - c c^T).
  const double m = 2.5;
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  Eigen::Matrix3d I_c;
  // clang-format off
  I_c << 0.4, 0.01, 0.02,
         0.01, 0.5, 0.03,
         0.02, 0.03, 0.6;
  // clang-format on
  const KDL::RigidBodyInertia I(
      m, KDL::Vector(c.x(), c.y(), c.z()),
      KDL::RotationalInertia(I_c(0, 0), I_c(1, 1), I_c(2, 2), I_c(0, 1), I_c(0, 2), I_c(1, 2)));
  const Eigen::Matrix3d expected =
      I_c + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const KDL::RotationalInertia I_o = I.getRotationalInertia();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(I_o.data[3 * r + k], expected(r, k), kExact);
  EXPECT_DOUBLE_EQ(I.getMass(), m);
  EXPECT_NEAR(I.getCOG().x(), c.x(), kExact);
  EXPECT_NEAR(I.getCOG().y(), c.y(), kExact);
  EXPECT_NEAR(I.getCOG().z(), c.z(), kExact);
}

TEST(KdlConventions, SegmentInertiaIsReferredToTheSegmentTip) {
  // A point mass m placed at the origin of the tip frame of a RotY segment whose tip is at
  // L along x: at q = 0, with gravity -g z, the potential is V = -m g L sin(q), so the
  // gravity torque is dV/dq = -m g L. Were the inertia referred to the joint, it would be 0.
  const double m = 3.0, L = 0.7, g = 9.81;
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY), KDL::Frame(KDL::Vector(L, 0, 0)),
                                KDL::RigidBodyInertia(m)));
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -g));
  KDL::JntArray q(1), tau(1);
  ASSERT_EQ(dyn.JntToGravity(q, tau), 0);
  EXPECT_NEAR(tau(0), -m * g * L, 1e-12);
}

TEST(KdlConventions, JacobianRowsAreLinearThenAngularAtTheTipInTheBaseFrame) {
  // Base -> fixed RotX(+90 deg) at height 0.5 -> RotZ joint -> tip 1 m along the joint
  // frame's x. At q = 0: the joint axis in the base is RotX(90) z = (0, -1, 0) through
  // (0, 0, 0.5); the tip is at (1, 0, 0.5). Tip velocity per unit rate:
  // (0, -1, 0) x (1, 0, 0) = (0, 0, 1). So the column is (0, 0, 1, 0, -1, 0).
  // (At the joint origin the linear part would be 0; in tip axes it would differ.)
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                   KDL::Frame(KDL::Rotation::RotX(std::numbers::pi / 2), KDL::Vector(0, 0, 0.5))));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(1, 0, 0))));
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray q(1);
  KDL::Jacobian J(1);
  ASSERT_EQ(solver.JntToJac(q, J), 0);
  const double expected[6] = {0, 0, 1, 0, -1, 0};
  for (int r = 0; r < 6; ++r) EXPECT_NEAR(J(r, 0), expected[r], kExact) << "row " << r;
}

TEST(KdlConventions, FrameConversionsRoundTripEntryByEntry) {
  puma::Pose X = puma::Pose::Identity();
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() << 0.1, -0.2, 0.3;
  const KDL::Frame F = puma::testing::to_kdl(X);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(F.M(r, c), X.linear()(r, c));
    EXPECT_EQ(F.p(r), X.translation()(r));
  }
  EXPECT_EQ((puma::testing::from_kdl(F).matrix() - X.matrix()).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
