#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "puma560/kinematics/euler_zyz.hpp"

namespace puma {
namespace {

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(EulerZyz, MatrixIsRotZRotYRotZ) {
  const EulerZyz e{0.3, 1.1, -2.0};
  const Eigen::Matrix3d ref = rot(Eigen::Vector3d::UnitZ(), e.alpha_rad) *
                              rot(Eigen::Vector3d::UnitY(), e.beta_rad) *
                              rot(Eigen::Vector3d::UnitZ(), e.gamma_rad);
  EXPECT_LT((rotation_from_euler_zyz(e) - ref).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(EulerZyz, RegularCaseRecoversAngles) {
  const EulerZyz e{-2.5, 0.8, 1.9};
  const auto r = euler_zyz_from_rotation(rotation_from_euler_zyz(e));
  ASSERT_EQ(r.euler_case, EulerCase::regular);
  EXPECT_NEAR(r.angles.alpha_rad, e.alpha_rad, 1e-14);
  EXPECT_NEAR(r.angles.beta_rad, e.beta_rad, 1e-14);
  EXPECT_NEAR(r.angles.gamma_rad, e.gamma_rad, 1e-14);
}

TEST(EulerZyz, BetaZeroCaseKeepsAlphaPlusGamma) {
  // (1.16): only alpha + gamma is defined; alpha is set to 0.
  const auto r = euler_zyz_from_rotation(rotation_from_euler_zyz({0.4, 0.0, 0.7}));
  ASSERT_EQ(r.euler_case, EulerCase::beta_zero);
  EXPECT_EQ(r.angles.alpha_rad, 0.0);
  EXPECT_EQ(r.angles.beta_rad, 0.0);
  EXPECT_NEAR(r.angles.gamma_rad, 1.1, 1e-14);
}

TEST(EulerZyz, BetaPiCaseKeepsGammaMinusAlpha) {
  // (1.17): with beta = pi, RotZ(a) RotY(pi) RotZ(g) depends on g - a only.
  const auto R = rotation_from_euler_zyz({0.4, std::numbers::pi, 0.7});
  const auto r = euler_zyz_from_rotation(R);
  ASSERT_EQ(r.euler_case, EulerCase::beta_pi);
  EXPECT_EQ(r.angles.alpha_rad, 0.0);
  EXPECT_NEAR(r.angles.gamma_rad, 0.3, 1e-14);
  EXPECT_LT((rotation_from_euler_zyz(r.angles) - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(EulerZyz, RateMatrixMapsAngleRatesToAngularVelocity) {
  // omega^ = R_dot R^T, with R_dot by central differences along a path in (alpha, beta, gamma).
  const EulerZyz e{0.6, 1.2, -0.4};
  const Eigen::Vector3d rate(0.3, -0.7, 1.1);
  const double h = 1e-6;
  auto at = [&](double t) {
    return rotation_from_euler_zyz(
        {e.alpha_rad + t * rate[0], e.beta_rad + t * rate[1], e.gamma_rad + t * rate[2]});
  };
  const Eigen::Matrix3d W = (at(h) - at(-h)) / (2 * h) * at(0).transpose();
  const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
  EXPECT_LT((euler_zyz_rate_matrix(e) * rate - omega).norm(), 1e-9);
}

TEST(EulerZyz, RateMatrixDeterminantIsMinusSinBeta) {
  for (double beta : {0.0, 0.3, 1.5, 3.0, std::numbers::pi})
    EXPECT_NEAR(euler_zyz_rate_matrix({0.2, beta, 0.9}).determinant(), -std::sin(beta), 1e-15);
}

// --- Numerical edge cases (issue 9) at sin(beta) = 0: finite angles that rebuild R.

constexpr double kPi = std::numbers::pi;

TEST(EulerEdgeCases, SinBetaZeroAndBelowTheThresholdGiveFiniteAnglesThatRebuildR) {
  for (double beta : {0.0, 1e-13, -1e-13, kPi, kPi - 1e-13, 5e-13}) {
    for (double alpha : {0.0, 0.7, -2.9}) {
      const Eigen::Matrix3d R = rotation_from_euler_zyz({alpha, beta, 0.4});
      const EulerZyzResult e = euler_zyz_from_rotation(R);
      EXPECT_NE(e.euler_case, EulerCase::regular) << "beta = " << beta;
      EXPECT_TRUE(std::isfinite(e.angles.alpha_rad) && std::isfinite(e.angles.beta_rad) &&
                  std::isfinite(e.angles.gamma_rad));
      EXPECT_EQ(e.angles.alpha_rad, 0.0);
      EXPECT_EQ(e.angles.beta_rad, e.euler_case == EulerCase::beta_zero ? 0.0 : kPi);
      // Only alpha +- gamma is defined; the rebuilt rotation differs from R by about the
      // neglected sin(beta).
      EXPECT_LT((rotation_from_euler_zyz(e.angles) - R).cwiseAbs().maxCoeff(), 1e-12)
          << "beta = " << beta;
      EXPECT_TRUE(euler_zyz_rate_matrix(e.angles).allFinite());
      EXPECT_NEAR(euler_zyz_rate_matrix(e.angles).determinant(), 0, 1e-15);
    }
  }
}

TEST(EulerEdgeCases, JustAboveTheThresholdTheRegularCaseIsExact) {
  for (double beta : {1e-11, kPi - 1e-11, 1e-8}) {
    const Eigen::Matrix3d R = rotation_from_euler_zyz({0.3, beta, -1.2});
    const EulerZyzResult e = euler_zyz_from_rotation(R);
    EXPECT_EQ(e.euler_case, EulerCase::regular) << "beta = " << beta;
    EXPECT_LT((rotation_from_euler_zyz(e.angles) - R).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(EulerEdgeCases, SlightlyNonOrthonormalRotationAtBetaZeroStaysFinite) {
  // |r33| a few ulps above 1 (accumulated rounding): atan2-based formulas must not NaN.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(2, 2) = 1 + 4e-16;
  R(0, 0) = R(1, 1) = 1 + 2e-16;
  const EulerZyzResult e = euler_zyz_from_rotation(R);
  EXPECT_EQ(e.euler_case, EulerCase::beta_zero);
  EXPECT_TRUE(std::isfinite(e.angles.gamma_rad));
  EXPECT_NEAR(e.angles.gamma_rad, 0, 1e-15);
}

}  // namespace
}  // namespace puma
