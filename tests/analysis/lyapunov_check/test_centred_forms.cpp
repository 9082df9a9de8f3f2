// The centred forms and the Cholesky eigenvalue certificate behind the certified bounds:
//  - both formulations of the templated dynamics (link frames, frame 0) agree with
//  lib/puma560/dynamics;
//  - on random small boxes the centred forms f(c) + sum_k [df/dq_k](box) [q_k - c_k] of A, g and
//    the Christoffel matrices enclose lib/puma560/dynamics' values at random points of the box (an
//    independent algorithm), and [dGamma_k/dq_l](box) encloses central differences of lib's
//    Gamma_k at interior points (to the difference's own error);
//  - on small boxes the centred form is much narrower than the natural interval extension;
//  - the Cholesky certificate rejects an interval matrix containing an indefinite member and
//    accepts a clearly positive definite one, and its bounds enclose random members' eigenvalues.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "centred_forms.hpp"
#include "interval_matrix.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/model/model.hpp"

namespace {

using namespace puma;
using namespace puma::lyapunov;

struct RandomBox {
  Vec6<Interval> box, centre, delta;
  std::array<double, 6> lo{}, hi{}, c{};
};

RandomBox random_box(const Model& m, std::mt19937_64& rng, double max_width) {
  std::uniform_real_distribution<double> u(0, 1);
  RandomBox b;
  for (int k = 0; k < 6; ++k) {
    const double L = m.lower_limits_rad()[k], U = m.upper_limits_rad()[k];
    if (k == 0 || k == 5) {  // q1, q6 do not enter: keep them fixed (point)
      b.lo[k] = b.hi[k] = L + (U - L) * u(rng);
    } else {
      b.lo[k] = L + (U - L - max_width) * u(rng);
      b.hi[k] = b.lo[k] + max_width * (0.2 + 0.8 * u(rng));
    }
    b.c[k] = 0.5 * (b.lo[k] + b.hi[k]);
    b.box[k] = Interval(b.lo[k], b.hi[k]);
    b.centre[k] = Interval(b.c[k]);
    b.delta[k] =
        Interval((Interval(b.lo[k]) - b.c[k]).lower(), (Interval(b.hi[k]) - b.c[k]).upper());
  }
  return b;
}

JointVector point_in(const RandomBox& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  JointVector q;
  for (int k = 0; k < 6; ++k) q[k] = b.lo[k] + (b.hi[k] - b.lo[k]) * u(rng);
  return q;
}

// f(c) + sum_k d[k] * delta_k, entry (i, j).
Interval centred_entry(const MatrixCentredForm& f, const RandomBox& b, int i, int j) {
  Interval v = f.centre[i][j];
  for (int k = 0; k < 6; ++k) v += f.d[k][i][j] * b.delta[k];
  return v;
}

// The default robot and its rigid-body model, which every centred-form test evaluates.
class CentredForms : public ::testing::Test {
 protected:
  const Model& model = default_model();
  const DynamicModel dm = dynamic_model(model);
};

TEST_F(CentredForms, BothFormulationsMatchTheLibrary) {
  std::mt19937_64 rng(11);
  for (int n = 0; n < 100; ++n) {
    const RandomBox b = random_box(model, rng, 0.0);
    const JointVector q = point_in(b, rng);
    Vec6<double> qa;
    for (int k = 0; k < 6; ++k) qa[k] = q[k];
    const Matrix6 A = joint_space_inertia(dm, q);
    const JointVector g = gravity_torque(dm, q);
    const Mat6<double> A1 = inertia_matrix(dm, qa), A0 = inertia_matrix_frame1(dm, qa);
    const Vec6<double> g1 = gravity_vector(dm, qa), g0 = gravity_vector_frame1(dm, qa);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(g1[i], g[i], 1e-11 * (1 + std::abs(g[i])));
      EXPECT_NEAR(g0[i], g[i], 1e-11 * (1 + std::abs(g[i])));
      for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(A1[i][j], A(i, j), 1e-12 * (1 + std::abs(A(i, j))));
        EXPECT_NEAR(A0[i][j], A(i, j), 1e-12 * (1 + std::abs(A(i, j))));
      }
    }
  }
}

TEST_F(CentredForms, EncloseTheLibraryOnRandomSmallBoxes) {
  std::mt19937_64 rng(12);
  const double slack = 1e-12;  // lib/puma560/dynamics' own rounding
  for (int n = 0; n < 12; ++n) {
    const RandomBox b = random_box(model, rng, n < 6 ? 0.05 : 0.3);
    const MatrixCentredForm A = inertia_centred_form<4>(dm, b.box, b.centre);
    const VectorCentredForm g = gravity_centred_form<4>(dm, b.box, b.centre);
    const auto G = christoffel_centred_form<4>(dm, b.box, b.centre);
    for (int m = 0; m < 10; ++m) {
      const JointVector q = point_in(b, rng);
      const Matrix6 Al = joint_space_inertia(dm, q);
      const JointVector gl = gravity_torque(dm, q);
      const auto Gl = christoffel_symbols(dm, q);
      for (int i = 0; i < 6; ++i) {
        Interval gi = g.centre[i];
        for (int k = 0; k < 6; ++k) gi += g.d[k][i] * b.delta[k];
        EXPECT_LE(gi.lower() - 100 * slack, gl[i]);
        EXPECT_GE(gi.upper() + 100 * slack, gl[i]);
        for (int j = 0; j < 6; ++j) {
          const Interval a = centred_entry(A, b, i, j);
          EXPECT_LE(a.lower() - slack, Al(i, j));
          EXPECT_GE(a.upper() + slack, Al(i, j));
          for (int k = 0; k < 6; ++k) {
            const Interval c = centred_entry(G[k], b, i, j);
            EXPECT_LE(c.lower() - slack, Gl[k](i, j));
            EXPECT_GE(c.upper() + slack, Gl[k](i, j));
          }
        }
      }
      // dGamma_k/dq_l over the box against central differences of lib's Gamma (h = 1e-5: error
      // ~ h^2 |d3 Gamma| + eps / h, below 1e-8 here); only at points away from the box faces.
      JointVector qi = q;
      for (int l = 1; l <= 4; ++l) qi[l] = std::clamp(qi[l], b.lo[l] + 2e-5, b.hi[l] - 2e-5);
      for (int l = 1; l <= 4; ++l) {
        JointVector qp = qi, qm = qi;
        qp[l] += 1e-5;
        qm[l] -= 1e-5;
        const auto Gp = christoffel_symbols(dm, qp), Gm = christoffel_symbols(dm, qm);
        for (int k = 0; k < 6; ++k)
          for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
              const double fd = (Gp[k](i, j) - Gm[k](i, j)) / 2e-5;
              EXPECT_LE(G[k].d[l][i][j].lower() - 1e-7, fd) << k << i << j << " l " << l;
              EXPECT_GE(G[k].d[l][i][j].upper() + 1e-7, fd) << k << i << j << " l " << l;
            }
      }
    }
  }
}

