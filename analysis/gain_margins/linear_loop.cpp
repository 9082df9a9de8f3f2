#include "linear_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace puma::gain_margins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The state (x_p, z) of size N + 1 with the controller's u = C_u x_p + k_z z.
Eigen::RowVectorXd output_row(const ForceLoopModel& m) {
  const Eigen::Index N = m.A_p.rows();
  Eigen::RowVectorXd C(N + 1);
  C << m.C_u, m.k_z;
  return C;
}

}  // namespace

OpenLoop continuous_open_loop(const ForceLoopModel& m) {
  const Eigen::Index N = m.A_p.rows();
  OpenLoop l;
  l.A = Eigen::MatrixXd::Zero(N + 1, N + 1);
  l.A.topLeftCorner(N, N) = m.A_p + m.B_p * m.K_pos;
  l.A.bottomLeftCorner(1, N) = m.C_z;
  l.B = Eigen::VectorXd::Zero(N + 1);
  l.B.head(N) = m.B_p * m.b_dir;
  l.B(N) = m.d_z;
  l.C = output_row(m);
  l.D = m.d_u;
  return l;
}

ForceLoopModel assemble_force_loop(const ForceLoopPieces& p) {
  const double den = 1.0 - p.D_F.dot(p.c_F);
  if (!(std::abs(den) > 1e-12))
    throw std::domain_error("assemble_force_loop: the reading's algebraic loop is singular");
  const Eigen::RowVectorXd G_x = (p.C_F + p.D_F * p.K_pos_x) / den;
  const double g_u = p.D_F.dot(p.b_dir) / den;
  ForceLoopModel m;
  m.A_p = p.A_p;
  m.B_p = p.B_p;
  m.K_pos = p.K_pos_x + p.c_F * G_x;
  m.b_dir = p.b_dir + g_u * p.c_F;
  m.C_u = p.C_b + p.d_bF * G_x;
  m.k_z = p.k_z;
  m.C_z = -G_x;
  m.d_u = p.d_bF * g_u;
  m.d_z = -g_u;
  return m;
}

void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T,
                     Eigen::MatrixXd& Phi, Eigen::MatrixXd& Gamma) {
  const Eigen::Index N = A.rows(), n = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N + n, N + n);
  M.topLeftCorner(N, N) = A * T;
  M.topRightCorner(N, n) = B * T;
  const Eigen::MatrixXd E = M.exp();
  Phi = E.topLeftCorner(N, N);
  Gamma = E.topRightCorner(N, n);
}

OpenLoop sampled_open_loop(const ForceLoopModel& m, double sample_period_s) {
  if (!(sample_period_s > 0) || !std::isfinite(sample_period_s))
    throw std::invalid_argument("sampled_open_loop: T_s must be > 0");
  const Eigen::Index N = m.A_p.rows();
  Eigen::MatrixXd Phi, Gamma;
  zero_order_hold(m.A_p, m.B_p, sample_period_s, Phi, Gamma);
  OpenLoop l;
  l.sample_period_s = sample_period_s;
  l.A = Eigen::MatrixXd::Zero(N + 1, N + 1);
  l.A.topLeftCorner(N, N) = Phi + Gamma * m.K_pos;
  l.A.bottomLeftCorner(1, N) = sample_period_s * m.C_z;  // forward Euler: z[k+1] = z[k] + T_s z'[k]
  l.A(N, N) = 1;
  l.B = Eigen::VectorXd::Zero(N + 1);
  l.B.head(N) = Gamma * m.b_dir;
  l.B(N) = sample_period_s * m.d_z;
  l.C = output_row(m);
  l.D = m.d_u;
  return l;
}

Eigen::MatrixXd closed_loop_matrix(const OpenLoop& l, double kappa) {
  // u = kappa (C x + D u): the feedthrough of an acceleration-dependent reading solved for u.
  const double den = 1.0 - kappa * l.D;
  if (!(std::abs(den) > 1e-12))
    throw std::domain_error("closed_loop_matrix: 1 - kappa D = 0, the loop has no solution");
  return l.A + (kappa / den) * l.B * l.C;
}

