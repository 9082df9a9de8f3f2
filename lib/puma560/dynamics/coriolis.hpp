// The Coriolis/centrifugal matrix C(q, qd) built from the Christoffel symbols of A(q), so
// that C qd is the velocity term of (1.79) and A_dot - 2C is skew-symmetric (the passive
// law of chapter 3 relies on exactly this matrix), and the thesis' factorised form of
// (1.79): B(q) acting on [qd qd] and the centrifugal matrix acting on [qd^2].
//
// Algorithm (derivation in proofs/coriolis_matrix.md): with p = A qd the generalised
// momentum, C = 1/2 A_dot + 1/2 (dp/dq - (dp/dq)^T), where A_dot and dp/dq are computed
// exactly in O(n^2) from the spatial joint axes, link velocities and composite inertias.
// The rotor inertias are constant and do not enter C.
#pragma once

#include <array>

#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

// C(q, qd) [kg m^2 / s]. Throws std::invalid_argument on non-finite input.
Matrix6 coriolis_matrix(const DynamicModel& dm, const JointVector& q_rad,
                        const JointVector& qd_rad_s);

// A_dot(q, qd) = dA/dt along qd (exact; equals C + C^T).
Matrix6 inertia_time_derivative(const DynamicModel& dm, const JointVector& q_rad,
                                const JointVector& qd_rad_s);

// Christoffel symbols of the first kind: gamma[k](i, j) = Gamma_ijk
// = 1/2 (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i), so that C_ij = sum_k Gamma_ijk qd_k.
std::array<Matrix6, kDof> christoffel_symbols(const DynamicModel& dm, const JointVector& q_rad);

// (1.79): B(q) [qd qd] + Ccent(q) [qd^2] = C(q, qd) qd, with
// [qd qd] = (qd1 qd2, qd1 qd3, ..., qd1 qd6, qd2 qd3, ..., qd5 qd6) (15 products) and
// [qd^2] = (qd1^2, ..., qd6^2). B_{i,(jk)} = 2 Gamma_ijk (j < k), Ccent_ij = Gamma_ijj.
inline constexpr int kVelocityPairs = kDof * (kDof - 1) / 2;
struct FactorisedCoriolis {
  Eigen::Matrix<double, kDof, kVelocityPairs> B;
  Matrix6 C_centrifugal;
};
FactorisedCoriolis factorised_coriolis(const DynamicModel& dm, const JointVector& q_rad);

// The [qd qd] and [qd^2] vectors of (1.79).
Eigen::Matrix<double, kVelocityPairs, 1> velocity_products(const JointVector& qd);
JointVector velocity_squares(const JointVector& qd);

}  // namespace puma
