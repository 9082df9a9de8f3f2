#include "puma560/planar/planar_jacobian.hpp"

#include <cmath>
#include <numbers>

namespace puma {

PlanarMatrix planar_jacobian(const PlanarParameters& pp, const PlanarJoints& q) noexcept {
  const double a2 = pp.a2_m, a3 = pp.a3_m, d4 = pp.d4_m, l6 = pp.tool_length_m;
  const double c2 = std::cos(q[0]), s2 = std::sin(q[0]);
  const double c23 = std::cos(q[0] + q[1]), s23 = std::sin(q[0] + q[1]);
  const double phi = q[0] + q[1] + q[2];
  const double tx = l6 * std::cos(phi), tz = -l6 * std::sin(phi);  // d/dphi of l6 (s, c)
  PlanarMatrix J;
  // Thesis (D.11)/(D.12), plus the tool column terms.
  // clang-format off
  J << -a2 * s2 - a3 * s23 + d4 * c23 + tx, -a3 * s23 + d4 * c23 + tx, tx,
       -(a2 * c2 + a3 * c23 + d4 * s23) + tz, -(a3 * c23 + d4 * s23) + tz, tz,
       1, 1, 1;
  // clang-format on
  return J;
}

PlanarMatrix planar_jacobian_derivative(const PlanarParameters& pp, const PlanarJoints& q,
                                        const PlanarJoints& qd) noexcept {
  const double a2 = pp.a2_m, a3 = pp.a3_m, d4 = pp.d4_m, l6 = pp.tool_length_m;
  const double c2 = std::cos(q[0]), s2 = std::sin(q[0]);
  const double c23 = std::cos(q[0] + q[1]), s23 = std::sin(q[0] + q[1]);
  const double phi = q[0] + q[1] + q[2];
  const double w2 = qd[0], w23 = qd[0] + qd[1], w235 = qd[0] + qd[1] + qd[2];
  const double tdx = -l6 * std::sin(phi) * w235, tdz = -l6 * std::cos(phi) * w235;
  PlanarMatrix Jd;
  // Thesis (D.16) (printed with the label J_w), plus the tool terms.
  // clang-format off
  Jd << -(a2 * c2 * w2 + a3 * c23 * w23 + d4 * s23 * w23) + tdx,
        -(a3 * c23 * w23 + d4 * s23 * w23) + tdx, tdx,
        a2 * s2 * w2 + a3 * s23 * w23 - d4 * c23 * w23 + tdz,
        a3 * s23 * w23 - d4 * c23 * w23 + tdz, tdz,
        0, 0, 0;
  // clang-format on
  return Jd;
}

PlanarTask planar_jdot_qdot(const PlanarParameters& pp, const PlanarJoints& q,
                            const PlanarJoints& qd) noexcept {
  return planar_jacobian_derivative(pp, q, qd) * qd;
}

double planar_jacobian_determinant(const PlanarParameters& pp, const PlanarJoints& q) noexcept {
  // Thesis (D.19): Delta = a2 d4 c3 - a2 a3 s3.
  return pp.a2_m * (pp.d4_m * std::cos(q[1]) - pp.a3_m * std::sin(q[1]));
}

std::array<double, 2> planar_singular_theta3_rad(const PlanarParameters& pp) noexcept {
  const double t = std::atan2(pp.d4_m, pp.a3_m);
  return {t, t > 0 ? t - std::numbers::pi : t + std::numbers::pi};
}

}  // namespace puma
