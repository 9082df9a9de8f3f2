// Small helpers of the audit entries: independent rotations, finite differences, the
// printed Euler-rate matrix, flattening of matrices into the compared vectors.
#pragma once

#include <cmath>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "puma560/model/angles.hpp"
#include "puma560/model/model.hpp"

namespace puma::equation_audit {

constexpr double kPi = 3.14159265358979323846;

inline Eigen::Matrix3d rot_z(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
inline Eigen::Matrix3d rot_y(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
inline Eigen::Matrix3d rot_x(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}
// Into [-pi, pi] (the entries' short name for puma::remainder_2pi, puma560/model/angles.hpp).
inline double wrap(double a) { return remainder_2pi(a); }

template <class M>
Eigen::VectorXd flat(const Eigen::MatrixBase<M>& m) {
  Eigen::VectorXd v(m.size());
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) v(j * m.rows() + i) = m(i, j);
  return v;
}
Eigen::VectorXd join(std::initializer_list<Eigen::VectorXd> parts);
Eigen::VectorXd scalar(double v);

// Central differences of f at t = 0: first derivative (step h) and second derivative.
Eigen::VectorXd fd1(const std::function<Eigen::VectorXd(double)>& f, double h = 1e-5);
Eigen::VectorXd fd2(const std::function<Eigen::VectorXd(double)>& f, double h = 1e-4);
// d/dt of an angle vector, differences wrapped into (-pi, pi].
Eigen::VectorXd fd1_angles(const std::function<Eigen::VectorXd(double)>& f, double h = 1e-5);
// Second derivative of an angle vector, differences wrapped.
Eigen::VectorXd fd2_angles(const std::function<Eigen::VectorXd(double)>& f, double h = 1e-4);
// Angular velocity (frame of the left factor) of R(t) at t = 0: vee(R_dot R^T).
Eigen::Vector3d angular_velocity_fd(const std::function<Eigen::Matrix3d(double)>& R,
                                    double h = 1e-5);

// Z-Y-Z Euler angles (canonical, beta in (0, pi)) computed with (1.15) as printed (verified
// by the audit entry (1.15)); used by later entries so they do not depend on lib/.
Eigen::Vector3d euler_zyz_printed(const Eigen::Matrix3d& R);
// E_zyz of (1.63) as printed: omega = E (alpha, beta, gamma)_dot.
Eigen::Matrix3d euler_rate_matrix_printed(double alpha, double beta);
// R_zyz of (1.14) from independent axis rotations.
inline Eigen::Matrix3d rotation_zyz(double a, double b, double g) {
  return rot_z(a) * rot_y(b) * rot_z(g);
}

// Cosines and sines of the six joints (index 1..6) and of theta2 + theta3, as in the thesis.
struct Trig {
  double c[7]{}, s[7]{};
  double c23 = 1, s23 = 0;
};
Trig trig(const JointVector& q);

}  // namespace puma::equation_audit
