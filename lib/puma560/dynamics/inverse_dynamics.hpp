// Inverse dynamics by recursive Newton-Euler: Gamma = A(q) qdd + H(q, qd) + J^T F_e,
// (1.79)-(1.83), in the modified-DH link frames, with gravity along -z0, the reflected rotor
// inertia Ia qdd and friction (each per the model's options), and an optional wrench at
// the tool.
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/model/types.hpp"

namespace puma {

// The wrench the tool exerts on the environment, at the origin of frame E, in frame 0:
// (fx, fy, fz [N], mx, my, mz [N m]). It enters (1.82) as + J_0E^T F_e.
using ToolWrench = Vector6;

// Gamma [N m]. Throws std::invalid_argument when an input has a non-finite entry.
JointVector inverse_dynamics(const DynamicModel& dm, const JointVector& q_rad,
                             const JointVector& qd_rad_s, const JointVector& qdd_rad_s2);
JointVector inverse_dynamics(const DynamicModel& dm, const JointVector& q_rad,
                             const JointVector& qd_rad_s, const JointVector& qdd_rad_s2,
                             const ToolWrench& F_e_0E);

// g(q) of (1.79): the torques that hold the arm still against gravity.
JointVector gravity_torque(const DynamicModel& dm, const JointVector& q_rad);

// C(q, qd) qd = B(q)[qd qd] + C(q)[qd^2] of (1.79): Coriolis and centrifugal torques
// (no gravity, no friction).
JointVector coriolis_centrifugal_torque(const DynamicModel& dm, const JointVector& q_rad,
                                        const JointVector& qd_rad_s);

// Throws std::invalid_argument naming `what` when v has a non-finite entry.
void require_finite(const JointVector& v, const char* what);

}  // namespace puma
