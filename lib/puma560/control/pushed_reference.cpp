#include "puma560/control/pushed_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace puma {

PushedTaskReference::PushedTaskReference(std::shared_ptr<const TaskReference> base,
                                         double contact_time_s, double depth_m, double ramp_s,
                                         std::optional<SphereCentre> sphere)
    : base_(std::move(base)),
      contact_time_s_(contact_time_s),
      depth_m_(depth_m),
      ramp_s_(ramp_s),
      sphere_(std::move(sphere)) {
  if (!base_) throw std::invalid_argument("PushedTaskReference: no base reference");
  if (!(depth_m_ >= 0) || !std::isfinite(depth_m_))
    throw std::invalid_argument("PushedTaskReference: depth must be >= 0");
  if (!(ramp_s_ > 0)) throw std::invalid_argument("PushedTaskReference: ramp must be > 0");
  if (sphere_ && !(sphere_->radius_m > 0))
    throw std::invalid_argument("PushedTaskReference: sphere radius must be > 0");
}

ReferenceSample PushedTaskReference::sample(double t_s) const {
  ReferenceSample s = base_->sample(t_s);
  const double tau = (t_s - contact_time_s_) / ramp_s_;
  if (tau <= 0 || depth_m_ == 0) return s;
  double h = 1, hd = 0, hdd = 0;  // s(tau) and its time derivatives
  if (tau < 1) {
    const double t2 = tau * tau, t3 = t2 * tau;
    h = t3 * (10 - 15 * tau + 6 * t2);
    hd = 30 * t2 * (1 - 2 * tau + t2) / ramp_s_;
    hdd = 60 * tau * (1 - 3 * tau + 2 * t2) / (ramp_s_ * ramp_s_);
  }
  TaskSample& d = s.desired;
  if (!sphere_) {
    const Eigen::Vector3d z_c = s.R_c0.row(2).transpose();
    d.p_0E_m += depth_m_ * h * z_c;
    d.v_0E_m_s += depth_m_ * hd * z_c;
    d.a_0E_m_s2 += depth_m_ * hdd * z_c;
  } else {
    const double k = 1 - depth_m_ * h / sphere_->radius_m;
    const double kd = -depth_m_ * hd / sphere_->radius_m, kdd = -depth_m_ * hdd / sphere_->radius_m;
    const Eigen::Vector3d r = d.p_0E_m - sphere_->centre_0_m;
    d.a_0E_m_s2 = kdd * r + 2 * kd * d.v_0E_m_s + k * d.a_0E_m_s2;
    d.v_0E_m_s = kd * r + k * d.v_0E_m_s;
    d.p_0E_m = sphere_->centre_0_m + k * r;
  }
  return s;
}

double push_depth_m(double F_desired_N, double K_normal_N_m, double k_e_N_m) noexcept {
  const double robot = (K_normal_N_m > 0 && std::isfinite(K_normal_N_m)) ? 1.0 / K_normal_N_m : 0.0;
  return F_desired_N * (robot + 1.0 / k_e_N_m);
}

}  // namespace puma
