// The dynamics are linear in the inertial parameters: Gamma = Y(q, qd, qdd) chi, with chi
// the 66 base-frame-free standard parameters (11 per link, link frame i, about O_i):
//   chi_i = (m, hx, hy, hz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, Ia)
// h = m r the first moment, I the inertia about O_i, Ia = Jm G^2 the reflected rotor
// inertia of joint i. Friction is not part of chi; Y chi is the inverse dynamics with
// friction off (rotor inertia included, whatever the model's option says, since Ia is a
// parameter).
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"

namespace puma {

inline constexpr int kParametersPerLink = 11;
inline constexpr int kParameterCount = kDof * kParametersPerLink;
using ParameterVector = Eigen::Matrix<double, kParameterCount, 1>;
using Regressor = Eigen::Matrix<double, kDof, kParameterCount>;

// Y(q, qd, qdd), by the outward Newton-Euler recursion and the inward projection of each
// parameter's unit wrench. Throws std::invalid_argument on non-finite input.
Regressor regressor(const DynamicModel& dm, const JointVector& q_rad, const JointVector& qd_rad_s,
                    const JointVector& qdd_rad_s2);

// chi of a model, and a model with its chi replaced (kinematics, friction, gravity and
// options kept).
ParameterVector parameter_vector(const DynamicModel& dm);
DynamicModel with_parameters(const DynamicModel& dm, const ParameterVector& chi);

// "link 3 Iyy"-style name of parameter k, for reports.
std::string parameter_name(int k);

}  // namespace puma
