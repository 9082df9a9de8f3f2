// The interval building blocks: sin/cos enclosures, A, g and the Christoffel symbols over
// boxes enclosing the library's values at points inside, and the eigenvalue / norm bounds
// enclosing those of random members of the interval matrices.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "certified_bounds.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/model/model.hpp"
#include "templated_dynamics.hpp"

namespace {

using namespace puma;
using namespace puma::lyapunov;

TEST(IntervalEnclosures, SinAndCosEncloseEveryPointOfTheArgumentInterval) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> c(-10, 10), w(0, 4), t(0, 1);
  for (int n = 0; n < 2000; ++n) {
    const double lo = c(rng), hi = lo + (n % 10 == 0 ? 0.0 : w(rng));
    const Interval x(lo, hi);
    const Interval s = scalar_sin(x), co = scalar_cos(x);
    for (int m = 0; m < 20; ++m) {
      const double p = lo + (hi - lo) * t(rng);
      EXPECT_LE(s.lower(), std::sin(p));
      EXPECT_GE(s.upper(), std::sin(p));
      EXPECT_LE(co.lower(), std::cos(p));
      EXPECT_GE(co.upper(), std::cos(p));
    }
  }
  // Extrema inside: [1.5, 1.6] contains pi/2.
  EXPECT_EQ(scalar_sin(Interval(1.5, 1.6)).upper(), 1.0);
  EXPECT_EQ(scalar_cos(Interval(3.1, 3.2)).lower(), -1.0);
  // A point interval is a few ulps wide, not more.
  EXPECT_LT(boost::numeric::width(scalar_sin(Interval(0.7))), 1e-15);
}

TEST(IntervalEnclosures, BoxEvaluationsEncloseTheLibraryAtPointsInside) {
  const Model& model = default_model();
  const DynamicModel dm = dynamic_model(model);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int b = 0; b < 20; ++b) {
    Vec6<Interval> box;
    std::array<double, 6> lo{}, hi{};
    for (int k = 0; k < 6; ++k) {
      const double L = model.lower_limits_rad()[k], U = model.upper_limits_rad()[k];
      const double a = L + (U - L) * u(rng), width = 0.3 * u(rng);
      lo[k] = a;
      hi[k] = std::min(U, a + width);
      box[k] = Interval(lo[k], hi[k]);
    }
    const Mat6<Interval> A = inertia_matrix(dm, box);
    const Vec6<Interval> g = gravity_vector(dm, box);
    const auto G = christoffel_from_gradient(inertia_with_gradient(dm, box).dA);
    for (int n = 0; n < 20; ++n) {
      JointVector q;
      for (int k = 0; k < 6; ++k) q[k] = lo[k] + (hi[k] - lo[k]) * u(rng);
      const Matrix6 Al = joint_space_inertia(dm, q);
      const JointVector gl = gravity_torque(dm, q);
      const auto Gl = christoffel_symbols(dm, q);
      const double slack = 1e-12;  // lib/puma560/dynamics' own rounding
      for (int i = 0; i < 6; ++i) {
        EXPECT_LE(g[i].lower() - slack * 100, gl[i]);
        EXPECT_GE(g[i].upper() + slack * 100, gl[i]);
        for (int j = 0; j < 6; ++j) {
          EXPECT_LE(A[i][j].lower() - slack, Al(i, j));
          EXPECT_GE(A[i][j].upper() + slack, Al(i, j));
          for (int k = 0; k < 6; ++k) {
            EXPECT_LE(G[k][i][j].lower() - slack, Gl[k](i, j));
            EXPECT_GE(G[k][i][j].upper() + slack, Gl[k](i, j));
          }
        }
      }
    }
  }
}

