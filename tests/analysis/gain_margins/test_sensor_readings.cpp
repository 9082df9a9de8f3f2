// The point-mass force loop under the three sensor readings lib/puma560/sim simulates (rigid
// surface, moving mass read as k_e delta, moving mass read by (1.85)), against oracles that do not
// come from the code under test: the polynomials typed out from proofs/gain_margins.md, a
// state-space model built here from the physical equations (the reading's algebraic loop solved as
// a 2 x 2 linear system), the Routh closed forms typed out, and a hand-rolled sampled-data
// simulation that solves the (1.85) loop at every sample as lib/puma560/sim does.
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "linear_loop.hpp"
#include "point_mass_loop.hpp"
#include "routh.hpp"
#include "support/rk4.hpp"

using namespace puma::gain_margins;

namespace {

// The reading's and the moving environment's terms: (M_e', B_e', rho2, rho1).
std::array<double, 4> physical_terms(const PointMassLoop& p) {
  switch (p.reading) {
    case SensorReading::rigid_surface: return {0, 0, 0, 0};
    case SensorReading::moving_mass_penetration: return {p.M_e_kg, p.B_e_N_s_m, 0, 0};
    case SensorReading::moving_mass_interaction:
      return {p.M_e_kg, p.B_e_N_s_m, p.M_e_kg, p.B_e_N_s_m};
  }
  return {};
}

// (x'', F_m) at deviations (x, x', z): m x'' = b + c F_m - f, f = M_e' x'' + B_e' x' + k_e x,
// F_m = rho2 x'' + rho1 x' + k_e x, b = -K_f F_m - K_fv x' + K_fi z.
Eigen::Vector2d acceleration_and_reading(const PointMassLoop& p, const Eigen::Vector3d& s) {
  const auto [Me, Be, r2, r1] = physical_terms(p);
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  Eigen::Matrix2d M;
  M << p.mass_kg + Me, p.K_f - c, -r2, 1;
  const Eigen::Vector2d rhs(-(p.K_fv + Be) * s(1) - p.k_e_N_m * s(0) + p.K_fi * s(2),
                            r1 * s(1) + p.k_e_N_m * s(0));
  return M.fullPivLu().solve(rhs);
}

// The closed loop (x, x', z)' = A_cl (x, x', z) of the physical equations, column by column.
Eigen::Matrix3d physical_closed_loop(const PointMassLoop& p) {
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    const Eigen::Vector2d aF = acceleration_and_reading(p, e);
    A.col(j) << e(1), aF(0), -aF(1);
  }
  return A;
}

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd ev = A.eigenvalues();
  return {ev.data(), ev.data() + ev.size()};
}

// Every root has an eigenvalue within rel |root| + 1e-12 max |root| (the eigensolvers' rounding
// on a spectrum spread over four decades), and the counts agree.
::testing::AssertionResult same_spectrum(const std::vector<std::complex<double>>& roots,
                                         const std::vector<std::complex<double>>& eig, double rel) {
  if (roots.size() != eig.size())
    return ::testing::AssertionFailure()
           << roots.size() << " roots against " << eig.size() << " eigenvalues";
  double largest = 0;
  for (const auto& x : roots) largest = std::max(largest, std::abs(x));
  for (const auto& x : roots) {
    double best = 1e300;
    for (const auto& l : eig) best = std::min(best, std::abs(x - l));
    if (!(best < rel * std::abs(x) + 1e-12 * largest))
      return ::testing::AssertionFailure()
             << "root " << x << ": nearest eigenvalue " << best << " away";
  }
  return ::testing::AssertionSuccess();
}

double max_real(const Eigen::MatrixXd& A) { return A.eigenvalues().real().maxCoeff(); }

