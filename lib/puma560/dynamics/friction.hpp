// Joint friction (1.80)-(1.81), link side, with the sign evaluated exactly or smoothly.
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"

namespace puma {

// tau_f(qd) of (1.80) for one joint.
double joint_friction_torque(const JointFriction& f, double qd_rad_s, FrictionSign sign,
                             double smooth_sign_velocity_rad_s) noexcept;

// tau_f for all joints with the model's options (zero when friction is switched off).
JointVector friction_torque(const DynamicModel& dm, const JointVector& qd_rad_s) noexcept;

}  // namespace puma
