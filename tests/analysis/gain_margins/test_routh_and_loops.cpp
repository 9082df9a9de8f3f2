// The Routh test, the linear loop machinery and the point-mass force loop against answers that do
// not come from the code under test: the textbook cubic s^3 + a s^2 + b s + K (stable iff
// 0 < K < a b), polynomial roots, a direct RK4 simulation of the physical point-mass equations, a
// hand-rolled ZOH simulation, and the closed-form ZOH limit of the DNL position loop.
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "linear_loop.hpp"
#include "point_mass_loop.hpp"
#include "routh.hpp"
#include "support/rk4.hpp"

using namespace puma::gain_margins;

TEST(Routh, TextbookCubicIsStableExactlyBelowKEqualsAB) {
  const double a = 3, b = 5;  // boundary K = 15, the crossing roots are +-j sqrt(b)
  EXPECT_TRUE(routh_hurwitz({1, a, b, 14.9}).stable());
  EXPECT_FALSE(routh_hurwitz({1, a, b, 15.1}).stable());
  EXPECT_EQ(routh_hurwitz({1, a, b, 15.1}).sign_changes, 2);
  EXPECT_EQ(routh_hurwitz({1, a, b, -1}).sign_changes, 1);  // one positive real root
  // At K = ab the roots are -a and +-j sqrt(b).
  const auto r = polynomial_roots({1, a, b, a * b});
  for (const auto& x : r) EXPECT_NEAR(std::abs(x.real() * (x.real() + a)), 0, 1e-9);
}

TEST(Routh, SignChangesCountRightHalfPlaneRoots) {
  // (s - 1)(s - 2)(s + 3)(s + 4) = s^4 + 4 s^3 - 7 s^2 - 22 s + 24: two roots on the right.
  EXPECT_EQ(routh_hurwitz({1, 4, -7, -22, 24}).sign_changes, 2);
  // (s + 1)^5: stable.
  EXPECT_TRUE(routh_hurwitz({1, 5, 10, 10, 5, 1}).stable());
}

// The cubic as a loop: plant s (s^2 + a s + b) (a rate loop b inside), loop gain K; the closed
// loop s^3 + a s^2 + b s + kappa K is stable iff kappa K < a b: upper gain margin a b / K at
// omega = sqrt(b), no lower one.
TEST(LinearLoop, GainMarginOfTheTextbookCubicIsABOverK) {
  const double a = 3, b = 5, K = 6;
  ForceLoopModel m;
  m.A_p.resize(3, 3);
  m.A_p << 0, 1, 0, 0, 0, 1, 0, 0, -a;
  m.B_p.resize(3, 1);
  m.B_p << 0, 0, 1;
  m.K_pos.resize(1, 3);
  m.K_pos << 0, -b, 0;  // the rate loop, inside the plant part
  m.b_dir = Eigen::VectorXd::Ones(1);
  m.C_u.resize(3);
  m.C_u << -K, 0, 0;
  m.k_z = 0;
  m.C_z = Eigen::RowVectorXd::Zero(3);
  // Without the force integral (k_z = 0, C_z = 0 would add an inert eigenvalue at 0): the
  // three plant states alone.
  OpenLoop l;
  l.A = m.A_p + m.B_p * m.K_pos;
  l.B = m.B_p * m.b_dir;
  l.C = m.C_u;
  const Margins g = margins(l, 1e-2, 1e3);
  EXPECT_NEAR(g.gain_margin_upper, a * b / K, 1e-9);
  EXPECT_NEAR(g.phase_crossover_upper_rad_s, std::sqrt(b), 1e-9);
  const KappaBoundaries kb = kappa_boundaries(l);
  EXPECT_NEAR(kb.upper, a * b / K, 1e-9);
  EXPECT_EQ(kb.lower, 0);
}