TEST_F(CentredForms, AreMuchNarrowerThanTheNaturalExtensionOnSmallBoxes) {
  std::mt19937_64 rng(13);
  for (int n = 0; n < 10; ++n) {
    const RandomBox b = random_box(model, rng, 0.02);
    // The natural extension of the single frame-0 formulation (the previous method).
    const Mat6<Interval> natural = inertia_matrix_frame1(dm, b.box);
    const MatrixCentredForm A = inertia_centred_form<4>(dm, b.box, b.centre);
    double w_nat = 0, w_cf = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        w_nat += boost::numeric::width(natural[i][j]);
        w_cf += boost::numeric::width(centred_entry(A, b, i, j));
      }
    EXPECT_LT(w_cf, 0.7 * w_nat);
  }
}

// An interval matrix [M - R, M + R] in the eigenbasis of M.
IntervalMatrix interval_around(const Eigen::MatrixXd& M, double r) {
  const int n = static_cast<int>(M.rows());
  IntervalMatrix X(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) X(i, j) = Interval(M(i, j) - r, M(i, j) + r);
  return X;
}

TEST(CholeskyCertificate, RejectsAnIndefiniteMemberAndAcceptsAClearlyDefiniteSet) {
  // diag(1, 2, 3) with off-diagonal (0, 1) in [-2, 2]: the member with 2 there has the
  // eigenvalue 1.5 - sqrt(4.25) < 0.
  IntervalMatrix X(3, 3);
  X(0, 0) = Interval(1.0);
  X(1, 1) = Interval(2.0);
  X(2, 2) = Interval(3.0);
  X(0, 1) = X(1, 0) = Interval(-2.0, 2.0);
  EXPECT_FALSE(interval_cholesky_pd(X));
  const IntervalMatrix I = congruence(Eigen::MatrixXd::Identity(3, 3), [] {
    IntervalMatrix E(3, 3);
    for (int i = 0; i < 3; ++i) E(i, i) = Interval(1.0);
    return E;
  }());
  const double t = certified_lambda_min_lower(X, I);
  EXPECT_LT(t, 1.5 - std::sqrt(4.25));
  // With [-0.1, 0.1]: PD (every member's lambda_min >= 1 - 0.1 > 0 by Gershgorin), certified.
  X(0, 1) = X(1, 0) = Interval(-0.1, 0.1);
  EXPECT_TRUE(interval_cholesky_pd(X));
  const double t2 = certified_lambda_min_lower(X, I);
  EXPECT_GT(t2, 0.98);  // the true minimum: 1.5 - sqrt(0.25 + 0.01) = 0.9901
  EXPECT_LE(t2, 1.5 - std::sqrt(0.26));
  EXPECT_GE(certified_lambda_max_upper(X, I), 3.0);
  EXPECT_LE(certified_lambda_max_upper(X, I), 3.0 + 1e-9);
}

TEST(CholeskyCertificate, BoundsEncloseRandomMembersAndAreTightInTheEigenbasis) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> t(0, 1);
  for (int n = 0; n < 50; ++n) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Random(6, 6);
    M = (M * M.transpose() + 0.05 * Eigen::MatrixXd::Identity(6, 6)).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    const Eigen::MatrixXd& V = es.eigenvectors();
    const double r = 1e-4;
    const IntervalMatrix X = interval_around(M, r);
    IntervalMatrix Id(6, 6);
    for (int i = 0; i < 6; ++i) Id(i, i) = Interval(1.0);
    const IntervalMatrix B = congruence(V, X), G = congruence(V, Id);
    const double lo = certified_lambda_min_lower(B, G), hi = certified_lambda_max_upper(B, G);
    // Weyl: every member is within ||R||_2 <= 6 r of M; the certificate loses about that (the
    // diagonal radius in the eigenbasis) plus second-order terms: allow 12 r.
    EXPECT_GE(lo, es.eigenvalues()(0) - 12 * r);
    EXPECT_LE(hi, es.eigenvalues()(5) + 12 * r);
    for (int m = 0; m < 20; ++m) {
      Eigen::MatrixXd Y(6, 6);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j <= i; ++j)
          Y(i, j) = Y(j, i) = X(i, j).lower() + (X(i, j).upper() - X(i, j).lower()) * t(rng);
      const Eigen::VectorXd ev =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Y, Eigen::EigenvaluesOnly).eigenvalues();
      EXPECT_LE(lo, ev(0));
      EXPECT_GE(hi, ev(5));
    }
  }
}

}  // namespace
