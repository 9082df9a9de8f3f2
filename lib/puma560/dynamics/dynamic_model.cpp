#include "puma560/dynamics/dynamic_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace puma {

namespace {
Eigen::Matrix3d parallel_axis(double m, const Eigen::Vector3d& r) {
  return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}
}  // namespace

LinkInertialParameters standard_parameters(const LinkInertia& link) noexcept {
  LinkInertialParameters s;
  s.mass_kg = link.mass_kg;
  s.first_moment_kg_m = link.mass_kg * link.com_m;
  s.inertia_origin_kg_m2 = link.inertia_com_kg_m2 + parallel_axis(link.mass_kg, link.com_m);
  return s;
}

LinkInertia com_parameters(const LinkInertialParameters& link) noexcept {
  LinkInertia com;
  com.mass_kg = link.mass_kg;
  com.com_m = link.mass_kg > 0 ? Eigen::Vector3d(link.first_moment_kg_m / link.mass_kg)
                               : Eigen::Vector3d::Zero();
  com.inertia_com_kg_m2 = link.inertia_origin_kg_m2 - parallel_axis(link.mass_kg, com.com_m);
  return com;
}

DynamicModel dynamic_model(const Model& model) {
  DynamicModel dm;
  dm.kinematics = kinematic_parameters(model);
  dm.gravity_m_s2 = model.gravity_m_s2;
  for (int i = 0; i < kDof; ++i) {
    const Joint& j = model.joints[i];
    dm.links[i] = standard_parameters(j.link);
    const double G = j.motor.gear_ratio;
    dm.rotor_inertia_kg_m2[i] = j.motor.inertia_kg_m2 * G * G;
    JointFriction& f = dm.friction[i];
    f.viscous_N_m_s_rad = j.motor.viscous_friction_N_m_s_rad * G * G;
    f.coulomb_positive_N_m = j.motor.coulomb_friction_positive_N_m * std::abs(G);
    f.coulomb_negative_N_m = j.motor.coulomb_friction_negative_N_m * std::abs(G);
    f.stribeck_N_m = j.friction_stribeck_N_m;
    f.stribeck_velocity_rad_s = j.friction_stribeck_velocity_rad_s;
  }
  return dm;
}

void validate_physical_consistency(const DynamicModel& dm) {
  for (int i = 0; i < kDof; ++i) {
    const LinkInertialParameters& s = dm.links[i];
    const std::string link = "link " + std::to_string(i + 1);
    if (!std::isfinite(s.mass_kg) || s.mass_kg < 0)
      throw std::invalid_argument(link + ": mass must be finite and >= 0, got " +
                                  std::to_string(s.mass_kg));
    if (!s.first_moment_kg_m.allFinite() || !s.inertia_origin_kg_m2.allFinite())
      throw std::invalid_argument(link + ": non-finite inertial parameter");
    if (s.mass_kg == 0 && s.first_moment_kg_m.norm() > 0)
      throw std::invalid_argument(link + ": first moment without mass");
    const LinkInertia c = com_parameters(s);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c.inertia_com_kg_m2);
    // The COM inertia is I_O minus the parallel-axis part m|r|^2: round-off scales with
    // the larger of the two, not with the (possibly tiny) result.
    const double scale =
        std::max(1.0, s.inertia_origin_kg_m2.trace() + s.mass_kg * c.com_m.squaredNorm());
    if (eig.eigenvalues().minCoeff() < -1e-12 * scale)
      throw std::invalid_argument(link + ": inertia about the COM is not positive semi-definite");
    if (!(dm.rotor_inertia_kg_m2[i] >= 0))
      throw std::invalid_argument("joint " + std::to_string(i + 1) +
                                  ": rotor inertia must be >= 0");
  }
}

}  // namespace puma
