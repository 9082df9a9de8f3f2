#include <cmath>

#include <gtest/gtest.h>

#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

TEST(Singularities, ClosedFormDeterminantEqualsDeterminantOfTheJacobian) {
  // det J = a2 (d4 c3 - a3 s3)(d4 s23 + a2 c2 + a3 c23) s5 for any tool length, point
  // and frame (the thesis' third factor lacks d4: see proofs/errata.md).
  double worst = 0;
  for (double l6 : {0.0, 0.2}) {
    const auto p = kinematic_parameters(default_model(), l6);
    for (const auto& q : testing::random_configurations(default_model(), 2000, 41)) {
      const double closed = jacobian_determinant(p, q);
      for (auto point : {JacobianPoint::tool, JacobianPoint::wrist})
        for (auto frame : {JacobianFrame::base, JacobianFrame::tool}) {
          const double det = geometric_jacobian(p, q, point, frame).determinant();
          worst = std::max(worst, std::abs(det - closed) / (std::abs(closed) + 1e-3));
        }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Singularities, ThesisThirdFactorAsPrintedIsNotSingular) {
  // Printed: s23 + a2 c2 + a3 c23 = 0. Choose a state where the printed factor vanishes
  // but the corrected one does not: the Jacobian is then regular.
  const auto p = kinematic_parameters(default_model());
  JointVector q = JointVector::Zero();
  q[4] = 0.7;
  q[2] = 0.3;
  // Solve s23 + a2 c2 + a3 c23 = 0 for theta2 by bisection on [-pi, 0].
  auto printed = [&](double t2) {
    return std::sin(t2 + q[2]) + p.a2_m * std::cos(t2) + p.a3_m * std::cos(t2 + q[2]);
  };
  double lo = -M_PI, hi = 0;
  ASSERT_LT(printed(lo) * printed(hi), 0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (printed(lo) * printed(mid) <= 0 ? hi : lo) = mid;
  }
  q[1] = 0.5 * (lo + hi);
  ASSERT_NEAR(printed(q[1]), 0, 1e-12);
  EXPECT_GT(singular_value_measures(geometric_jacobian(p, q)).sigma_min, 1e-3);
}

TEST(Singularities, EachFactorZeroMakesTheJacobianRankDeficient) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  // Wrist: theta5 = 0.
  JointVector q = (JointVector() << 0.2, -0.6, 1.0, 0.3, 0.0, 0.5).finished();
  EXPECT_LT(singular_value_measures(geometric_jacobian(p, q)).sigma_min, 1e-12);
  // Elbow: theta3 = atan2(d4, a3).
  q = (JointVector() << 0.2, -0.6, std::atan2(p.d4_m, p.a3_m), 0.3, 0.8, 0.5).finished();
  EXPECT_NEAR(singular_factors(p, q).elbow_m, 0, 1e-15);
  EXPECT_LT(singular_value_measures(geometric_jacobian(p, q)).sigma_min, 1e-12);
  // Shoulder: d4 s23 + a2 c2 + a3 c23 = 0, i.e. the wrist centre on the cylinder of radius
  // |d2 + d3| about z0 (1Px = 0; it cannot reach the axis itself since d2 + d3 != 0):
  // with theta3 = 0, tan(theta2) = -(a2 + a3)/d4.
  q = (JointVector() << 0.2, std::atan2(-(p.a2_m + p.a3_m), p.d4_m), 0.0, 0.3, 0.8, 0.5).finished();
  EXPECT_NEAR(singular_factors(p, q).shoulder_m, 0, 1e-15);
  EXPECT_LT(singular_value_measures(geometric_jacobian(p, q)).sigma_min, 1e-12);
}

}  // namespace
}  // namespace puma
