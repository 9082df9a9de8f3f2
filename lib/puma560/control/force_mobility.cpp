#include "puma560/control/force_mobility.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

ForceMobility force_mobility(const Eigen::MatrixXd& A, const Eigen::MatrixXd& J_c, int normal_row,
                             double min_B_conditioning) {
  const Eigen::Index n = J_c.cols();
  if (n < 1 || J_c.rows() != n || A.rows() != n || A.cols() != n) {
    throw std::invalid_argument("force mobility: need J_c square and A of its column count (J_c " +
                                std::to_string(J_c.rows()) + " x " + std::to_string(n) + ", A " +
                                std::to_string(A.rows()) + " x " + std::to_string(A.cols()) + ")");
  }
  if (normal_row < 0 || normal_row >= n) {
    throw std::invalid_argument("force mobility: normal row " + std::to_string(normal_row) +
                                " is not a row of J_c");
  }
  if (!A.allFinite() || !J_c.allFinite()) {
    throw std::invalid_argument("force mobility: non-finite A or J_c");
  }
  // A symmetric positive definite: the LLT of its symmetric part succeeds, and it is symmetric.
  if ((A - A.transpose()).cwiseAbs().maxCoeff() > 1e-12 * A.cwiseAbs().maxCoeff()) {
    throw std::domain_error("force mobility: the inertia matrix is not symmetric");
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success) {
    throw std::domain_error("force mobility: the inertia matrix is not positive definite");
  }
  ForceMobility m;
  const Eigen::RowVectorXd J_n = J_c.row(normal_row);
  // B = S J_c: the position-controlled rows.
  Eigen::MatrixXd B(n - 1, n);
  for (Eigen::Index i = 0, r = 0; i < n; ++i)
    if (i != normal_row) B.row(r++) = J_c.row(i);
  if (n == 1) {
    m.null_vector = Eigen::VectorXd::Ones(1);  // no position row: ker B is everything
    m.B_conditioning = 1;
  } else {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    m.B_conditioning = s(0) > 0 ? s(s.size() - 1) / s(0) : 0;
    if (!(m.B_conditioning > min_B_conditioning)) {
      throw std::domain_error("force mobility: S J_c is rank-deficient (sigma_min / sigma_max = " +
                              std::to_string(m.B_conditioning) + "): ker B is not a line");
    }
    m.null_vector = svd.matrixV().col(n - 1);
  }
  const Eigen::VectorXd& N = m.null_vector;
  const Eigen::VectorXd Ainv_JnT = llt.solve(J_n.transpose());
  m.J_n_N = J_n.dot(N);
  m.euclidean_per_kg = m.J_n_N * N.dot(Ainv_JnT);  // proofs section 7
  m.inertia_weighted_per_kg = m.J_n_N * m.J_n_N / N.dot(A * N);
  m.unconstrained_per_kg = J_n.dot(Ainv_JnT);
  return m;
}

ForceMobility force_mobility(const DynamicModel& dm, const std::vector<int>& free_joints,
                             const JointVector& q_rad, const TaskCoordinates& c,
                             double min_B_conditioning) {
  if (static_cast<int>(free_joints.size()) != c.n || c.J.cols() != c.n || c.P.cols() != c.m) {
    throw std::invalid_argument("force mobility: the task coordinates have " +
                                std::to_string(c.J.cols()) + " columns for " +
                                std::to_string(free_joints.size()) + " free joints");
  }
  for (int j : free_joints)
    if (j < 0 || j >= kDof)
      throw std::invalid_argument("force mobility: free joint index out of range");
  const Matrix6 A6 = joint_space_inertia(dm, q_rad);
  const Eigen::MatrixXd A = A6(free_joints, free_joints);
  const Eigen::MatrixXd J_c = c.P * c.J;
  return force_mobility(A, J_c, c.normal_row, min_B_conditioning);
}

}  // namespace puma
