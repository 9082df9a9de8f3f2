#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

// Central finite differences of FK: linear velocity of the point and angular velocity
// (from R_dot R^T), both in frame 0, for a unit rate of joint j.
Matrix6 finite_difference_jacobian(const KinematicParameters& p, const JointVector& q,
                                   JacobianPoint point) {
  const double h = 1e-6;
  auto fk = [&](const JointVector& x) {
    return point == JacobianPoint::tool ? forward_kinematics(p, x) : link_frames(p, x).X_06();
  };
  Matrix6 J;
  for (int j = 0; j < kDof; ++j) {
    JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const Pose Xp = fk(qp), Xm = fk(qm);
    J.block<3, 1>(0, j) = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2 * h) * fk(q).linear().transpose();
    J.block<3, 1>(3, j) = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
  }
  return J;
}

// d/dt f(q + t qd) at t = 0 by a central difference (h = 1e-6 s): the rate of f along the path
// through q with joint rates qd.
template <class F>
auto rate_along_the_path(const F& f, const JointVector& q, const JointVector& qd) {
  const double h = 1e-6;
  return ((f(q + h * qd) - f(q - h * qd)) / (2 * h)).eval();
}

TEST(GeometricJacobian, EqualsFiniteDifferencesOfForwardKinematics) {
  for (double l6 : {0.0, 0.15}) {
    const auto p = kinematic_parameters(default_model(), l6);
    for (const auto& q : testing::random_configurations(default_model(), 300, 31)) {
      for (auto point : {JacobianPoint::tool, JacobianPoint::wrist}) {
        const Matrix6 J = geometric_jacobian(p, q, point, JacobianFrame::base);
        EXPECT_LT((J - finite_difference_jacobian(p, q, point)).cwiseAbs().maxCoeff(), 1e-8);
      }
    }
  }
}

