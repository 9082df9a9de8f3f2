// Full gain matrices for the chapter-2 structures. Each structure's law is printed with
// diagonal gains (one per joint, or per compliance coordinate: (2.8), (2.14), (2.21), (2.25));
// the structures also take symmetric gain matrices, the inertia-shaped gains K = A omega^2,
// D = 2 zeta omega A of the comparison's tuning rule (analysis/control_comparison/tuning.hpp),
// with which the loop linearised at the tuning pose has the same characteristic polynomial
// as the thesis' nonlinear-decoupling loop (proofs/chapter2_structures.md §6).
#pragma once

#include <string>

#include <Eigen/Core>

namespace puma {

// Throws std::invalid_argument "<who>: <name> ..." unless K is n x n, finite, symmetric (to
// 1e-9 of its largest entry) and positive definite (`strictly`) or positive semi-definite.
void validate_gain_matrix(const Eigen::MatrixXd& K, Eigen::Index n, bool strictly,
                          const std::string& who, const std::string& name);

// diag(v) as a dense matrix (the printed diagonal gains in the matrix form).
inline Eigen::MatrixXd diagonal_gain(const Eigen::VectorXd& v) { return v.asDiagonal(); }

}  // namespace puma
