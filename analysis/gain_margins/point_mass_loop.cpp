#include "point_mass_loop.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace puma::gain_margins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLightMassKg = 1e-6;

// The environment's moving mass and damping (M_e', B_e') and the reading's (rho2, rho1) of the
// table in point_mass_loop.hpp.
struct ReadingTerms {
  double M_moving = 0, B_moving = 0, rho2 = 0, rho1 = 0;
};
ReadingTerms terms(const PointMassLoop& p) {
  switch (p.reading) {
    case SensorReading::rigid_surface: return {};
    case SensorReading::moving_mass_penetration: return {p.M_e_kg, p.B_e_N_s_m, 0, 0};
    case SensorReading::moving_mass_interaction:
      return {p.M_e_kg, p.B_e_N_s_m, p.M_e_kg, p.B_e_N_s_m};
  }
  return {};
}

std::array<double, 4> coefficients(const PointMassLoop& p) {
  const ReadingTerms t = terms(p);
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  return {p.mass_kg + t.M_moving + (p.K_f - c) * t.rho2,
          p.K_fv + t.B_moving + (p.K_f - c) * t.rho1 + p.K_fi * t.rho2,
          (1 + p.K_f - c) * p.k_e_N_m + p.K_fi * t.rho1, p.K_fi * p.k_e_N_m};
}

// The stable interval of one parameter (set by `set` on a copy of p), clipped to p > 0.
StableInterval interval_of(const PointMassLoop& p, double nominal,
                           const std::function<void(PointMassLoop&, double)>& set) {
  PointMassLoop q0 = p, q1 = p;
  set(q0, 0.0);
  set(q1, 1.0);
  const std::array<double, 4> a0 = coefficients(q0), a1 = coefficients(q1);
  std::array<double, 4> slope{};
  for (std::size_t i = 0; i < 4; ++i) slope[i] = a1[i] - a0[i];
  StableInterval r = cubic_stable_interval(a0, slope, nominal);
  if (!std::isnan(r.lower)) r.lower = std::max(0.0, r.lower);
  return r;
}

}  // namespace

bool cubic_is_hurwitz(const std::array<double, 4>& a) noexcept {
  return a[0] > 0 && a[1] > 0 && a[2] > 0 && a[3] > 0 && a[1] * a[2] > a[0] * a[3];
}

StableInterval cubic_stable_interval(const std::array<double, 4>& a0,
                                     const std::array<double, 4>& s, double nominal) {
  auto at = [&](double x) {
    return std::array<double, 4>{a0[0] + x * s[0], a0[1] + x * s[1], a0[2] + x * s[2],
                                 a0[3] + x * s[3]};
  };
  if (!cubic_is_hurwitz(at(nominal))) return {kNaN, kNaN};
  // Breakpoints: the roots of each a_i(x) and of h(x) = a1 a2 - a0 a3 = A x^2 + B x + C.
  std::vector<double> br;
  for (std::size_t i = 0; i < 4; ++i)
    if (s[i] != 0) br.push_back(-a0[i] / s[i]);
  const double A = s[1] * s[2] - s[0] * s[3];
  const double B = a0[1] * s[2] + s[1] * a0[2] - a0[0] * s[3] - s[0] * a0[3];
  const double C = a0[1] * a0[2] - a0[0] * a0[3];
  const double scale = std::abs(B) + std::abs(C) + 1e-300;
  if (std::abs(A) * (1 + std::abs(nominal)) <= 1e-15 * scale) {  // linear (k_e-free cases)
    if (B != 0) br.push_back(-C / B);
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      br.push_back(q / A);
      if (q != 0) br.push_back(C / q);
    }
  }
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end()), br.end());
  // Walk outwards from the nominal value over breakpoints across which the cubic stays Hurwitz
  // (a double root of h touches 0 without a change of sign).
  StableInterval r{-kInf, kInf};
  auto stable_at = [&](double x) { return cubic_is_hurwitz(at(x)); };
  for (std::size_t i = 0; i < br.size(); ++i) {
    if (br[i] <= nominal) continue;
    const double next = i + 1 < br.size() ? br[i + 1] : br[i] + 1 + std::abs(br[i]);
    if (!stable_at(0.5 * (br[i] + next))) {
      r.upper = br[i];
      break;
    }
  }
  for (std::size_t i = br.size(); i-- > 0;) {
    if (br[i] >= nominal) continue;
    const double prev = i > 0 ? br[i - 1] : br[i] - 1 - std::abs(br[i]);
    if (!stable_at(0.5 * (br[i] + prev))) {
      r.lower = br[i];
      break;
    }
  }
  return r;
}