Stability stability_of_matrix(const Eigen::MatrixXd& A_cl, double sample_period_s) {
  Stability s;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A_cl, /*computeEigenvectors=*/false);
  const Eigen::VectorXcd& ev = es.eigenvalues();
  auto growth = [&](std::complex<double> l) {
    return sample_period_s > 0 ? std::log(std::abs(l)) / sample_period_s : l.real();
  };
  for (Eigen::Index i = 0; i < ev.size(); ++i) s.eigenvalues.push_back(ev[i]);
  std::sort(s.eigenvalues.begin(), s.eigenvalues.end(), [&](auto a, auto b) {
    const double ga = growth(a), gb = growth(b);
    if (ga != gb) return ga > gb;
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  const std::complex<double> d = s.eigenvalues.front();
  s.growth_rate_s = growth(d);
  s.dominant_frequency_rad_s =
      sample_period_s > 0 ? std::abs(std::arg(d)) / sample_period_s : std::abs(d.imag());
  s.stable = s.growth_rate_s < 0;
  return s;
}

Stability stability(const OpenLoop& l, double kappa) {
  return stability_of_matrix(closed_loop_matrix(l, kappa), l.sample_period_s);
}

std::complex<double> loop_gain(const OpenLoop& l, double omega_rad_s) {
  using C = std::complex<double>;
  const C s = l.sampled() ? std::exp(C(0, omega_rad_s * l.sample_period_s)) : C(0, omega_rad_s);
  const Eigen::Index N = l.A.rows();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(N, N) - l.A.cast<C>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(l.B.cast<C>());
  return -((l.C.cast<C>() * x)(0) + l.D);
}

Margins margins(const OpenLoop& l, double omega_min_rad_s, double omega_max_rad_s, int grid) {
  Margins m;
  m.nominal_stable = stability(l).stable;
  m.gain_margin_upper = kInf;
  m.gain_margin_lower = 0;
  m.phase_margin_deg = kInf;
  const double w_nyquist = l.sampled() ? std::numbers::pi / l.sample_period_s : kInf;
  const double w_hi = std::min(omega_max_rad_s, w_nyquist);
  std::vector<double> w(static_cast<std::size_t>(grid));
  for (int i = 0; i < grid; ++i) {
    w[static_cast<std::size_t>(i)] =
        omega_min_rad_s *
        std::pow(w_hi / omega_min_rad_s, static_cast<double>(i) / static_cast<double>(grid - 1));
  }
  // Bisection on a scalar function of omega between two grid points with opposite signs.
  auto refine = [&](auto f, double a, double b) {
    double fa = f(a);
    for (int it = 0; it < 80; ++it) {
      const double c = std::sqrt(a * b);
      const double fc = f(c);
      if ((fc < 0) == (fa < 0)) {
        a = c;
        fa = fc;
      } else {
        b = c;
      }
    }
    return std::sqrt(a * b);
  };
  auto imag = [&](double x) { return loop_gain(l, x).imag(); };
  auto logmag = [&](double x) { return std::log(std::abs(loop_gain(l, x))); };
  auto phase_crossover = [&](double wc) {
    const std::complex<double> L = loop_gain(l, wc);
    if (!(L.real() < 0)) return;
    ++m.phase_crossovers;
    const double factor = 1.0 / std::abs(L);
    if (factor > 1 && factor < m.gain_margin_upper) {
      m.gain_margin_upper = factor;
      m.phase_crossover_upper_rad_s = wc;
    }
    if (factor < 1 && factor > m.gain_margin_lower) {
      m.gain_margin_lower = factor;
      m.phase_crossover_lower_rad_s = wc;
    }
  };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const std::complex<double> La = loop_gain(l, w[i]), Lb = loop_gain(l, w[i + 1]);
    if ((La.imag() < 0) != (Lb.imag() < 0)) phase_crossover(refine(imag, w[i], w[i + 1]));
    if ((std::abs(La) < 1) != (std::abs(Lb) < 1)) {
      const double wc = refine(logmag, w[i], w[i + 1]);
      ++m.gain_crossovers;
      double pm = 180.0 + std::arg(loop_gain(l, wc)) * 180.0 / std::numbers::pi;
      if (pm > 180) pm -= 360;
      if (std::abs(pm) < std::abs(m.phase_margin_deg)) {
        m.phase_margin_deg = pm;
        m.gain_crossover_rad_s = wc;
      }
    }
  }
  // At the Nyquist frequency L of a sampled loop is real: a phase crossover when negative.
  if (l.sampled() && omega_max_rad_s >= w_nyquist) phase_crossover(w_nyquist);
  return m;
}

KappaBoundaries kappa_boundaries(const OpenLoop& l, double kappa_min, double kappa_max, int grid) {
  KappaBoundaries b{kInf, 0};
  auto stable = [&](double k) { return stability(l, k).stable; };
  auto bisect = [&](double a, double c) {  // stable(a) != stable(c)
    const bool sa = stable(a);
    for (int it = 0; it < 60; ++it) {
      const double m = std::sqrt(a * c);
      if (stable(m) == sa)
        a = m;
      else
        c = m;
    }
    return std::sqrt(a * c);
  };
  // From kappa = 1 outwards by the factor step: the first change of stability on the grid,
  // bisected, or `none` when there is none.
  const bool stable_at_1 = stable(1);
  auto first_change = [&](double step, double none) {
    double prev = 1;
    for (int i = 1; i <= grid; ++i) {
      const double k = std::pow(step, i);
      if (stable(k) != stable_at_1) return bisect(prev, k);
      prev = k;
    }
    return none;
  };
  b.upper = first_change(std::pow(kappa_max, 1.0 / grid), b.upper);
  b.lower = first_change(std::pow(kappa_min, 1.0 / grid), b.lower);
  return b;
}

}  // namespace puma::gain_margins