TEST(GeometricJacobian, ToolPointFollowsFromWristPointByEq168) {
  // (1.68) with the offset expressed in frame 0: v_E = v_6 - [R_06 (0,0,l6)]x omega.
  const auto p = kinematic_parameters(default_model(), 0.2);
  for (const auto& q : testing::random_configurations(default_model(), 100, 32)) {
    const Matrix6 J6 = geometric_jacobian(p, q, JacobianPoint::wrist);
    const Eigen::Vector3d r = link_frames(p, q).X_06().linear() * Eigen::Vector3d(0, 0, 0.2);
    Eigen::Matrix3d r_hat;
    r_hat << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    Matrix6 shift = Matrix6::Identity();
    shift.block<3, 3>(0, 3) = -r_hat;
    EXPECT_LT((shift * J6 - geometric_jacobian(p, q)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(GeometricJacobian, ToolFrameIsTheBaseFrameJacobianRotated) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  for (const auto& q : testing::random_configurations(default_model(), 100, 33)) {
    const Eigen::Matrix3d R = forward_kinematics(p, q).linear();
    const Matrix6 J0 = geometric_jacobian(p, q, JacobianPoint::tool, JacobianFrame::base);
    const Matrix6 JE = geometric_jacobian(p, q, JacobianPoint::tool, JacobianFrame::tool);
    EXPECT_LT((JE.topRows<3>() - R.transpose() * J0.topRows<3>()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((JE.bottomRows<3>() - R.transpose() * J0.bottomRows<3>()).cwiseAbs().maxCoeff(),
              1e-15);
    // The last joint turns about z6 = zE: its tool-frame angular column is (0, 0, 1).
    EXPECT_LT((JE.block<3, 1>(3, 5) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  }
}

TEST(GeometricJacobian, DerivativeEqualsFiniteDifferenceAlongThePath) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  const auto rates = testing::random_vectors(200, 2.0, 34);
  const auto qs = testing::random_configurations(default_model(), 200, 35);
  for (int i = 0; i < 200; ++i) {
    for (auto point : {JacobianPoint::tool, JacobianPoint::wrist}) {
      const Matrix6 fd = rate_along_the_path(
          [&](const JointVector& q) { return geometric_jacobian(p, q, point); }, qs[i], rates[i]);
      EXPECT_LT(
          (geometric_jacobian_derivative(p, qs[i], rates[i], point) - fd).cwiseAbs().maxCoeff(),
          1e-7);
    }
  }
}

TEST(GeometricJacobian, JdotQdotIsTheAccelerationAtZeroJointAcceleration) {
  // Along q(t) = q + t qdot: d/dt (J qdot) = Jdot qdot.
  const auto p = kinematic_parameters(default_model(), 0.05);
  const auto rates = testing::random_vectors(100, 1.5, 36);
  const auto qs = testing::random_configurations(default_model(), 100, 37);
  for (int i = 0; i < 100; ++i) {
    const Vector6 fd = rate_along_the_path(
        [&](const JointVector& q) { return (geometric_jacobian(p, q) * rates[i]).eval(); }, qs[i],
        rates[i]);
    EXPECT_LT((jdot_qdot(p, qs[i], rates[i]) - fd).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(AnalyticJacobian, EqualsFiniteDifferencesOfPositionAndEulerAngles) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  const double h = 1e-6;
  int checked = 0;
  for (const auto& q : testing::random_configurations(default_model(), 300, 38)) {
    const AnalyticJacobian Ja = analytic_jacobian(p, q);
    if (Ja.singular || std::sin(Ja.angles.beta_rad) < 0.05) continue;
    ++checked;
    for (int j = 0; j < kDof; ++j) {
      JointVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Pose Xp = forward_kinematics(p, qp), Xm = forward_kinematics(p, qm);
      const EulerZyz ep = euler_zyz_from_rotation(Xp.linear()).angles;
      const EulerZyz em = euler_zyz_from_rotation(Xm.linear()).angles;
      Vector6 col;
      col.head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
      col[3] = std::remainder(ep.alpha_rad - em.alpha_rad, 2 * M_PI) / (2 * h);
      col[4] = (ep.beta_rad - em.beta_rad) / (2 * h);
      col[5] = std::remainder(ep.gamma_rad - em.gamma_rad, 2 * M_PI) / (2 * h);
      EXPECT_LT((Ja.J.col(j) - col).cwiseAbs().maxCoeff(),
                1e-6 / std::pow(std::sin(Ja.angles.beta_rad), 2));
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(AnalyticJacobian, IsSingularWhenSinBetaIsZero) {
  // At qz the tool z axis is z0: beta = 0.
  const AnalyticJacobian Ja = analytic_jacobian(kinematic_parameters(default_model()), qz());
  EXPECT_TRUE(Ja.singular);
  EXPECT_EQ(Ja.J.cwiseAbs().maxCoeff(), 0.0);
}

// --- Numerical edge cases (issue 9): the analytic Jacobian (1.67) at and near sin(beta) = 0.

constexpr double kPi = std::numbers::pi;

KinematicParameters params(double l6) { return kinematic_parameters(default_model(), l6); }

// Arm in the x0-z0 plane (theta1 = theta4 = theta6 = 0): the tool z axis turns with
// theta2 + theta3 + theta5 and is z0 at sum 0 and -z0 at sum pi.
JointVector planar_pitch(double q2, double q3, double sum) {
  return (JointVector() << 0, q2, q3, 0, sum - q2 - q3, 0).finished();
}

TEST(AnalyticJacobianEdgeCases, SinBetaZeroIsReportedAsSingularWithAZeroMatrixNotNaN) {
  const auto p = params(0.1);
  for (const JointVector& q : {planar_pitch(-0.3, 0.9, 0.0), planar_pitch(-0.3, 0.9, kPi),
                               planar_pitch(-0.8, 1.2, -kPi)}) {
    const AnalyticJacobian Ja = analytic_jacobian(p, q);
    EXPECT_TRUE(Ja.singular) << q.transpose();
    EXPECT_TRUE(Ja.J.allFinite());
    EXPECT_EQ(Ja.J.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_TRUE(std::isfinite(Ja.angles.alpha_rad) && std::isfinite(Ja.angles.beta_rad) &&
                std::isfinite(Ja.angles.gamma_rad));
    // The robot itself is not singular there: the geometric Jacobian is regular.
    EXPECT_GT(std::abs(geometric_jacobian(p, q).determinant()), 1e-4);
  }
}

TEST(AnalyticJacobianEdgeCases, NearTheRepresentationSingularityItIsFiniteAndConsistent) {
  // sin(beta) = 1e-9: large but finite rows, still satisfying E_zyz J_a(orientation rows) =
  // J_0E(angular rows), (1.67) read backwards.
  const auto p = params(0.1);
  const JointVector q = planar_pitch(-0.3, 0.9, 1e-9);
  const AnalyticJacobian Ja = analytic_jacobian(p, q);
  ASSERT_FALSE(Ja.singular);
  EXPECT_TRUE(Ja.J.allFinite());
  const Matrix6 J0E = geometric_jacobian(p, q);
  const Eigen::Matrix3d E = euler_zyz_rate_matrix(Ja.angles);
  EXPECT_LT((E * Ja.J.bottomRows<3>() - J0E.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(Ja.J.topRows<3>(), J0E.topRows<3>());
}

}  // namespace
}  // namespace puma
