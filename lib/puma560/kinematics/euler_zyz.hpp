// Z-Y-Z Euler angles (alpha, beta, gamma) of the tool orientation, (1.14)-(1.17), and
// the matrix E_zyz of (1.63) that maps their rates to the angular velocity in frame 0.
#pragma once

#include <Eigen/Core>

namespace puma {

struct EulerZyz {
  double alpha_rad = 0;  // about z0
  double beta_rad = 0;   // about the new y
  double gamma_rad = 0;  // about the new z
};

// Which branch of (1.15)-(1.17) produced the angles.
enum class EulerCase {
  regular,    // sin(beta) != 0, (1.15); beta in (0, pi)
  beta_zero,  // sin(beta) = 0 with beta = 0, (1.16): alpha set to 0, only alpha+gamma defined
  beta_pi,    // sin(beta) = 0 with beta = pi, (1.17): alpha set to 0, only gamma-alpha defined
};

struct EulerZyzResult {
  EulerZyz angles;
  EulerCase euler_case = EulerCase::regular;
};

// sin(beta) below this is treated as zero: the representation singularity of (1.16)/(1.17).
inline constexpr double kEulerSingularSinBeta = 1e-12;

// (1.14): R = RotZ(alpha) RotY(beta) RotZ(gamma).
Eigen::Matrix3d rotation_from_euler_zyz(const EulerZyz& e) noexcept;

// (1.15)-(1.17). The rotation is assumed orthonormal (callers validate external input).
EulerZyzResult euler_zyz_from_rotation(const Eigen::Matrix3d& R) noexcept;

// (1.63): omega_0 = E_zyz(alpha, beta) [alpha_dot, beta_dot, gamma_dot]^T.
// det E_zyz = -sin(beta): singular at sin(beta) = 0.
Eigen::Matrix3d euler_zyz_rate_matrix(const EulerZyz& e) noexcept;

// d/dt E_zyz(alpha, beta) of (1.63) along (alpha_dot, beta_dot).
Eigen::Matrix3d euler_zyz_rate_matrix_derivative(const EulerZyz& e, double alpha_dot_rad_s,
                                                 double beta_dot_rad_s) noexcept;

}  // namespace puma
