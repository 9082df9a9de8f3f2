// The force-loop mobility of the hybrid DNL law (proofs/hybrid_control.md section 7): the
// normal acceleration of the tool per unit force command w of (3.28) (torque J_n^T w) once
// the position loop, in the high-gain limit, has removed every acceleration of the
// position-controlled directions (B dq_dd = 0, B = S J_c: the rows of J_c without z_c).
//   Euclidean (S J_c)^+ (the thesis' law, (2.18)-(2.20)): the loop reacts with a torque
//     A B^T lambda, so A dq_dd = J_n^T w + A B^T lambda and
//       mu_euclidean = (J_n N)(N^T A^-1 J_n^T),
//     N the unit vector spanning ker B. Not sign-definite: N is orthogonal to the rows of B
//     in the Euclidean metric, not in the inertia metric (J_c^-T A^-1 J_c^T is not symmetric).
//   inertia-weighted A^-1 B^T (B A^-1 B^T)^-1 (the remedy, PseudoInverse::inertia_weighted):
//     the reaction is B^T lambda, A dq_dd = J_n^T w + B^T lambda, and
//       mu_inertia_weighted = (J_n N)^2 / (N^T A N) > 0;
//   no position loop: J_n A^-1 J_n^T, the inverse of the operational-space mass along z_c.
// In the point-mass model of the force loop (section 6) the effective mass is 1 / mu: Routh
// needs 1 / mu + M_e < (K_fv + B_e) K_f / K_fi, i.e. mu > 2.0e-3 /kg with the thesis' gains,
// and mu < 0 makes the loop diverge. All three are in 1/kg when the rows of J_c are in metres (the
// normal row z_c . J_v always is).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/dynamic_model.hpp"

namespace puma {

struct ForceMobility {
  double euclidean_per_kg = 0;         // (J_n N)(N^T A^-1 J_n^T)
  double inertia_weighted_per_kg = 0;  // (J_n N)^2 / (N^T A N)
  double unconstrained_per_kg = 0;     // J_n A^-1 J_n^T (1 / Lambda_nn)
  double J_n_N = 0;                    // J_n N [m/rad]; N's sign is arbitrary, mu is not
  Eigen::VectorXd null_vector{};       // N, unit, spanning ker B
  // sigma_min(B) / sigma_max(B): how well ker B is defined (0 at a singularity of B).
  double B_conditioning = 0;
};

// From A (n x n, the true joint-space inertia of the free joints [kg m^2]) and J_c (n x n:
// control coordinates x free joints, (3.63); row normal_row is z_c, the force-controlled one).
// Throws std::invalid_argument when the sizes do not match (J_c must be square, so that ker B
// is one-dimensional), normal_row is out of range or an entry is non-finite;
// std::domain_error when A is not symmetric positive definite or B = J_c without its normal
// row is rank-deficient (sigma_min(B) <= min_B_conditioning sigma_max(B): ker B is not a
// line).
ForceMobility force_mobility(const Eigen::MatrixXd& A, const Eigen::MatrixXd& J_c, int normal_row,
                             double min_B_conditioning = 1e-10);

// At a robot state: A = joint_space_inertia(dm, q) on `free_joints` (with the rotor
// inertias Jm G^2 when dm.options says so, as in the plant), J_c = c.P c.J and the normal
// row c.normal_row of the control coordinates of task_coordinates (the compliance frame is
// the reference's). The same throws as above, and std::invalid_argument when c does not
// have one column per free joint.
ForceMobility force_mobility(const DynamicModel& dm, const std::vector<int>& free_joints,
                             const JointVector& q_rad, const TaskCoordinates& c,
                             double min_B_conditioning = 1e-10);

}  // namespace puma
