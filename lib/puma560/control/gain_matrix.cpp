#include "puma560/control/gain_matrix.hpp"

#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace puma {

void validate_gain_matrix(const Eigen::MatrixXd& K, Eigen::Index n, bool strictly,
                          const std::string& who, const std::string& name) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(who + ": " + name + " " + why);
  };
  if (K.rows() != n || K.cols() != n) {
    fail("must be " + std::to_string(n) + " x " + std::to_string(n) + ", got " +
         std::to_string(K.rows()) + " x " + std::to_string(K.cols()));
  }
  if (!K.allFinite()) fail("must be finite");
  if (n == 0) return;
  const double scale = K.cwiseAbs().maxCoeff();
  if ((K - K.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) fail("must be symmetric");
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K, Eigen::EigenvaluesOnly).eigenvalues();
  if (strictly ? !(lambda.minCoeff() > 0) : lambda.minCoeff() < -1e-12 * scale) {
    fail(strictly ? "must be positive definite" : "must be positive semi-definite");
  }
}

}  // namespace puma
