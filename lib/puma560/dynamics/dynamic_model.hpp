// The dynamic model of the PUMA 560 in the form the dynamics algorithms use: per-link
// standard inertial parameters about the link-frame origin (linear in the dynamics), the
// reflected rotor inertias, link-side friction, gravity and the switches of SPEC.md.
// Built once from the model data (AKB 1986 parameters); the controller's estimates are
// the same struct with perturbed parameters (model_error.hpp).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

// Standard inertial parameters of one link, in the axes of modified-DH frame i and about
// its origin O_i: mass m, first moment h = m r (r the COM), and the inertia tensor about
// O_i, I_O = I_C + m (|r|^2 1 - r r^T). These are the parameters the dynamics are linear
// in (regressor.hpp).
struct LinkInertialParameters {
  double mass_kg = 0;
  Eigen::Vector3d first_moment_kg_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_origin_kg_m2 = Eigen::Matrix3d::Zero();
};

// Link-side friction of one joint, (1.80): Coulomb (different for each sense of motion, as
// the source gives it), viscous, and a Stribeck term
//   tau_f = Fc(sgn) sgn(qd) + Fv qd + Fs exp(-(|qd| / vs)^delta) sgn(qd).
struct JointFriction {
  double coulomb_positive_N_m = 0;  // for qd > 0
  double coulomb_negative_N_m = 0;  // magnitude, for qd < 0
  double viscous_N_m_s_rad = 0;
  double stribeck_N_m = 0;
  double stribeck_velocity_rad_s = 0.01;
  double stribeck_exponent = 2;
};

// How sgn(qd) is evaluated: exactly (data analysis) or as tanh(qd / scale), continuous for
// numerical integration.
enum class FrictionSign { exact, smooth };

struct DynamicsOptions {
  bool include_rotor_inertia = true;  // add Jm G^2 to the diagonal of A (AKB, SPEC.md)
  bool include_friction = true;       // add tau_f (1.80) to the inverse dynamics
  FrictionSign friction_sign = FrictionSign::smooth;
  double smooth_sign_velocity_rad_s = 1e-3;  // tanh scale: 76 % of Coulomb at 1 mrad/s
};

struct DynamicModel {
  KinematicParameters kinematics;
  std::array<LinkInertialParameters, kDof> links{};
  JointVector rotor_inertia_kg_m2 = JointVector::Zero();  // Ia = Jm G^2, link side
  std::array<JointFriction, kDof> friction{};
  double gravity_m_s2 = 9.81;  // along -z0
  DynamicsOptions options;
};

// From the model data: AKB link parameters converted to standard parameters, Ia = Jm G^2,
// friction moved to the link side (viscous B G^2, Coulomb Tc |G|; SPEC.md).
// Throws ModelError (via kinematic_parameters) when the DH structure is not the PUMA's.
DynamicModel dynamic_model(const Model& model);

// The standard parameters from COM-based ones, and back.
LinkInertialParameters standard_parameters(const LinkInertia& link) noexcept;
LinkInertia com_parameters(const LinkInertialParameters& link) noexcept;

// Throws std::invalid_argument naming the link when a mass is negative or non-finite, or
// when the inertia about the COM is not positive semi-definite (physically impossible
// parameters, e.g. from a perturbation outside the physical set).
void validate_physical_consistency(const DynamicModel& dm);

}  // namespace puma
