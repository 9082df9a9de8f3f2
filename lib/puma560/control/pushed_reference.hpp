// A task reference moved into the surface in contact mode: the way the structures without
// an explicit force loop (active stiffness (2.8)-(2.13), impedance (2.14)-(2.16), the
// joint-space position laws of §2.3.1) obtain a contact force F^d. With a programmed normal
// stiffness K_n in series with the environment k_e, a nominal pose moved d_0 into the
// surface gives, at rest, F = K_n k_e d_0 / (K_n + k_e), hence
//   d_0 = F^d (1 / K_n + 1 / k_e)      (K_n = infinity for a position controller)
// (the force is "controlled" only through the nominal k_e: a stiffness change moves it).
// The push is ramped in over `ramp_s` from the first contact-mode instant t_c with the
// quintic s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (zero rate and acceleration at both ends):
//   plane:  p = p^d + d_0 s(t) z_c                 (R_c0 constant)
//   sphere: p = c + k(t) (p^d - c), k = 1 - d_0 s(t) / R (p^d on the sphere of radius R
//           about c, so the point moves d_0 s along the inward normal), with
//           v = k_dot (p^d - c) + k v^d,  a = k_dd (p^d - c) + 2 k_dot v^d + k a^d.
// Orientation, mode and compliance frame are the base reference's.
#pragma once

#include <memory>
#include <optional>

#include "puma560/control/task_reference.hpp"

namespace puma {

struct SphereCentre {
  Eigen::Vector3d centre_0_m = Eigen::Vector3d::Zero();
  double radius_m = 1;
};

class PushedTaskReference final : public TaskReference {
 public:
  // `sphere`: absent for a plane (the push along the constant z_c). Throws
  // std::invalid_argument for no base, a negative depth, a non-positive ramp or radius.
  PushedTaskReference(std::shared_ptr<const TaskReference> base, double contact_time_s,
                      double depth_m, double ramp_s,
                      std::optional<SphereCentre> sphere = std::nullopt);
  ControlSpace space() const noexcept override { return base_->space(); }
  ReferenceSample sample(double t_s) const override;
  double depth_m() const noexcept { return depth_m_; }

 private:
  std::shared_ptr<const TaskReference> base_;
  double contact_time_s_, depth_m_, ramp_s_;
  std::optional<SphereCentre> sphere_;
};

// d_0 of the header: F^d (1 / K_n + 1 / k_e); K_n <= 0 or infinite means a position controller.
double push_depth_m(double F_desired_N, double K_normal_N_m, double k_e_N_m) noexcept;

}  // namespace puma