TEST(PointMassLoop, RouthRegionMatchesEigenvaluesAndTheClosedForm) {
  PointMassLoop p{30, 0.3, 1, 2000, 100, 500, 100, true};
  const PointMassRouth r = point_mass_routh(p);
  EXPECT_TRUE(r.stable);
  EXPECT_NEAR(r.max_stable_K_fi, 501.0 * 100 / 30.3, 1e-9);
  EXPECT_NEAR(r.min_stable_K_fv, 30.3 - 1, 1e-12);
  // The state-space closed loop (built independently of the polynomial) agrees on both sides.
  for (double f : {0.98, 1.02}) {
    PointMassLoop q = p;
    q.K_fi = r.max_stable_K_fi * f;
    EXPECT_EQ(stability(continuous_open_loop(point_mass_model(q))).stable, f < 1) << f;
    EXPECT_EQ(point_mass_routh(q).stable, f < 1);
    q = p;
    q.K_fv = r.min_stable_K_fv * f;
    EXPECT_EQ(stability(continuous_open_loop(point_mass_model(q))).stable, f > 1) << f;
  }
  // k_e cancels from the Routh condition: stable for every k_e.
  for (double k : {1e2, 1e4, 1e6}) {
    PointMassLoop q = p;
    q.k_e_N_m = k;
    EXPECT_TRUE(stability(continuous_open_loop(point_mass_model(q))).stable) << k;
  }
  // The eigenvalues are the roots of p(s).
  const auto roots = polynomial_roots(point_mass_polynomial(p));
  const Stability s = stability(continuous_open_loop(point_mass_model(p)));
  for (const auto& x : roots) {
    double best = 1e300;
    for (const auto& l : s.eigenvalues) best = std::min(best, std::abs(x - l));
    EXPECT_LT(best, 1e-8 * std::abs(x));
  }
}

TEST(PointMassLoop, GainMarginLowerIsTheRouthKappa) {
  PointMassLoop p{30, 0.3, 1, 2000, 100, 500, 100, true};
  const OpenLoop l = continuous_open_loop(point_mass_model(p));
  const Margins g = margins(l, 1e-3, 1e5);
  const double kappa = point_mass_routh(p).kappa_lower;  // (30.3 - 1)/500
  EXPECT_NEAR(kappa, 29.3 / 500, 1e-12);
  EXPECT_NEAR(g.gain_margin_lower, kappa, 1e-7);
  EXPECT_TRUE(std::isinf(g.gain_margin_upper));
  EXPECT_NEAR(kappa_boundaries(l).lower, kappa, 1e-7);
  // At the boundary the crossing pair is at omega^2 = a2 / a0 = kappa K_f k_e / (m + M_e).
  EXPECT_NEAR(g.phase_crossover_lower_rad_s, std::sqrt(kappa * 100.0 * 2000 / 30.3), 1e-5);
}

// x(t) of the physical equations (robot mass, environment mass-damper-spring attached, PID
// bracket with F^d feedforward, J^T F compensation), by RK4, against exp(A_cl t) x0 of the model.
TEST(PointMassLoop, StateSpaceModelMatchesADirectSimulationOfTheEquations) {
  const PointMassLoop p{12, 0.3, 1, 5000, 100, 500, 100, true};
  const double Fd = 10;
  // Deviations from the equilibrium x = Fd/k_e, z = -Fd/K_fi, start with x' = 0.01 m/s.
  auto rhs = [&](const Eigen::Vector3d& s) {  // (x, x', z), absolute
    const double F = p.k_e_N_m * s(0);
    const double bracket = Fd + p.K_f * (Fd - F) - p.K_fv * s(1) + p.K_fi * s(2);
    const double tau = bracket + F;  // + J^T F_e
    const double env =
        p.M_e_kg * 0 + p.B_e_N_s_m * s(1) + p.k_e_N_m * s(0);  // M_e moves with the robot
    return Eigen::Vector3d(s(1), (tau - env) / (p.mass_kg + p.M_e_kg), Fd - F);
  };
  const double h = 1e-5, T = 0.3;
  const Eigen::Vector3d s = puma::testing::rk4(
      rhs, Eigen::Vector3d(Fd / p.k_e_N_m, 0.01, -Fd / p.K_fi), h, std::lround(T / h));
  const OpenLoop l = continuous_open_loop(point_mass_model(p));
  const Eigen::MatrixXd Acl = closed_loop_matrix(l);
  Eigen::MatrixXd Phi, G;
  zero_order_hold(Acl, Eigen::MatrixXd::Zero(3, 1), T, Phi, G);
  const Eigen::Vector3d x = Phi * Eigen::Vector3d(0, 0.01, 0);
  EXPECT_NEAR(s(0) - Fd / p.k_e_N_m, x(0), 1e-9);
  EXPECT_NEAR(s(1), x(1), 1e-7);
  EXPECT_NEAR(s(2) + Fd / p.K_fi, x(2), 1e-9);
}