PointMassLoop thesis(double m, SensorReading r) {
  return PointMassLoop{.mass_kg = m,
                       .M_e_kg = 0.3,
                       .B_e_N_s_m = 1,
                       .k_e_N_m = 2000,
                       .K_f = 100,
                       .K_fv = 500,
                       .K_fi = 100,
                       .compensate_measured_force = true,
                       .reading = r};
}

}  // namespace

// The three polynomials of proofs/gain_margins.md section 1, typed out, for m = 30 kg.
TEST(SensorReadings, PolynomialsAreTheProofsForTheThesisGains) {
  const double m = 30, Me = 0.3, Be = 1, ke = 2000, Kf = 100, Kfv = 500, Kfi = 100;
  const std::vector<double> rigid = {m, Kfv, Kf * ke, Kfi * ke};
  const std::vector<double> mixture = {m + Me, Kfv + Be, Kf * ke, Kfi * ke};
  const std::vector<double> interaction = {m + Kf * Me, Kfv + Kf * Be + Kfi * Me,
                                           Kf * ke + Kfi * Be, Kfi * ke};
  const std::vector<std::vector<double>> expected = {rigid, mixture, interaction};
  for (std::size_t k = 0; k < kAllSensorReadings.size(); ++k) {
    const std::vector<double> a = point_mass_polynomial(thesis(m, kAllSensorReadings[k]));
    ASSERT_EQ(a.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(a[i], expected[k][i], 1e-12 * expected[k][i]) << k << " " << i;
  }
}

// The eigenvalues of the physical state-space model are the roots of p(s), and so are those of
// the loop model (assemble_force_loop, with the (1.85) feedthrough), for every reading, with and
// without the J^T F_e compensation, at soft and stiff k_e and light and heavy m.
TEST(SensorReadings, PolynomialRootsAreTheStateSpaceEigenvaluesUnderEachReading) {
  for (SensorReading r : kAllSensorReadings) {
    for (double m : {0.5, 5.0, 30.0, 400.0}) {
      for (double ke : {2000.0, 1e5}) {
        for (bool c : {true, false}) {
          PointMassLoop p = thesis(m, r);
          p.k_e_N_m = ke;
          p.compensate_measured_force = c;
          SCOPED_TRACE(to_string(r) + " m " + std::to_string(m) + " k_e " + std::to_string(ke) +
                       (c ? " compensated" : " uncompensated"));
          const auto roots = polynomial_roots(point_mass_polynomial(p));
          EXPECT_TRUE(same_spectrum(roots, eigenvalues(physical_closed_loop(p)), 1e-9));
          EXPECT_TRUE(same_spectrum(
              roots, eigenvalues(closed_loop_matrix(continuous_open_loop(point_mass_model(p)))),
              1e-9));
        }
      }
    }
  }
}

// The Routh closed forms typed out: the largest stable robot-side mass at the thesis gains is
// K_fv K_f / K_fi = 500 kg (rigid), (K_fv + B_e) K_f / K_fi - M_e = 500.7 kg (moving mass, k_e
// delta), and ((K_fv + K_f B_e)(K_f + K_fi B_e / k_e) + K_fi^2 M_e B_e / k_e) / K_fi = 600.315 kg
// ((1.85)); the (1.85) loop with a heavier mass is stable only below
// k_e* = a1 K_fi B_e / (m K_fi - K_f (K_fv + K_f B_e)).
TEST(SensorReadings, RouthBoundariesAreTheClosedForms) {
  const double Me = 0.3, Be = 1, ke = 2000, Kf = 100, Kfv = 500, Kfi = 100;
  EXPECT_NEAR(point_mass_routh(thesis(30, SensorReading::rigid_surface)).max_stable_mass_kg,
              Kfv * Kf / Kfi, 1e-9);
  EXPECT_NEAR(
      point_mass_routh(thesis(30, SensorReading::moving_mass_penetration)).max_stable_mass_kg,
      (Kfv + Be) * Kf / Kfi - Me, 1e-9);
  const double m_max_1_85 =
      ((Kfv + Kf * Be) * (Kf + Kfi * Be / ke) + Kfi * Kfi * Me * Be / ke) / Kfi;
  EXPECT_NEAR(m_max_1_85, 600.315, 1e-9);
  EXPECT_NEAR(
      point_mass_routh(thesis(30, SensorReading::moving_mass_interaction)).max_stable_mass_kg,
      m_max_1_85, 1e-9);
  // A negative mass (1/mu < 0) is unstable, and the mass bound is still reported.
  const PointMassRouth neg = point_mass_routh(thesis(-723, SensorReading::rigid_surface));
  EXPECT_FALSE(neg.stable);
  EXPECT_NEAR(neg.max_stable_mass_kg, Kfv * Kf / Kfi, 1e-9);
  EXPECT_TRUE(std::isnan(neg.max_stable_K_fi));
  // Rigid: K_fi < K_fv K_f / m, K_fv > m K_fi / K_f, K_f > m K_fi / K_fv, kappa > m K_fi /
  // (K_fv K_f); k_e cancels (stable for every k_e).
  const PointMassRouth rr = point_mass_routh(thesis(30, SensorReading::rigid_surface));
  EXPECT_TRUE(rr.stable);
  EXPECT_NEAR(rr.max_stable_K_fi, Kfv * Kf / 30, 1e-9);
  EXPECT_NEAR(rr.min_stable_K_fv, 30 * Kfi / Kf, 1e-9);
  EXPECT_NEAR(rr.min_stable_K_f, 30 * Kfi / Kfv, 1e-9);
  EXPECT_NEAR(rr.kappa_lower, 30 * Kfi / (Kfv * Kf), 1e-12);
  EXPECT_TRUE(std::isinf(rr.kappa_upper));
  EXPECT_EQ(rr.min_stable_k_e_N_m, 0);
  EXPECT_TRUE(std::isinf(rr.max_stable_k_e_N_m));
  // (1.85): kappa_lower = m K_fi k_e / (a1' a2' - K_f M_e K_fi k_e) with the gain parts
  // a1' = K_fv + K_f B_e + K_fi M_e, a2' = K_f k_e + K_fi B_e.
  const PointMassRouth ri = point_mass_routh(thesis(30, SensorReading::moving_mass_interaction));
  const double a1 = Kfv + Kf * Be + Kfi * Me, a2 = Kf * ke + Kfi * Be;
  EXPECT_NEAR(ri.kappa_lower, 30 * Kfi * ke / (a1 * a2 - Kf * Me * Kfi * ke), 1e-12);
  EXPECT_TRUE(std::isinf(ri.max_stable_k_e_N_m));  // m = 30 < 600 kg: stable for every k_e
  const double heavy = 700;
  const PointMassRouth rh = point_mass_routh(thesis(heavy, SensorReading::moving_mass_interaction));
  EXPECT_FALSE(rh.stable);  // k_e = 2000 is far above its k_e*
  const double ke_star = a1 * Kfi * Be / (heavy * Kfi - Kf * (Kfv + Kf * Be));
  PointMassLoop soft = thesis(heavy, SensorReading::moving_mass_interaction);
  soft.k_e_N_m = 0.5 * ke_star;
  const PointMassRouth rs = point_mass_routh(soft);
  EXPECT_TRUE(rs.stable);
  EXPECT_NEAR(rs.max_stable_k_e_N_m, ke_star, 1e-9 * ke_star);
  EXPECT_EQ(rs.min_stable_k_e_N_m, 0);
}

// At each Routh boundary the physical state-space model has a pair of eigenvalues on the
// imaginary axis at +-j sqrt(a3 / a1) (the cubic factors as (a0 s + a1)(s^2 + a3 / a1) there),
// and it is stable just inside and unstable just outside.
TEST(SensorReadings, RouthBoundaryIsWhereARootPairCrossesTheImaginaryAxis) {
  struct Boundary {
    const char* name;
    double PointMassRouth::*field;
    double PointMassLoop::*param;
    bool upper;  // the loop is stable below the boundary
  };
  const std::vector<Boundary> boundaries = {
      {"mass", &PointMassRouth::max_stable_mass_kg, &PointMassLoop::mass_kg, true},
      {"K_fi", &PointMassRouth::max_stable_K_fi, &PointMassLoop::K_fi, true},
      {"K_fv", &PointMassRouth::min_stable_K_fv, &PointMassLoop::K_fv, false},
      {"K_f", &PointMassRouth::min_stable_K_f, &PointMassLoop::K_f, false},
  };
  // m = 300 kg: heavy enough that every boundary is positive under every reading (with m = 30
  // the (1.85) loop is stable for any K_fv >= 0).
  for (SensorReading r : kAllSensorReadings) {
    for (const Boundary& b : boundaries) {
      SCOPED_TRACE(to_string(r) + " " + b.name);
      const PointMassLoop p = thesis(300, r);
      const double edge = point_mass_routh(p).*b.field;
      ASSERT_TRUE(std::isfinite(edge) && edge > 0) << edge;
      PointMassLoop q = p;
      q.*b.param = edge;
      const std::vector<double> a = point_mass_polynomial(q);
      const double omega = std::sqrt(a[3] / a[1]);
      const Eigen::Matrix3d A = physical_closed_loop(q);
      const auto ev = eigenvalues(A);
      int on_axis = 0;
      for (const auto& l : ev)
        if (std::abs(l.real()) < 1e-7 * omega &&
            std::abs(std::abs(l.imag()) - omega) < 1e-7 * omega)
          ++on_axis;
      EXPECT_EQ(on_axis, 2);
      for (double f : {1 - 1e-4, 1 + 1e-4}) {
        q.*b.param = edge * f;
        const bool inside = b.upper ? f < 1 : f > 1;
        EXPECT_EQ(max_real(physical_closed_loop(q)) < 0, inside) << f;
        EXPECT_EQ(point_mass_routh(q).stable, inside) << f;
      }
    }
    // The gain factor kappa on all three gains: the same crossing.
    const PointMassLoop p = thesis(300, r);
    const double kl = point_mass_routh(p).kappa_lower;
    ASSERT_GT(kl, 0);
    for (double f : {1 - 1e-4, 1 + 1e-4}) {
      PointMassLoop q = p;
      q.K_f *= kl * f;
      q.K_fv *= kl * f;
      q.K_fi *= kl * f;
      EXPECT_EQ(max_real(physical_closed_loop(q)) < 0, f > 1) << to_string(r) << " kappa " << f;
    }
  }
}

// The frequency-response margins of the loop model (with the (1.85) feedthrough D) against the
// Routh kappa, and the gain crossing at the boundary on the imaginary-axis pair.
TEST(SensorReadings, GainReductionMarginIsTheRouthKappaUnderEachReading) {
  for (SensorReading r : kAllSensorReadings) {
    SCOPED_TRACE(to_string(r));
    const PointMassLoop p = thesis(30, r);
    const OpenLoop l = continuous_open_loop(point_mass_model(p));
    const Margins g = margins(l, 1e-3, 1e5);
    const double kappa = point_mass_routh(p).kappa_lower;
    EXPECT_NEAR(g.gain_margin_lower, kappa, 1e-7 * kappa);
    EXPECT_NEAR(kappa_boundaries(l).lower, kappa, 1e-7 * kappa);
    EXPECT_TRUE(std::isinf(g.gain_margin_upper));
    // At kappa the cubic is on the boundary: the crossing is at sqrt(a3 / a1) of that cubic.
    PointMassLoop q = p;
    q.K_f *= kappa;
    q.K_fv *= kappa;
    q.K_fi *= kappa;
    const std::vector<double> a = point_mass_polynomial(q);
    EXPECT_NEAR(g.phase_crossover_lower_rad_s, std::sqrt(a[3] / a[1]),
                1e-6 * std::sqrt(a[3] / a[1]));
  }
  // The (1.85) loop has the direct feedthrough d_u = -K_f M_e / m.
  EXPECT_NEAR(point_mass_model(thesis(30, SensorReading::moving_mass_interaction)).d_u,
              -100 * 0.3 / 30, 1e-12);
  EXPECT_EQ(point_mass_model(thesis(30, SensorReading::rigid_surface)).d_u, 0);
}

// The sampled (1.85) loop against a hand-rolled sampled-data simulation: at each sample the
// reading and the torque are solved together (the 2 x 2 system, as lib/puma560/sim's fixed point),
// held, and the plant (robot + environment mass) is integrated finely by RK4 to the next sample.
TEST(SensorReadings, SampledInteractionLoopMatchesAZeroOrderHoldSimulation) {
  PointMassLoop p = thesis(12, SensorReading::moving_mass_interaction);
  p.k_e_N_m = 2e4;
  const double T = 1e-3, Me = p.M_e_kg, Be = p.B_e_N_s_m;
  Eigen::Vector3d s(0, 0.01, 0);  // deviations (x, x', z)
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d aF = acceleration_and_reading(p, s);
    const double F = aF(1);
    const double tau = F - p.K_f * F - p.K_fv * s(1) + p.K_fi * s(2);  // held
    auto f = [&](const Eigen::Vector2d& x) {
      return Eigen::Vector2d(x(1), (tau - Be * x(1) - p.k_e_N_m * x(0)) / (p.mass_kg + Me));
    };
    const int sub = 200;
    const Eigen::Vector2d x = puma::testing::rk4(f, Eigen::Vector2d(s(0), s(1)), T / sub, sub);
    s = Eigen::Vector3d(x(0), x(1), s(2) - T * F);
  }
  const Eigen::MatrixXd Acl = closed_loop_matrix(sampled_open_loop(point_mass_model(p), T));
  Eigen::VectorXd x = Eigen::Vector3d(0, 0.01, 0);
  for (int k = 0; k < 200; ++k) x = Acl * x;
  EXPECT_NEAR(s(0), x(0), 1e-10);
  EXPECT_NEAR(s(1), x(1), 1e-8);
  EXPECT_NEAR(s(2), x(2), 1e-10);
  EXPECT_GT(std::abs(s(0)), 1e-8);  // the comparison is not between two zeros
}

