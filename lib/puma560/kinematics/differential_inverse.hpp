// Inverse kinematic model (1.74)-(1.76): the pseudo-inverse, a damped least-squares
// inverse, and the measures of distance to singularity used in reports.
#pragma once

#include <Eigen/Core>

#include "puma560/kinematics/jacobian.hpp"

namespace puma {

// Moore-Penrose pseudo-inverse by SVD; singular values below
// `relative_tolerance * sigma_max` count as zero. For a J of full column rank this equals
// (1.76), (J^T J)^-1 J^T.
Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& J, double relative_tolerance = 1e-12);

// (1.76) as printed: (J^T J)^-1 J^T. Only for J of full column rank; prefer
// pseudo_inverse, which handles every rank.
Eigen::MatrixXd pseudo_inverse_normal_equations(const Eigen::MatrixXd& J);

// J^T (J J^T + lambda^2 I)^-1: bounded joint rates near singularities.
Eigen::MatrixXd damped_least_squares_inverse(const Eigen::MatrixXd& J, double damping_lambda);

struct SingularValueMeasures {
  double sigma_min = 0;
  double sigma_max = 0;
  double manipulability = 0;    // sqrt(det(J J^T)) = |det J| for a square J (Yoshikawa)
  double condition_number = 0;  // sigma_max / sigma_min; +inf when sigma_min is a numerical
                                // zero (below 16 eps sigma_max)
};
SingularValueMeasures singular_value_measures(const Eigen::MatrixXd& J);

}  // namespace puma
