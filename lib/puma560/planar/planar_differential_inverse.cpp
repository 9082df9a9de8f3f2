#include "puma560/planar/planar_differential_inverse.hpp"

#include <cmath>

namespace puma {

PlanarJacobianInverse planar_jacobian_inverse(const PlanarParameters& pp, const PlanarJoints& q_rad,
                                              double singular_determinant_m2) noexcept {
  PlanarJacobianInverse out;
  const double a2 = pp.a2_m, a3 = pp.a3_m, d4 = pp.d4_m, l6 = pp.tool_length_m;
  const double c2 = std::cos(q_rad[0]), s2 = std::sin(q_rad[0]);
  const double c23 = std::cos(q_rad[0] + q_rad[1]), s23 = std::sin(q_rad[0] + q_rad[1]);
  const double phi = q_rad[0] + q_rad[1] + q_rad[2];
  const double det = planar_jacobian_determinant(pp, q_rad);  // (D.19)
  out.determinant_m2 = det;
  if (!(std::abs(det) > singular_determinant_m2)) {
    out.singular = true;
    return out;
  }
  PlanarMatrix adj;
  // Thesis (D.17), entry (3,2) = +a2 s2 (printed -a2 s2).
  // clang-format off
  adj << -(a3 * c23 + d4 * s23), a3 * s23 - d4 * c23, 0,
         a2 * c2 + a3 * c23 + d4 * s23, -(a2 * s2 + a3 * s23) + d4 * c23, 0,
         -a2 * c2, a2 * s2, det;
  // clang-format on
  PlanarMatrix Jw_inv = adj / det;
  // Tool point: J_E = (I + u e3^T) J_w, so J_E^-1 = J_w^-1 (I - u e3^T).
  const double ux = l6 * std::cos(phi), uz = -l6 * std::sin(phi);
  out.J_inv = Jw_inv;
  out.J_inv.col(2) = Jw_inv.col(2) - ux * Jw_inv.col(0) - uz * Jw_inv.col(1);
  return out;
}

namespace {

// q_dd = J^-1 (X_dd - J_dot q_dot) at the rates q_dot, (D.18)/(D.19) corrected; the motion
// is marked singular when the inverse is.
PlanarJointMotion joint_motion(const PlanarJacobianInverse& inv, const PlanarParameters& pp,
                               const PlanarJoints& q_rad, const PlanarJoints& qd_rad_s,
                               const PlanarTask& Xdd) noexcept {
  PlanarJointMotion out;
  out.singular = inv.singular;
  if (inv.singular) return out;
  out.qd_rad_s = qd_rad_s;
  out.qdd_rad_s2 = inv.J_inv * (Xdd - planar_jdot_qdot(pp, q_rad, qd_rad_s));
  return out;
}

}  // namespace

PlanarJointMotion planar_joint_acceleration(const PlanarParameters& pp, const PlanarJoints& q_rad,
                                            const PlanarJoints& qd_rad_s, const PlanarTask& Xdd,
                                            double singular_determinant_m2) noexcept {
  const PlanarJacobianInverse inv = planar_jacobian_inverse(pp, q_rad, singular_determinant_m2);
  return joint_motion(inv, pp, q_rad, qd_rad_s, Xdd);  // (D.18) corrected
}

PlanarJointMotion planar_joint_motion(const PlanarParameters& pp, const PlanarJoints& q_rad,
                                      const PlanarTask& Xd, const PlanarTask& Xdd,
                                      double singular_determinant_m2) noexcept {
  const PlanarJacobianInverse inv = planar_jacobian_inverse(pp, q_rad, singular_determinant_m2);
  if (inv.singular) return joint_motion(inv, pp, q_rad, PlanarJoints::Zero(), Xdd);
  return joint_motion(inv, pp, q_rad, inv.J_inv * Xd, Xdd);  // (D.17), then (D.19) corrected
}

}  // namespace puma