// The stable interval of an affine family against a direct scan of the Hurwitz test.
TEST(SensorReadings, CubicStableIntervalMatchesAScan) {
  // a(p) = (1, 2 + p, 3 + 2 p, 10 - p): h = (2 + p)(3 + 2p) - (10 - p) = 2p^2 + 8p - 4.
  const std::array<double, 4> a0 = {1, 2, 3, 10}, s = {0, 1, 2, -1};
  const StableInterval r = cubic_stable_interval(a0, s, 5);
  EXPECT_NEAR(r.lower, -2 + std::sqrt(6.0), 1e-12);  // root of h
  EXPECT_NEAR(r.upper, 10, 1e-12);                   // a3 = 0
  for (int i = 0; i < 2000; ++i) {
    const double x = -5 + 0.01 * i + 0.001;  // off the breakpoints
    const std::array<double, 4> a = {a0[0] + x * s[0], a0[1] + x * s[1], a0[2] + x * s[2],
                                     a0[3] + x * s[3]};
    EXPECT_EQ(cubic_is_hurwitz(a), x > r.lower && x < r.upper) << x;
    EXPECT_EQ(cubic_is_hurwitz(a), routh_hurwitz({a[0], a[1], a[2], a[3]}).stable()) << x;
  }
  EXPECT_TRUE(std::isnan(cubic_stable_interval(a0, s, 0).lower));  // not stable at 0
}
