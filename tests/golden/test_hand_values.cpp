// Values worked out by hand from Table 1.1 (SPEC.md), checked against both of our forward
// kinematics, the wrist-centre formula, the Jacobian and the KDL oracle chain. The numbers
// below are typed from the table, never produced by code.
//
// Table 1.1 lengths (m): a2 = 0.4318, a3 = -0.0203, d2 = 0.2435, d3 = -0.0934, d4 = 0.4331;
// twists alpha_0..alpha_5 = 0, -90, 0, +90, -90, +90 degrees.
// T(i-1,i) = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i), so the origin of
// frame i in frame i-1 is (a_{i-1}, -sin(alpha_{i-1}) d_i, cos(alpha_{i-1}) d_i) and
// R(i-1,i) = RotX(alpha_{i-1}) RotZ(theta_i). With RotX(+-90) = [1 0 0; 0 0 -+1; 0 +-1 0].
//
// qz = 0. Every RotZ(theta_i) is the identity, so
//   R_06 = RotX(0) RotX(-90) RotX(0) RotX(+90) RotX(-90) RotX(+90) = I:
// the twists cancel in pairs (RotX(-90) RotX(+90) = I, twice). Axes in frame 0:
//   z1 = z0 = (0,0,1); R_02 = R_03 = RotX(-90) so z2 = z3 = RotX(-90) e_z = (0,1,0);
//   R_04 = I so z4 = (0,0,1); R_05 = RotX(-90) so z5 = (0,1,0); R_06 = I so z6 = (0,0,1).
// Origins in frame 0:
//   o1 = 0; o2 = R_01 (0, d2, 0) = (0, 0.2435, 0)   [alpha_1 = -90: (0, +d2, 0)];
//   o3 = o2 + R_02 (a2, 0, d3) = o2 + (a2, d3, 0)  = (0.4318, 0.1501, 0);
//   o4 = o3 + R_03 (a3, -d4, 0)  [alpha_3 = +90: (a3, -d4, 0)]
//      = o3 + RotX(-90)(a3, -d4, 0) = o3 + (a3, 0, d4) = (0.4115, 0.1501, 0.4331);
//   o5 = o6 = o4 (a4 = a5 = d5 = d6 = 0): the wrist centre (a2 + a3, d2 + d3, d4) of SPEC.
//   Tool: p_0E = o6 + l6 z6 = (0.4115, 0.1501, 0.4331 + l6), R_0E = R_06 = I.
//
// qr = (0, -90, +90, 0, 0, 0). R_02 = RotX(-90) RotZ(-90) = [0 1 0; 0 0 1; 1 0 0], so the
//   upper arm x2 = (0,0,1) points up and o3 = o2 + R_02 (a2, 0, d3) = (0, d2 + d3, a2).
//   theta2 + theta3 = 0 gives R_03 = RotX(-90), as at qz, so o4 = o3 + (a3, 0, d4) =
//   (a3, d2 + d3, a2 + d4) = (-0.0203, 0.1501, 0.8649), and R_06 = I again.
//
// qstretch = (0, 0, +90, 0, 0, 0). o3 = (a2, d2 + d3, 0) as at qz;
//   R_03 = RotX(-90) RotZ(+90) = [0 -1 0; 0 0 1; -1 0 0];
//   o4 = o3 + R_03 (a3, -d4, 0) = o3 + (d4, 0, -a3) = (0.8649, 0.1501, 0.0203);
//   R_36 at zero wrist angles = RotX(+90) RotX(-90) RotX(+90) = RotX(+90), so
//   R_06 = R_03 RotX(+90) = [0 0 1; 0 1 0; -1 0 0]: the tool axis z6 = x0, stretched out.
//   Tool: p_0E = (0.8649 + l6, 0.1501, 0.0203).
//
// Jacobian at qz, tool point P = (0.4115, 0.1501, 0.4331 + l6): column i = [z_i x (P - o_i); z_i]
//   1: (0,0,1) x (0.4115, 0.1501, .)               = (-0.1501, 0.4115, 0)
//   2: (0,1,0) x (0.4115, -0.0934, 0.4331 + l6)     = (0.4331 + l6, 0, -0.4115)
//   3: (0,1,0) x (-0.0203, 0, 0.4331 + l6)          = (0.4331 + l6, 0, 0.0203)
//   4: (0,0,1) x (0, 0, l6) = 0;  5: (0,1,0) x (0, 0, l6) = (l6, 0, 0);  6: (0,0,1) x (0,0,l6) = 0.
#include <string>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include "golden/oracle_states.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/kdl_chain.hpp"