TEST(IntervalEnclosures, EigenvalueAndNormBoundsEncloseRandomMembers) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), t(0, 1);
  for (int n = 0; n < 100; ++n) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Random(6, 6);
    M = M * M.transpose() + 0.5 * Eigen::MatrixXd::Identity(6, 6);
    Eigen::MatrixXd R = 0.01 * Eigen::MatrixXd::Random(6, 6).cwiseAbs();
    R = R.cwiseMax(R.transpose()).eval();
    const Eigen::MatrixXd lo = M - R, hi = M + R;
    const EigenEnclosure e = eigen_enclosure(lo, hi);
    const double s = spectral_norm_upper(lo, hi);
    for (int m = 0; m < 20; ++m) {
      Eigen::MatrixXd X(6, 6);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j <= i; ++j) X(i, j) = X(j, i) = lo(i, j) + (hi(i, j) - lo(i, j)) * t(rng);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(X);
      EXPECT_GE(es.eigenvalues().minCoeff(), e.lambda_min_lower);
      EXPECT_LE(es.eigenvalues().maxCoeff(), e.lambda_max_upper);
      EXPECT_LE(Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues()(0), s);
    }
    // Tight for a point matrix: within 1e-8 relative of the eigenvalues.
    const EigenEnclosure p = eigen_enclosure(M, M);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    EXPECT_NEAR(p.lambda_min_lower, es.eigenvalues().minCoeff(),
                1e-8 * es.eigenvalues().maxCoeff());
    EXPECT_LE(p.lambda_min_lower, es.eigenvalues().minCoeff());
  }
}

TEST(IntervalEnclosures, IntervalCholeskyRejectsAnIndefiniteMember) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_TRUE(interval_cholesky_succeeds(M, M));
  Eigen::MatrixXd lo = M, hi = M;
  lo(0, 1) = lo(1, 0) = 0.5;
  hi(0, 1) = hi(1, 0) = 1.5;  // the member with 1.5 off the diagonal is indefinite
  EXPECT_FALSE(interval_cholesky_succeeds(lo, hi));
}

TEST(CertifiedBounds, EncloseEverySampledValueOnACoarseBudget) {
  const Model& model = default_model();
  const DynamicModel dm = dynamic_model(model);
  CertificationSettings s;
  s.initial_divisions = 2;
  s.max_boxes = 40;
  s.threads = 2;
  const CertificationResult r =
      certify_bounds(dm, model.lower_limits_rad(), model.upper_limits_rad(), s, 3000, 5);
  EXPECT_TRUE(r.q6_fixed);
  EXPECT_EQ(r.samples_outside, 0);
  EXPECT_LE(r.lambda_min.certified_lower, r.sampled_lambda_min);
  EXPECT_GE(r.lambda_min.certified_upper, r.lambda_min.certified_lower);
  EXPECT_GE(r.lambda_max.certified_upper, r.sampled_lambda_max);
  EXPECT_GE(r.coriolis.certified_upper, r.sampled_k_C);
  EXPECT_GE(r.coriolis.certified_upper, r.sampled_coriolis_ratio);
  EXPECT_GE(r.gravity.certified_upper, r.sampled_k_g);
  // The rigorous point lower bounds are attained values: not above what sampling can reach.
  EXPECT_LE(r.gravity.certified_lower, r.gravity.certified_upper);
  EXPECT_GT(r.gravity.certified_lower, 0.5 * r.sampled_k_g);
}

}  // namespace

namespace {

// The headline certificate on a sub-box of the joint space around the sampled minimiser of
// lambda_min: positive and within 5 % of the sampled minimum with a small budget (the previous
// natural-extension + Weyl method gave a negative bound here).
TEST(CertifiedBounds, LambdaMinIsCertifiedPositiveAndTightOnASubBox) {
  const puma::Model& model = puma::default_model();
  const puma::DynamicModel dm = puma::dynamic_model(model);
  puma::JointVector c;
  c << 0, -3.3, 2.2, -0.1, -0.4, 0;
  const puma::JointVector lo = c.array() - 0.3, hi = c.array() + 0.3;
  puma::lyapunov::CertificationSettings s;
  s.initial_divisions = 1;
  s.max_boxes = 40;
  s.threads = 1;
  const puma::lyapunov::CertificationResult r =
      puma::lyapunov::certify_bounds(dm, lo, hi, s, 500, 3);
  EXPECT_EQ(r.samples_outside, 0);
  EXPECT_GT(r.lambda_min.certified_lower, 0.95 * r.sampled_lambda_min);
  EXPECT_LE(r.lambda_min.certified_lower, r.sampled_lambda_min);
}

}  // namespace
