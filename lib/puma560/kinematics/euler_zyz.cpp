#include "puma560/kinematics/euler_zyz.hpp"

#include <cmath>
#include <numbers>

namespace puma {

Eigen::Matrix3d rotation_from_euler_zyz(const EulerZyz& e) noexcept {
  const double ca = std::cos(e.alpha_rad), sa = std::sin(e.alpha_rad);
  const double cb = std::cos(e.beta_rad), sb = std::sin(e.beta_rad);
  const double cg = std::cos(e.gamma_rad), sg = std::sin(e.gamma_rad);
  Eigen::Matrix3d R;
  // Thesis (1.14).
  // clang-format off
  R << ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb,
       sa * cb * cg + ca * sg, -sa * cb * sg + ca * cg, sa * sb,
       -sb * cg, sb * sg, cb;
  // clang-format on
  return R;
}

EulerZyzResult euler_zyz_from_rotation(const Eigen::Matrix3d& R) noexcept {
  EulerZyzResult out;
  const double sb = std::hypot(R(2, 0), R(2, 1));
  if (sb > kEulerSingularSinBeta) {
    // (1.15). Dividing r13, r23, r32, r31 by sin(beta) > 0 does not change the atan2
    // quadrant, so it is omitted.
    out.angles.beta_rad = std::atan2(sb, R(2, 2));
    out.angles.alpha_rad = std::atan2(R(1, 2), R(0, 2));
    out.angles.gamma_rad = std::atan2(R(2, 1), -R(2, 0));
    out.euler_case = EulerCase::regular;
  } else if (R(2, 2) > 0) {
    // (1.16)
    out.angles = {0, 0, std::atan2(-R(0, 1), R(0, 0))};
    out.euler_case = EulerCase::beta_zero;
  } else {
    // (1.17)
    out.angles = {0, std::numbers::pi, std::atan2(R(0, 1), -R(0, 0))};
    out.euler_case = EulerCase::beta_pi;
  }
  return out;
}

Eigen::Matrix3d euler_zyz_rate_matrix(const EulerZyz& e) noexcept {
  const double ca = std::cos(e.alpha_rad), sa = std::sin(e.alpha_rad);
  const double cb = std::cos(e.beta_rad), sb = std::sin(e.beta_rad);
  Eigen::Matrix3d E;
  // Thesis (1.63): columns are z0, y' and z'' in frame 0.
  // clang-format off
  E << 0, -sa, ca * sb,
       0, ca, sa * sb,
       1, 0, cb;
  // clang-format on
  return E;
}

Eigen::Matrix3d euler_zyz_rate_matrix_derivative(const EulerZyz& e, double alpha_dot_rad_s,
                                                 double beta_dot_rad_s) noexcept {
  const double ad = alpha_dot_rad_s, bd = beta_dot_rad_s;
  const double ca = std::cos(e.alpha_rad), sa = std::sin(e.alpha_rad);
  const double cb = std::cos(e.beta_rad), sb = std::sin(e.beta_rad);
  Eigen::Matrix3d Ed;
  // d/dt of (1.63): E = [0, -sa, ca sb; 0, ca, sa sb; 1, 0, cb].
  // clang-format off
  Ed << 0, -ca * ad, -sa * sb * ad + ca * cb * bd,
        0, -sa * ad, ca * sb * ad + sa * cb * bd,
        0, 0, -sb * bd;
  // clang-format on
  return Ed;
}

}  // namespace puma
