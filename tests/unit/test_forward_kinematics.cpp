#include <gtest/gtest.h>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "support/error_message.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

double max_abs_diff(const Pose& a, const Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

TEST(ForwardKinematics, WristCentreAtQzIsTheHandValue) {
  // SPEC.md: (a2 + a3, d2 + d3, d4) = (0.4318 - 0.0203, 0.2435 - 0.0934, 0.4331).
  const auto p = kinematic_parameters(default_model());
  const Pose X = forward_kinematics_dh(p, qz());
  EXPECT_NEAR(X.translation().x(), 0.4115, 1e-15);
  EXPECT_NEAR(X.translation().y(), 0.1501, 1e-15);
  EXPECT_NEAR(X.translation().z(), 0.4331, 1e-15);
  EXPECT_NEAR((wrist_centre(p, qz()) - Eigen::Vector3d(0.4115, 0.1501, 0.4331)).norm(), 0, 1e-15);
}

TEST(ForwardKinematics, OrientationAtQzIsTheHandValue) {
  // At q = 0 the rotations are RotX(-90) RotX(90) RotX(-90) RotX(90) = I: frame 6 is
  // parallel to frame 0.
  const auto p = kinematic_parameters(default_model());
  EXPECT_LT(
      (forward_kinematics(p, qz()).linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
      1e-15);
}

TEST(ForwardKinematics, ReadyPosePointsStraightUp) {
  // qr: upper arm and forearm vertical: wrist at (a3... ) = (0, d2 + d3, a2 + d4) minus the
  // a3 offset along x: x = c23 a3 + ... with theta2 + theta3 = 0, theta2 = -pi/2:
  // x1 = a3, z = a2 + d4.
  const auto p = kinematic_parameters(default_model());
  const Eigen::Vector3d w = forward_kinematics(p, qr()).translation();
  EXPECT_NEAR(w.x(), -0.0203, 1e-15);
  EXPECT_NEAR(w.y(), 0.1501, 1e-15);
  EXPECT_NEAR(w.z(), 0.4318 + 0.4331, 1e-15);
}

TEST(ForwardKinematics, StretchPoseReachesAlongX) {
  const auto p = kinematic_parameters(default_model());
  const Eigen::Vector3d w = forward_kinematics(p, qstretch()).translation();
  EXPECT_NEAR(w.x(), 0.4318 + 0.4331, 1e-15);
  EXPECT_NEAR(w.y(), 0.1501, 1e-15);
  EXPECT_NEAR(w.z(), 0.0203, 1e-15);
}

TEST(ForwardKinematics, ClosedFormEqualsDhProductAtRandomStates) {
  for (double l6 : {0.0, 0.125, -0.05}) {
    const auto p = kinematic_parameters(default_model(), l6);
    for (const auto& q : testing::random_configurations(default_model(), 2000, 7)) {
      ASSERT_LT(max_abs_diff(forward_kinematics(p, q), forward_kinematics_dh(p, q)), 1e-14)
          << "l6 = " << l6 << " q = " << q.transpose();
    }
  }
}

TEST(ForwardKinematics, ToolIsATranslationAlongZ6) {
  // (1.9): p_E = p_6 + l6 z6, same orientation.
  const auto p0 = kinematic_parameters(default_model(), 0.0);
  const auto pl = kinematic_parameters(default_model(), 0.2);
  for (const auto& q : testing::random_configurations(default_model(), 100, 3)) {
    const Pose X6 = forward_kinematics(p0, q), XE = forward_kinematics(pl, q);
    EXPECT_LT((XE.translation() - X6.translation() - 0.2 * X6.linear().col(2)).norm(), 1e-15);
    EXPECT_LT((XE.linear() - X6.linear()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(ForwardKinematics, WristCentreClosedFormMatchesFrameSixOrigin) {
  const auto p = kinematic_parameters(default_model(), 0.3);
  for (const auto& q : testing::random_configurations(default_model(), 200, 11))
    EXPECT_LT((wrist_centre(p, q) - link_frames(p, q).X_06().translation()).norm(), 1e-15);
}

TEST(ForwardKinematics, LinkTransformMatchesElementaryProduct) {
  // (1.2) against RotX(alpha) TransX(a) RotZ(theta) TransZ(d) built from Eigen primitives.
  const auto& model = default_model();
  const auto p = kinematic_parameters(model);
  for (int row = 0; row < kDof; ++row) {
    const double theta = 0.37 * (row + 1);
    const DhRow& r = model.joints[row].dh;
    const Pose ref = Pose(Eigen::AngleAxisd(r.alpha_prev_rad, Eigen::Vector3d::UnitX())) *
                     Eigen::Translation3d(r.a_prev_m, 0, 0) *
                     Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                     Eigen::Translation3d(0, 0, r.d_m);
    EXPECT_LT(max_abs_diff(dh_link_transform(p, row, theta), ref), 1e-15) << "row " << row;
  }
}

// A degenerate arm is refused by name instead of loading and making every pose unreachable
// (issue 18: a2 = 1e-300 m loaded); the real arm's lengths, 0.43 m, pass with room.
TEST(KinematicParameters, AnUpperArmOrForearmShorterThanAMillimetreIsRefusedNamingIt) {
  const auto message = [](const Model& m) -> std::string {
    return puma::testing::error_message<ModelError>([&] { (void)kinematic_parameters(m); });
  };
  Model m = default_model();
  EXPECT_EQ(message(m), "");
  m.joints[2].dh.a_prev_m = 1e-300;
  EXPECT_NE(message(m).find("joints[2].dh': a_prev (a2) must be at least 1 mm"), std::string::npos)
      << message(m);
  m.joints[2].dh.a_prev_m = 1.0001e-3;
  EXPECT_EQ(message(m), "");
  m = default_model();
  m.joints[3].dh.a_prev_m = 0;
  m.joints[3].dh.d_m = 9e-4;
  EXPECT_NE(message(m).find("joints[3].dh': sqrt(a_prev^2 + d^2)"), std::string::npos)
      << message(m);
}

}  // namespace
}  // namespace puma
