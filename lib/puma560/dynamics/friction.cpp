#include "puma560/dynamics/friction.hpp"

#include <cmath>

namespace puma {

double joint_friction_torque(const JointFriction& f, double qd_rad_s, FrictionSign sign,
                             double smooth_sign_velocity_rad_s) noexcept {
  const double qd = qd_rad_s, scale = smooth_sign_velocity_rad_s;
  const double s =
      sign == FrictionSign::exact ? (qd > 0 ? 1.0 : (qd < 0 ? -1.0 : 0.0)) : std::tanh(qd / scale);
  // The Coulomb level depends on the sense of motion (the source's Tc+ and Tc-); blend the
  // two through the same sign function so the smooth form stays continuous.
  const double coulomb =
      0.5 * (1 + s) * f.coulomb_positive_N_m + 0.5 * (1 - s) * f.coulomb_negative_N_m;
  // Skipped when off (the data file's default): exp(-pow(...)) underflows through glibc's
  // slow path at ordinary speeds and would dominate the cost of friction.
  double stribeck = 0;
  if (f.stribeck_N_m != 0) {
    const double x = std::abs(qd) / f.stribeck_velocity_rad_s;
    stribeck = f.stribeck_N_m *
               std::exp(-(f.stribeck_exponent == 2 ? x * x : std::pow(x, f.stribeck_exponent)));
  }
  // Thesis (1.80): Fs sgn(qd) + Fv qd + Fe exp(-|qd|^B) sgn(qd), the exponent written with a
  // velocity scale so that it is dimensionless.
  return coulomb * s + f.viscous_N_m_s_rad * qd + stribeck * s;
}

JointVector friction_torque(const DynamicModel& dm, const JointVector& qd) noexcept {
  JointVector tau = JointVector::Zero();
  if (!dm.options.include_friction) return tau;
  for (int i = 0; i < kDof; ++i)
    tau[i] = joint_friction_torque(dm.friction[i], qd[i], dm.options.friction_sign,
                                   dm.options.smooth_sign_velocity_rad_s);
  return tau;
}

}  // namespace puma