// The sampled loop against a hand-rolled sampled-data simulation: the robot integrated finely
// by RK4 between samples with the torque and the integrator rate held.
TEST(PointMassLoop, SampledModelMatchesAZeroOrderHoldSimulation) {
  const PointMassLoop p{12, 0.3, 1, 2e4, 100, 500, 100, true};
  const double T = 1e-3;
  Eigen::Vector3d s(0, 0.01, 0);  // deviations (x, x', z)
  for (int k = 0; k < 200; ++k) {
    const double F = p.k_e_N_m * s(0);
    const double tau = -p.K_f * F - p.K_fv * s(1) + p.K_fi * s(2) + F;  // held
    const double zrate = -F;                                            // held
    auto f = [&](const Eigen::Vector2d& x) {
      return Eigen::Vector2d(
          x(1), (tau - p.B_e_N_s_m * x(1) - p.k_e_N_m * x(0)) / (p.mass_kg + p.M_e_kg));
    };
    const int sub = 200;
    const Eigen::Vector2d x = puma::testing::rk4(f, Eigen::Vector2d(s(0), s(1)), T / sub, sub);
    s = Eigen::Vector3d(x(0), x(1), s(2) + T * zrate);
  }
  const OpenLoop l = sampled_open_loop(point_mass_model(p), T);
  Eigen::VectorXd x = Eigen::Vector3d(0, 0.01, 0);
  const Eigen::MatrixXd Acl = closed_loop_matrix(l);
  for (int k = 0; k < 200; ++k) x = Acl * x;
  EXPECT_NEAR(s(0), x(0), 1e-10);
  EXPECT_NEAR(s(1), x(1), 1e-8);
  EXPECT_NEAR(s(2), x(2), 1e-10);
}

// The sampled loop's boundary in k_e against its gain margins: at the largest stable k_e the
// margin shrinks to 1 (0 dB), and the discrete margins agree with the eigenvalue kappa boundary.
TEST(PointMassLoop, SampledMarginsAgreeWithTheEigenvalueBoundary) {
  PointMassLoop p{30, 0.3, 1, 2000, 100, 500, 100, true};
  const double T = 1e-3;
  auto stable = [&](double k) {
    PointMassLoop q = p;
    q.k_e_N_m = k;
    return stability(sampled_open_loop(point_mass_model(q), T)).stable;
  };
  ASSERT_TRUE(stable(2000));
  double a = 2000, b = 1e7;
  ASSERT_FALSE(stable(b));
  for (int i = 0; i < 60; ++i) {
    const double m = std::sqrt(a * b);
    (stable(m) ? a : b) = m;
  }
  const OpenLoop l = sampled_open_loop(point_mass_model(p), T);
  const Margins g = margins(l, 1e-2, 1e9);
  const KappaBoundaries kb = kappa_boundaries(l);
  EXPECT_NEAR(g.gain_margin_upper, kb.upper, 1e-6 * kb.upper);
  EXPECT_GT(g.gain_margin_upper, 1);
  PointMassLoop edge = p;
  edge.k_e_N_m = a * (1 - 1e-6);
  const Margins ge = margins(sampled_open_loop(point_mass_model(edge), T), 1e-2, 1e9);
  // On the k_e boundary the loop is on the boundary: one of its margin factors is 1.
  EXPECT_LT(std::min(std::abs(ge.gain_margin_upper - 1), std::abs(ge.gain_margin_lower - 1)), 1e-3)
      << ge.gain_margin_upper << " " << ge.gain_margin_lower;
}

// The DNL position loop e'' + K_v e' + K_p e = 0 under a ZOH: Jury's conditions give
// T_s < min(2 / K_v, 2 K_v / K_p) (proofs/gain_margins.md section 6).
TEST(LinearLoop, ZohDoubleIntegratorLimitIsTwoKvOverKp) {
  const double Kp = 25000, Kv = 158;
  Eigen::MatrixXd A(2, 2), B(2, 1), K(1, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  K << -Kp, -Kv;
  auto stable = [&](double T) {
    Eigen::MatrixXd Phi, G;
    zero_order_hold(A, B, T, Phi, G);
    return stability_of_matrix(Phi + G * K, T).stable;
  };
  const double limit = std::min(2 / Kv, 2 * Kv / Kp);
  EXPECT_TRUE(stable(limit * 0.999));
  EXPECT_FALSE(stable(limit * 1.001));
}
