#include "puma560/kinematics/differential_inverse.hpp"

#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace puma {

Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& J, double relative_tolerance) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double cutoff = relative_tolerance * (s.size() ? s[0] : 0.0);
  Eigen::VectorXd s_inv = Eigen::VectorXd::Zero(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > cutoff) s_inv[i] = 1.0 / s[i];
  return svd.matrixV() * s_inv.asDiagonal() * svd.matrixU().transpose();
}

Eigen::MatrixXd pseudo_inverse_normal_equations(const Eigen::MatrixXd& J) {
  // Thesis (1.76).
  return (J.transpose() * J).ldlt().solve(J.transpose());
}

Eigen::MatrixXd damped_least_squares_inverse(const Eigen::MatrixXd& J, double lambda) {
  const Eigen::MatrixXd JJt =
      J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return J.transpose() * JJt.ldlt().solve(Eigen::MatrixXd::Identity(J.rows(), J.rows()));
}

SingularValueMeasures singular_value_measures(const Eigen::MatrixXd& J) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& s = svd.singularValues();
  SingularValueMeasures m;
  m.sigma_max = s[0];
  m.sigma_min = s[s.size() - 1];
  m.manipulability = s.prod();
  // sigma_min at the rounding level of sigma_max is a numerical zero: report +inf rather
  // than a meaningless 1e34.
  const double numerical_zero = 16 * std::numeric_limits<double>::epsilon() * m.sigma_max;
  m.condition_number = m.sigma_min > numerical_zero ? m.sigma_max / m.sigma_min
                                                    : std::numeric_limits<double>::infinity();
  return m;
}

}  // namespace puma
