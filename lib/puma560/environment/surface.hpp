// The contact surfaces of the thesis' tasks, in frame 0: an inclined plane (planar task,
// §3.3) and a sphere (3-D task, §3.4). Geometry only: the penetration of the tool point,
// its rate and acceleration along the surface normal, and the normal itself.
#pragma once

#include <variant>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace puma {

// A plane through `point_0_m` with unit normal `outward_normal_0` pointing out of the
// material, towards the robot's free space.
struct PlaneSurface {
  Eigen::Vector3d point_0_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d outward_normal_0 = Eigen::Vector3d::UnitZ();
};

// A solid sphere; the robot works outside it.
struct SphereSurface {
  Eigen::Vector3d centre_0_m = Eigen::Vector3d::Zero();
  double radius_m = 0.1;
};

using Surface = std::variant<PlaneSurface, SphereSurface>;

// Throws std::invalid_argument: a non-finite entry, a normal that is not of unit length
// (within 1e-9), a radius not strictly positive.
void validate(const Surface& surface);

// Penetration of the tool point E into the material and its derivatives:
// delta > 0 inside, delta = -(signed distance to the surface); n the outward normal at the
// closest surface point. delta_dot = -n . v and delta_ddot = -n . a - curvature term
// (|v_t|^2 / (rho) for a sphere of radius rho, v_t the tangential velocity).
struct Penetration {
  double delta_m = 0;
  double delta_dot_m_s = 0;
  double delta_ddot_m_s2 = 0;
  Eigen::Vector3d outward_normal_0 = Eigen::Vector3d::UnitZ();
  // delta_ddot = -n . a + curvature_term: the part not proportional to the acceleration a.
  double curvature_term_m_s2 = 0;
};

Penetration penetration(const Surface& surface, const Eigen::Vector3d& p_0E_m,
                        const Eigen::Vector3d& v_0E_m_s, const Eigen::Vector3d& a_0E_m_s2);

}  // namespace puma
