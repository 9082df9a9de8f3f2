#include "puma560/control/external_hybrid_controller.hpp"

#include <cmath>
#include <stdexcept>

#include "puma560/control/force_loop.hpp"
#include "puma560/control/impedance_controller.hpp"

namespace puma {

ExternalHybridController::ExternalHybridController(DynamicModel estimate,
                                                   std::vector<int> free_joints,
                                                   std::shared_ptr<const TaskReference> reference,
                                                   DnlGains inner, ExternalForceLoopGains force)
    : ModelBasedController(std::move(estimate), std::move(free_joints), std::move(reference),
                           "external hybrid"),
      inner_(std::move(inner)),
      force_(force) {
  free_ = free_joints_of(reference_->space());
  if (!fits_space(free_joints_, reference_->space())) {
    throw std::invalid_argument("external hybrid: free joints do not fit the task space");
  }
  if (!std::isfinite(force_.C_p_m_N) || !std::isfinite(force_.C_i_m_N_s) || force_.C_p_m_N < 0 ||
      force_.C_i_m_N_s < 0 || !std::isfinite(force_.F_desired_N)) {
    throw std::invalid_argument("external hybrid: C_p, C_i must be finite and >= 0, F^d finite");
  }
}

JointVector ExternalHybridController::torque(const ControllerInput& in) const {
  ReferenceSample ref = reference_->sample(in.t_s);
  if (ref.mode == ControlMode::contact) {
    // Fig. 2.15: F^d - F -> dX along z_c, added to X^d.
    const double ef = force_.F_desired_N - in.measured_force_N;
    const double z = in.state.empty() ? 0.0 : in.state[0];
    const Eigen::Vector3d z_c = ref.R_c0.row(2).transpose();
    const bool integrating = in.in_contact;
    ref.desired.p_0E_m += (force_.C_p_m_N * ef + force_.C_i_m_N_s * z) * z_c;
    if (integrating) ref.desired.v_0E_m_s += force_.C_i_m_N_s * ef * z_c;
  }
  return decoupled_position_torque(estimate_, free_, reference_->space(), ref, inner_, in);
}

void ExternalHybridController::state_rate(const ControllerInput& in, std::span<double> rate) const {
  const ReferenceSample ref = reference_->sample(in.t_s);
  rate[0] = force_integral_rate_N(force_.F_desired_N, ref.mode == ControlMode::contact,
                                  in.in_contact, in.measured_force_N);
}

}  // namespace puma
