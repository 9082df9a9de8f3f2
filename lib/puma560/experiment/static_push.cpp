#include "puma560/experiment/static_push.hpp"

#include <cmath>
#include <stdexcept>

#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma {

Eigen::Vector3d planar_plane_normal(double b0) noexcept {
  return {-std::sin(b0), 0.0, std::cos(b0)};
}

StaticPush make_static_push(const DynamicModel& truth, ControlSpace space, const JointVector& q_rad,
                            const Eigen::Vector3d& outward_normal_0,
                            const StaticPushOptions& options) {
  StaticPush p;
  const Eigen::Vector3d n = outward_normal_0.normalized();
  p.outward_normal_0 = n;
  p.plant.robot = truth;
  if (space == ControlSpace::planar) {
    if (q_rad[0] != 0 || q_rad[3] != 0 || q_rad[5] != 0 || std::abs(n.y()) > 1e-12) {
      throw std::invalid_argument(
          "static push: a planar push needs q1 = q4 = q6 = 0 and a normal in x0-z0");
    }
    p.plant.free_joints = kPlanarFreeJoints;
    const Eigen::Vector3d t(n.z(), 0.0, -n.x());  // (cos b0, 0, sin b0)
    p.R_c0.row(0) = t.transpose();
    p.R_c0.row(1) = -Eigen::Vector3d::UnitY().transpose();
    p.R_c0.row(2) = -n.transpose();
  } else {
    p.plant.free_joints = kAllJoints;
    const Eigen::Vector3d z = -n;
    const Eigen::Vector3d seed =
        std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d x = (seed - seed.dot(z) * z).normalized();
    p.R_c0.row(0) = x.transpose();
    p.R_c0.row(1) = z.cross(x).transpose();
    p.R_c0.row(2) = z.transpose();
  }
  p.X_0E_desired = forward_kinematics(truth.kinematics, q_rad);
  EnvironmentParameters env;
  env.contact = ContactLaw::bilateral;
  env.mass_kg = options.mass_kg;
  env.damping_N_s_m = options.damping_N_s_m;
  env.stiffness.initial_N_m = options.stiffness_N_m;
  // The tool point is inside by `penetration_m`: the surface passes at p + delta outward_normal_0.
  env.surface = PlaneSurface{p.X_0E_desired.translation() + options.penetration_m * n, n};
  p.plant.environment = env;
  p.reference =
      std::make_shared<ContactHoldReference>(space, p.X_0E_desired, p.R_c0, options.contact_from_s);
  p.initial.q_rad = q_rad;
  p.initial.qd_rad_s.setZero();
  return p;
}

}  // namespace puma
