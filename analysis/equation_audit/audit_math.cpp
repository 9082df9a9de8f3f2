#include "audit_math.hpp"

namespace puma::equation_audit {

Eigen::VectorXd join(std::initializer_list<Eigen::VectorXd> parts) {
  Eigen::Index n = 0;
  for (const auto& p : parts) n += p.size();
  Eigen::VectorXd v(n);
  Eigen::Index k = 0;
  for (const auto& p : parts) {
    v.segment(k, p.size()) = p;
    k += p.size();
  }
  return v;
}

Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

Eigen::VectorXd fd1(const std::function<Eigen::VectorXd(double)>& f, double h) {
  return (f(h) - f(-h)) / (2 * h);
}

Eigen::VectorXd fd2(const std::function<Eigen::VectorXd(double)>& f, double h) {
  return (f(h) - 2 * f(0) + f(-h)) / (h * h);
}

Eigen::VectorXd fd1_angles(const std::function<Eigen::VectorXd(double)>& f, double h) {
  Eigen::VectorXd d = f(h) - f(-h);
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = wrap(d(i));
  return d / (2 * h);
}

Eigen::VectorXd fd2_angles(const std::function<Eigen::VectorXd(double)>& f, double h) {
  const Eigen::VectorXd a = f(-h), b = f(0), c = f(h);
  Eigen::VectorXd d(b.size());
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = wrap(c(i) - b(i)) - wrap(b(i) - a(i));
  return d / (h * h);
}

Eigen::Vector3d angular_velocity_fd(const std::function<Eigen::Matrix3d(double)>& R, double h) {
  const Eigen::Matrix3d W = (R(h) - R(-h)) / (2 * h) * R(0).transpose();
  const Eigen::Matrix3d A = 0.5 * (W - W.transpose());
  return {A(2, 1), A(0, 2), A(1, 0)};
}

Eigen::Vector3d euler_zyz_printed(const Eigen::Matrix3d& R) {
  const double beta = std::atan2(std::sqrt(R(2, 0) * R(2, 0) + R(2, 1) * R(2, 1)), R(2, 2));
  const double sb = std::sin(beta);
  return {std::atan2(R(1, 2) / sb, R(0, 2) / sb), beta, std::atan2(R(2, 1) / sb, -R(2, 0) / sb)};
}

Eigen::Matrix3d euler_rate_matrix_printed(double a, double b) {
  Eigen::Matrix3d E;
  E << 0, -std::sin(a), std::cos(a) * std::sin(b),  //
      0, std::cos(a), std::sin(a) * std::sin(b),    //
      1, 0, std::cos(b);
  return E;
}

Trig trig(const JointVector& q) {
  Trig t;
  for (int i = 1; i <= 6; ++i) {
    t.c[i] = std::cos(q(i - 1));
    t.s[i] = std::sin(q(i - 1));
  }
  t.c23 = std::cos(q(1) + q(2));
  t.s23 = std::sin(q(1) + q(2));
  return t;
}

}  // namespace puma::equation_audit