namespace {

// The hand values are sums of 4-decimal table entries: exact to rounding.
constexpr double kHand = 1e-12;

struct HandPose {
  Eigen::Vector3d wrist_m;
  Eigen::Matrix3d R_06;
};

// Checks X_0E = (R_06, wrist + l6 z6) for our closed form, our DH product and the KDL
// oracle chain, and the wrist centre formula, for l6 = 0 and 0.1 m.
void expect_pose(const puma::JointVector& q, const HandPose& hand) {
  const puma::Model& model = puma::default_model();
  for (double l6 : puma::testing::kToolLengths_m) {
    SCOPED_TRACE("l6 = " + std::to_string(l6) + " m");
    const puma::KinematicParameters p = puma::kinematic_parameters(model, l6);
    puma::Pose expected = puma::Pose::Identity();
    expected.linear() = hand.R_06;
    expected.translation() = hand.wrist_m + l6 * hand.R_06.col(2);

    const KDL::Chain oracle = puma::testing::make_oracle_chain(model, l6);
    KDL::ChainFkSolverPos_recursive fk(oracle);
    KDL::Frame F;
    ASSERT_GE(fk.JntToCart(puma::testing::to_kdl(q), F), 0);

    using puma::testing::max_abs_difference;
    EXPECT_LE(max_abs_difference(puma::forward_kinematics(p, q).matrix(), expected.matrix()), kHand)
        << "closed form\n"
        << puma::forward_kinematics(p, q).matrix();
    EXPECT_LE(max_abs_difference(puma::forward_kinematics_dh(p, q).matrix(), expected.matrix()),
              kHand)
        << "DH product\n"
        << puma::forward_kinematics_dh(p, q).matrix();
    EXPECT_LE(max_abs_difference(puma::testing::from_kdl(F).matrix(), expected.matrix()), kHand)
        << "KDL oracle chain";
    EXPECT_LE(max_abs_difference(puma::wrist_centre(p, q), hand.wrist_m), kHand)
        << "wrist centre " << puma::wrist_centre(p, q).transpose();
  }
}

TEST(HandChecked, WristCentreAtQzIsA2PlusA3D2PlusD3D4) {
  // SPEC sanity value (a2 + a3, d2 + d3, d4) = (0.4115, 0.1501, 0.4331).
  const puma::KinematicParameters p = puma::kinematic_parameters(puma::default_model(), 0.0);
  const Eigen::Vector3d w = puma::wrist_centre(p, puma::qz());
  EXPECT_NEAR(w.x(), 0.4115, kHand);
  EXPECT_NEAR(w.y(), 0.1501, kHand);
  EXPECT_NEAR(w.z(), 0.4331, kHand);
}

TEST(HandChecked, ToolFrameAtQzIsTheBaseOrientationAboveTheWristCentre) {
  EXPECT_NO_FATAL_FAILURE(expect_pose(
      puma::qz(), {Eigen::Vector3d(0.4115, 0.1501, 0.4331), Eigen::Matrix3d::Identity()}));
}

TEST(HandChecked, ArmAtQrPointsStraightUp) {
  EXPECT_NO_FATAL_FAILURE(expect_pose(
      puma::qr(), {Eigen::Vector3d(-0.0203, 0.1501, 0.8649), Eigen::Matrix3d::Identity()}));
}

TEST(HandChecked, ArmAtQstretchReachesAlongX0WithTheToolAxisAlongX0) {
  Eigen::Matrix3d R;
  // clang-format off
  R << 0, 0, 1,
       0, 1, 0,
       -1, 0, 0;
  // clang-format on
  EXPECT_NO_FATAL_FAILURE(
      expect_pose(puma::qstretch(), {Eigen::Vector3d(0.8649, 0.1501, 0.0203), R}));
}

TEST(HandChecked, ToolPointJacobianAtQz) {
  for (double l6 : puma::testing::kToolLengths_m) {
    SCOPED_TRACE("l6 = " + std::to_string(l6) + " m");
    const double h = 0.4331 + l6;
    puma::Matrix6 expected;
    // clang-format off
    expected << -0.1501, h, h, 0, l6, 0,
                0.4115, 0, 0, 0, 0, 0,
                0, -0.4115, 0.0203, 0, 0, 0,
                0, 0, 0, 0, 0, 0,
                0, 1, 1, 0, 1, 0,
                1, 0, 0, 1, 0, 1;
    // clang-format on
    const puma::KinematicParameters p = puma::kinematic_parameters(puma::default_model(), l6);
    const puma::Matrix6 J = puma::geometric_jacobian(p, puma::qz(), puma::JacobianPoint::tool,
                                                     puma::JacobianFrame::base);
    EXPECT_LE(puma::testing::max_abs_difference(J, expected), kHand) << J;
  }
}

}  // namespace
