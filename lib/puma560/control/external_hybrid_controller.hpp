// External (outer-loop) hybrid force/position control, Fig. 2.15 (§2.2.3.2.2, De Schutter &
// Van Brussel): the force loop does not add torques; it computes a position increment dX
// from F^d - F that is added to the desired pose X^d, and the result is sent to a position
// controller (here the nonlinear-decoupling loop (3.19)-(3.20) with S = I on every
// direction, impedance_controller.hpp). Along the force-controlled direction z_c, in contact
// mode, a PI force law:
//   dX_n = C_p (F^d - F) + C_i int (F^d - F) dt,   X_ref = X^d + dX_n z_c
// (C_p [m/N], C_i [m/(N s)]); the reference rate carries C_i (F^d - F). Defining property:
// on a spring environment a stationary integrator needs F = F^d, whatever the stiffness.
// The integral runs only in contact mode while the sensor reports contact.
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct ExternalForceLoopGains {
  double C_p_m_N = 0;       // proportional compliance
  double C_i_m_N_s = 2e-4;  // integral compliance
  double F_desired_N = 10;
};

class ExternalHybridController final : public ModelBasedController<TaskReference> {
 public:
  ExternalHybridController(DynamicModel estimate, std::vector<int> free_joints,
                           std::shared_ptr<const TaskReference> reference, DnlGains inner,
                           ExternalForceLoopGains force);
  int state_size() const override { return 1; }  // int (F^d - F) dt [N s]
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

 private:
  DnlGains inner_;
  ExternalForceLoopGains force_;
};

}  // namespace puma
