#include "puma560/trajectory/task_sample.hpp"

#include <cmath>

#include <Eigen/LU>

namespace puma {

Pose TaskSample::X_0E() const {
  Pose X = Pose::Identity();
  X.linear() = R_0E;
  X.translation() = p_0E_m;
  return X;
}

Vector6 TaskSample::twist_0E() const {
  Vector6 V;
  V << v_0E_m_s, w_0E_rad_s;
  return V;
}

Vector6 TaskSample::twist_rate_0E() const {
  Vector6 A;
  A << a_0E_m_s2, wd_0E_rad_s2;
  return A;
}

void fill_euler_zyz(TaskSample& s, double min_sin_beta) noexcept {
  const EulerZyzResult r = euler_zyz_from_rotation(s.R_0E);
  const double sb = std::sin(r.angles.beta_rad);
  s.euler = r.angles;
  s.euler_defined = r.euler_case == EulerCase::regular && sb > min_sin_beta;
  if (!s.euler_defined) {
    s.euler_rate_rad_s.setZero();
    s.euler_acceleration_rad_s2.setZero();
    return;
  }
  // (1.63) inverted: e_dot = E_zyz^-1 w, then e_ddot = E_zyz^-1 (w_dot - E_zyz_dot e_dot).
  const Eigen::Matrix3d E = euler_zyz_rate_matrix(s.euler);
  const auto lu = E.partialPivLu();
  s.euler_rate_rad_s = lu.solve(s.w_0E_rad_s);
  const Eigen::Matrix3d Ed =
      euler_zyz_rate_matrix_derivative(s.euler, s.euler_rate_rad_s[0], s.euler_rate_rad_s[1]);
  s.euler_acceleration_rad_s2 = lu.solve(s.wd_0E_rad_s2 - Ed * s.euler_rate_rad_s);
}

}  // namespace puma
