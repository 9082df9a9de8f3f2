// The force loop as a linear single-loop system, continuous or sampled, and what the analysis
// asks of it: closed-loop eigenvalues, stability, the loop transfer function and its gain and
// phase margins. Derivation: proofs/gain_margins.md.
//
// A loop is split the way the implemented controller is
// (lib/puma560/control/hybrid_controller.cpp):
//   plant       x_p' = A_p x_p + B_p tau                (the robot with the environment attached)
//   controller  tau  = K_pos x_p + b_dir u              (position law + J^T F_e compensation,
//                                                         and the force torque J_n^T u)
//               u    = C_u x_p + k_z z + d_u u           (the bracket of (3.28), linear part)
//               z'   = C_z x_p + d_z u                   (the integral of F^d - F)
// x_p and z are deviations from an equilibrium; constant terms (F^d) are left out. d_u and d_z
// are zero when the sensor reading is a function of the state (k_e delta); with the (1.85)
// reading of a moving environment mass the reading depends on the acceleration, hence on the
// torque, hence on u: the bracket and the integral's rate then have a direct feedthrough from u
// (assemble_force_loop below solves the reading's algebraic loop, as lib/puma560/sim does).
// Continuous: the controller acts at every instant. Sampled (period T_s), as lib/puma560/sim's
// ControllerTiming::sampled does it: tau and the integrator's rate are computed from the state
// at t_k (the (1.85) reading at t_k with the new torque, the simulator's fixed point) and held
// until t_k+1 (zero-order hold, no computation delay), so
//   x_p[k+1] = Phi x_p[k] + Gamma tau[k],  Phi = exp(A_p T_s),  Gamma = int_0^T_s exp(A_p s) ds B_p
//   z[k+1]   = z[k] + T_s (C_z x_p[k] + d_z u[k])   (forward Euler).
// The loop is broken at u: the open loop has input u, output y = C_u x_p + k_z z + d_u u, and
// the closed loop is u = kappa y (kappa = 1 nominal); L = -y/u, so the closed loop is
// 1 + kappa L = 0.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace puma::gain_margins {

struct ForceLoopModel {
  Eigen::MatrixXd A_p;     // N x N
  Eigen::MatrixXd B_p;     // N x n
  Eigen::MatrixXd K_pos;   // n x N
  Eigen::VectorXd b_dir;   // n: torque per newton of u (J_n^T, plus the compensation's share
                           // through an acceleration-dependent reading)
  Eigen::RowVectorXd C_u;  // 1 x N
  double k_z = 0;          // K_fi [1/s]
  Eigen::RowVectorXd C_z;  // 1 x N  (-k_e J_n on the position block)
  double d_u = 0;          // bracket per newton of u through the reading (-K_f dF/du)
  double d_z = 0;          // integral rate per newton of u through the reading (-dF/du)
};

// The pieces of a linearised loop before the reading's algebraic loop is solved: the reading
// F = C_F x_p + D_F tau (D_F = 0 for a reading of the state), the controller's torque
// tau = K_pos_x x_p + c_F F + b_dir u (c_F: the J^T F_e compensation, outside the bracket), the
// bracket u = C_b x_p + d_bF F + k_z z (d_bF = -K_f) and z' = -F.
struct ForceLoopPieces {
  Eigen::MatrixXd A_p, B_p;
  Eigen::RowVectorXd C_F, D_F;  // 1 x N, 1 x n
  Eigen::MatrixXd K_pos_x;      // n x N
  Eigen::VectorXd c_F, b_dir;   // n
  Eigen::RowVectorXd C_b;       // 1 x N
  double d_bF = 0, k_z = 0;
};
// F = G_x x_p + g_u u with G_x = (C_F + D_F K_pos_x) / (1 - D_F c_F), g_u = D_F b_dir / (1 - D_F
// c_F); then K_pos = K_pos_x + c_F G_x, b_dir' = b_dir + c_F g_u, C_u = C_b + d_bF G_x,
// d_u = d_bF g_u, C_z = -G_x, d_z = -g_u. Throws std::domain_error when 1 - D_F c_F = 0 (the
// reading's loop has no solution; lib/puma560/sim refuses it too).
ForceLoopModel assemble_force_loop(const ForceLoopPieces& p);

// The open loop of the state (x_p, z), broken at u. sample_period_s = 0: continuous.
struct OpenLoop {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0;  // direct feedthrough u -> y (d_u)
  double sample_period_s = 0;
  bool sampled() const noexcept { return sample_period_s > 0; }
};

OpenLoop continuous_open_loop(const ForceLoopModel& m);
// Throws std::invalid_argument unless T_s > 0.
OpenLoop sampled_open_loop(const ForceLoopModel& m, double sample_period_s);

// (Phi, Gamma) of x' = A x + B u under a zero-order hold of period T: the blocks of
// exp([[A, B], [0, 0]] T) (Van Loan).
void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T,
                     Eigen::MatrixXd& Phi, Eigen::MatrixXd& Gamma);

// A + kappa B C / (1 - kappa D). Throws std::domain_error when 1 - kappa D = 0.
Eigen::MatrixXd closed_loop_matrix(const OpenLoop& l, double kappa = 1);

struct Stability {
  bool stable = false;
  // Continuous: max Re(lambda) [1/s]. Sampled: ln(max |lambda|) / T_s [1/s], the growth rate per
  // second of the dominant mode (< 0: stable), comparable with the continuous one.
  double growth_rate_s = 0;
  double dominant_frequency_rad_s = 0;            // |Im lambda| (continuous) or |arg lambda| / T_s
  std::vector<std::complex<double>> eigenvalues;  // sorted by decreasing growth
};
Stability stability(const OpenLoop& l, double kappa = 1);
Stability stability_of_matrix(const Eigen::MatrixXd& A_cl, double sample_period_s);

// L(j w) = -(C (jw I - A)^-1 B + D), or with z = exp(j w T_s) for a sampled loop.
std::complex<double> loop_gain(const OpenLoop& l, double omega_rad_s);

struct Margins {
  // Phase crossovers (L real negative): the factor 1/|L| on the loop gain that puts the loop
  // on the stability boundary. upper: the smallest factor > 1 (inf when none: the gain can be
  // raised without limit), lower: the largest factor < 1 (0 when none).
  double gain_margin_upper = 0, gain_margin_lower = 0;
  double phase_crossover_upper_rad_s = 0, phase_crossover_lower_rad_s = 0;
  // Gain crossovers (|L| = 1): the smallest 180 deg + arg L over all of them [deg].
  double phase_margin_deg = 0;
  double gain_crossover_rad_s = 0;
  int gain_crossovers = 0, phase_crossovers = 0;
  bool nominal_stable = false;
};
// Searches [omega_min, omega_max] (sampled: omega_max is capped at the Nyquist pi/T_s, which is
// examined exactly) on a log grid of `grid` points, refining every crossing by bisection.
Margins margins(const OpenLoop& l, double omega_min_rad_s, double omega_max_rad_s, int grid = 4000);

// The stability boundaries in kappa found from the eigenvalues alone (the cross-check of the
// gain margins): scans kappa on a log grid in [kappa_min, kappa_max] and bisects every change of
// stability. upper: the first kappa > 1 where the stable nominal loop becomes unstable (inf when
// none in range), lower: the last kappa < 1 (0 when none).
struct KappaBoundaries {
  double upper = 0, lower = 0;
};
KappaBoundaries kappa_boundaries(const OpenLoop& l, double kappa_min = 1e-4, double kappa_max = 1e4,
                                 int grid = 200);

}  // namespace puma::gain_margins
