// The fixed-size Eigen types of six-vectors and 6x6 matrices the library's interfaces share
// (twists and wrenches, geometric Jacobians, the joint-space inertia): one spelling for all.
#pragma once

#include <Eigen/Core>

namespace puma {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

}  // namespace puma
