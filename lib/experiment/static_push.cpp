#include "experiment/static_push.hpp"

#include <cmath>
#include <stdexcept>

#include "kinematics/forward_kinematics.hpp"

namespace puma {

Eigen::Vector3d planar_plane_normal(double b0) noexcept {
  return {-std::sin(b0), 0.0, std::cos(b0)};
}

StaticPush make_static_push(const DynamicModel& truth, ControlSpace space, const JointVector& q,
                            const Eigen::Vector3d& n_out, const StaticPushOptions& o) {
  StaticPush p;
  const Eigen::Vector3d n = n_out.normalized();
  p.outward_normal_0 = n;
  p.plant.robot = truth;
  if (space == ControlSpace::planar) {
    if (q[0] != 0 || q[3] != 0 || q[5] != 0 || std::abs(n.y()) > 1e-12) {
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
  p.X_0E_desired = forward_kinematics(truth.kinematics, q);
  EnvironmentParameters env;
  env.contact = ContactLaw::bilateral;
  env.mass_kg = o.mass_kg;
  env.damping_N_s_m = o.damping_N_s_m;
  env.stiffness.initial_N_m = o.stiffness_N_m;
  // The tool point is inside by `penetration_m`: the surface passes at p + delta n_out.
  env.surface = PlaneSurface{p.X_0E_desired.translation() + o.penetration_m * n, n};
  p.plant.environment = env;
  p.reference =
      std::make_shared<ContactHoldReference>(space, p.X_0E_desired, p.R_c0, o.contact_from_s);
  p.initial.q_rad = q;
  p.initial.qd_rad_s.setZero();
  return p;
}

}  // namespace puma
