// The 3-D task of §3.4 (thesis (3.54)-(3.55)): a sphere of centre c and radius rho,
//  phase 1 (free approach, 0 <= t <= T1): from a start pose to the point of the sphere at
//    spherical coordinates (u0, v0), with the tool axis z_E along the inward normal; the
//    position moves on the straight segment and the orientation turns about one fixed axis
//    (R = R_start Exp(s theta k)), both with one bang-bang profile s(t) from 0 to 1, so the
//    tool arrives at rest (the thesis leaves this phase unspecified);
//  dwell (optional): at rest at the contact point;
//  phase 2 (contact): p = c + rho n(u, v), n = (sin u cos v, sin u sin v, cos u) ((3.54)
//    with the centre added), orientation (3.55) Euler Z-Y-Z (v, u + pi, v), so that
//    z_E = -n; u(t) and v(t) bang-bang profiles over the same interval.
// (3.55) is singular as an Euler representation at sin u = 0 (the poles of the sphere);
// the parameters must keep u inside [margin, pi - margin] (SPEC.md): the trajectory keeps
// away from the singularity rather than switching to a rotation-vector error.
#pragma once

#include <Eigen/Core>

#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/trajectory/bang_bang.hpp"
#include "puma560/trajectory/task_sample.hpp"

namespace puma {

// Scenario data of the 3-D task (defaults: reachable, inside the joint limits of the
// default model and away from singularities, checked by
// TrajectoryReachability.DefaultSphereTaskIsReachableInsideLimitsAndAwayFromSingularities;
// the placement of the reference scenarios, chosen by `normal_mobility --place-sphere` so that
// the Euclidean DNL law keeps a positive force-loop mobility along the whole contact path,
// proofs/hybrid_control.md section 7. The earlier placement, centre (0.45, 0.60, 0.20) m,
// rho 0.15 m, u 0.8-1.1 rad, v 4.0-4.8 rad, is scenarios/variants/*_old_placement.json).
struct SphereTaskParameters {
  double tool_length_m = 0.1;                                             // l6
  Eigen::Vector3d sphere_centre_0_m = Eigen::Vector3d(0.39, 0.64, 0.39);  // c
  double sphere_radius_m = 0.14;                                          // rho
  Eigen::Vector3d approach_start_0_m =
      Eigen::Vector3d(0.21174404464504445, 0.41386268835699486, 0.367408279884833);
  EulerZyz approach_start_orientation{1.140170876944551, 1.6731553999241162,
                                      0.9104737996895909};  // R_start, (1.14)
  double approach_duration_s = 2.0;                         // T1
  double approach_acceleration_time_s = 0.5;
  double contact_dwell_s = 0.0;             // Td
  double u_start_rad = 1.6580627893946132;  // (3.54): polar angle from z0, 95 deg
  double u_end_rad = 1.9580627893946132;    // u_start + 0.3
  double v_start_rad = 4.049163864626845;   // azimuth about z0, 232 deg
  double v_end_rad = 4.849163864626845;     // v_start + 0.8
  double path_duration_s = 6.0;             // T2
  double path_acceleration_time_s = 1.5;
  // u must stay in [margin, pi - margin]: |sin beta| >= sin(margin) for the Euler angles.
  double euler_margin_rad = 0.17453292519943295;  // 10 deg
};

// Throws std::invalid_argument naming the first bad field: non-finite values, radius,
// durations or margin not positive, l6 or dwell negative, acceleration times outside
// (0, duration / 2], u_start or u_end outside [margin, pi - margin], or the start point not
// strictly on the outer side of the tangent plane at the contact point
// ((p_start - p_contact) . n <= 0: the straight approach would enter the sphere before
// reaching it). The start orientation may be any rotation (only R_start is used).
void validate(const SphereTaskParameters& p);

struct SphereTrajectory {
  SphereTaskParameters params;
  BangBangProfile approach;  // s from 0 to 1
  BangBangProfile u, v;      // (u0 -> u_end), (v0 -> v_end)
  Eigen::Vector3d p_start_0_m, p_contact_0_m;
  Eigen::Matrix3d R_start_0, R_contact_0;
  double approach_angle_rad = 0;                                   // theta of R_start^T R_contact
  Eigen::Vector3d approach_axis_start = Eigen::Vector3d::UnitZ();  // k, in the start frame
  double contact_time_s = 0, path_start_s = 0, end_time_s = 0;
};

SphereTrajectory make_sphere_trajectory(const SphereTaskParameters& p);

// The outward unit normal n(u, v) of (3.54), and the orientation (3.55) as a rotation.
Eigen::Vector3d sphere_normal(double u_rad, double v_rad) noexcept;
Eigen::Matrix3d sphere_contact_rotation(double u_rad, double v_rad) noexcept;

// X, X_dot, X_ddot at t; at rest at the start before t = 0 and at the end after the path.
TaskSample sphere_task_sample(const SphereTrajectory& traj, double t_s) noexcept;

}  // namespace puma
