#include <limits>

#include <gtest/gtest.h>

#include "puma560/kinematics/differential_inverse.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

TEST(DifferentialInverse, PseudoInverseEqualsEq176ForRegularJacobians) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  for (const auto& q : testing::random_configurations(default_model(), 100, 51)) {
    const Matrix6 J = geometric_jacobian(p, q);
    if (singular_value_measures(J).sigma_min < 1e-2) continue;
    EXPECT_LT((pseudo_inverse(J) - pseudo_inverse_normal_equations(J)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((pseudo_inverse(J) * J - Matrix6::Identity()).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(DifferentialInverse, PseudoInverseSatisfiesPenroseConditionsAtASingularity) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  const Matrix6 J = geometric_jacobian(p, qz());  // wrist singular
  const Eigen::MatrixXd P = pseudo_inverse(J, 1e-10);
  EXPECT_LT((J * P * J - J).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P * J * P - P).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(((J * P).transpose() - J * P).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(P.allFinite());
}

TEST(DifferentialInverse, DampedLeastSquaresIsBoundedAndTendsToTheInverse) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  const JointVector q = (JointVector() << 0.2, -0.6, 1.0, 0.3, 0.9, 0.5).finished();
  const Matrix6 J = geometric_jacobian(p, q);
  EXPECT_LT((damped_least_squares_inverse(J, 1e-7) - J.inverse()).cwiseAbs().maxCoeff(), 1e-6);
  // At a singularity the rates stay bounded by 1 / (2 lambda) per unit twist.
  const Matrix6 Js = geometric_jacobian(p, qz());
  const double lambda = 0.05;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(damped_least_squares_inverse(Js, lambda));
  EXPECT_LE(svd.singularValues()[0], 1 / (2 * lambda) + 1e-9);
}

TEST(DifferentialInverse, ConditionNumberIsInfiniteAtAnExactSingularity) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  EXPECT_TRUE(std::isinf(singular_value_measures(geometric_jacobian(p, qz())).condition_number));
  const JointVector q = (JointVector() << 0.2, -0.6, 1.0, 0.3, 0.9, 0.5).finished();
  EXPECT_TRUE(std::isfinite(singular_value_measures(geometric_jacobian(p, q)).condition_number));
}

// The documented rule: sigma_min below 16 eps sigma_max is a numerical zero, so the
// condition number is infinite within rounding of the wrist singularity, not only at q5 = 0,
// and finite as soon as sigma_min stands above the rounding level.
TEST(DifferentialInverse, ConditionNumberIsInfiniteWithinRoundingOfASingularityOnly) {
  const auto p = kinematic_parameters(default_model(), 0.1);
  JointVector q = (JointVector() << 0.2, -0.6, 1.0, 0.3, 1e-17, 0.5).finished();
  const SingularValueMeasures near = singular_value_measures(geometric_jacobian(p, q));
  EXPECT_LT(near.sigma_min, 16 * std::numeric_limits<double>::epsilon() * near.sigma_max);
  EXPECT_TRUE(std::isinf(near.condition_number));
  q[4] = 1e-9;
  const SingularValueMeasures off = singular_value_measures(geometric_jacobian(p, q));
  EXPECT_GT(off.sigma_min, 1e-11);
  ASSERT_TRUE(std::isfinite(off.condition_number));
  EXPECT_NEAR(off.condition_number, off.sigma_max / off.sigma_min, 1e-6 * off.condition_number);
}

TEST(DifferentialInverse, ManipulabilityIsAbsoluteDeterminant) {
  const auto p = kinematic_parameters(default_model(), 0.0);
  for (const auto& q : testing::random_configurations(default_model(), 50, 52)) {
    const Matrix6 J = geometric_jacobian(p, q);
    const SingularValueMeasures m = singular_value_measures(J);
    EXPECT_NEAR(m.manipulability, std::abs(J.determinant()), 1e-12);
    EXPECT_LE(m.sigma_min, m.sigma_max);
  }
}

}  // namespace
}  // namespace puma