ForceLoopModel point_mass_model(const PointMassLoop& p) {
  const ReadingTerms t = terms(p);
  const double mt = p.mass_kg + t.M_moving;  // robot and moving environment together
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  ForceLoopPieces pc;
  pc.A_p.resize(2, 2);
  pc.A_p << 0, 1, -p.k_e_N_m / mt, -t.B_moving / mt;
  pc.B_p.resize(2, 1);
  pc.B_p << 0, 1 / mt;
  // F_m = rho2 x'' + rho1 x' + k_e x with x'' = A_p.row(1) x + tau / mt.
  pc.C_F = Eigen::RowVector2d(p.k_e_N_m, t.rho1) + t.rho2 * pc.A_p.row(1);
  pc.D_F = Eigen::RowVectorXd::Constant(1, t.rho2 / mt);
  pc.K_pos_x = Eigen::MatrixXd::Zero(1, 2);
  pc.c_F = Eigen::VectorXd::Constant(1, c);  // + J^T F_e with the measured F_m
  pc.b_dir = Eigen::VectorXd::Ones(1);
  pc.C_b = Eigen::RowVector2d(0, -p.K_fv);  // (3.28): -K_fv x'
  pc.d_bF = -p.K_f;                         // (3.28): -K_f F_m
  pc.k_z = p.K_fi;
  return assemble_force_loop(pc);
}

std::vector<double> point_mass_polynomial(const PointMassLoop& p) {
  const std::array<double, 4> a = coefficients(p);
  return {a.begin(), a.end()};
}

PointMassRouth point_mass_routh(const PointMassLoop& p) {
  const std::array<double, 4> a = coefficients(p);
  PointMassRouth r;
  r.stable = cubic_is_hurwitz(a);
  r.hurwitz_margin = (a[1] * a[2] - a[0] * a[3]) / (a[1] * a[2]);
  r.max_stable_K_fi = interval_of(p, p.K_fi, [](PointMassLoop& q, double x) { q.K_fi = x; }).upper;
  r.min_stable_K_fv = interval_of(p, p.K_fv, [](PointMassLoop& q, double x) { q.K_fv = x; }).lower;
  r.min_stable_K_f = interval_of(p, p.K_f, [](PointMassLoop& q, double x) { q.K_f = x; }).lower;
  // The mass bound also when m itself is not stable (1/mu < 0 on the sphere): the interval of
  // the light-mass limit then.
  const double m_ref = r.stable ? p.mass_kg : kLightMassKg;
  r.max_stable_mass_kg =
      interval_of(p, m_ref, [](PointMassLoop& q, double x) { q.mass_kg = x; }).upper;
  const StableInterval ke =
      interval_of(p, p.k_e_N_m, [](PointMassLoop& q, double x) { q.k_e_N_m = x; });
  r.min_stable_k_e_N_m = ke.lower;
  r.max_stable_k_e_N_m = ke.upper;
  const StableInterval kappa = interval_of(p, 1.0, [&](PointMassLoop& q, double x) {
    q.K_f = x * p.K_f;
    q.K_fv = x * p.K_fv;
    q.K_fi = x * p.K_fi;
  });
  r.kappa_lower = kappa.lower;
  r.kappa_upper = kappa.upper;
  return r;
}

}  // namespace puma::gain_margins
