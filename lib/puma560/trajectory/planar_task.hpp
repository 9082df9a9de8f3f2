// The planar task of §3.3 (thesis (3.1)-(3.16)), made geometrically consistent
// (proofs/trajectories.md): in the arm plane y0 = d2 + d3,
//  phase 1 (free motion, 0 <= t <= T1): the tool point runs clockwise (decreasing polar
//    angle alpha) along the semicircle of centre O'' and radius rho standing on the
//    diameter AB, from B (alpha = beta0 + pi) to A (alpha = beta0), alpha(t) a bang-bang
//    profile, while the tool axis turns from along AB to the inward normal of the plane;
//  dwell (optional, T1 <= t <= T1 + Td): at rest at A, in contact;
//  phase 2 (sliding): along the inclined plane that contains AB, from A (r = rho) towards
//    B (r = r_end) with r(t) a bang-bang profile, the tool axis along the inward normal.
// The plane through AB has direction (cos beta0, sin beta0) in (x0, z0) and outward normal
// n = (-sin beta0, cos beta0); the semicircle lies on its outer side. The tool orientation
// is phi = theta2 + theta3 + theta5 (lib/puma560/planar): the thesis' beta is the polar angle of
// the tool axis z_E, phi = pi/2 - beta.
#pragma once

#include <string>

#include "puma560/planar/planar_parameters.hpp"
#include "puma560/trajectory/bang_bang.hpp"
#include "puma560/trajectory/task_sample.hpp"

namespace puma {

// Scenario data of the planar task (defaults: reachable, inside the joint limits of the
// default model and away from singularities, checked by
// TrajectoryReachability.DefaultPlanarTaskIsReachableInsideLimitsAndAwayFromSingularities).
struct PlanarTaskParameters {
  double tool_length_m = 0.1;                   // l6
  double centre_x_m = 0.70;                     // O''_x (3.1)
  double centre_z_m = 0.15;                     // O''_z (3.1)
  double radius_m = 0.10;                       // rho (3.1)
  double plane_angle_rad = 0.3490658503988659;  // beta0: inclination of the plane (20 deg)
  double free_duration_s = 3.0;                 // T1 = t_f1 (3.6)
  double free_acceleration_time_s = 0.75;       // t1 (3.6)
  double contact_dwell_s = 0.0;                 // Td: rest at A before sliding (0 in the thesis)
  double sliding_duration_s = 7.0;              // t_f2 - t_f1 (3.13)
  double sliding_acceleration_time_s = 1.5;     // t2 (3.13)
  double sliding_end_r_m = -0.10;               // r_f (3.13), -rho in the thesis
};

// Throws std::invalid_argument naming the first bad field: non-finite values, radius or
// durations not positive, l6 or the dwell negative, an acceleration time outside
// (0, duration / 2].
void validate(const PlanarTaskParameters& p);

struct PlanarTrajectory {
  PlanarTaskParameters params;
  double plane_y_m = 0;        // d2 + d3
  BangBangProfile alpha;       // (3.3)-(3.6), from beta0 + pi down to beta0
  BangBangProfile r;           // (3.10)-(3.13), from rho to r_end
  double contact_time_s = 0;   // T1: arrival at A, at rest
  double sliding_start_s = 0;  // T1 + Td
  double end_time_s = 0;       // T1 + Td + T2
};

// Validates the parameters and builds the profiles. `arm_plane_y_m` is d2 + d3 of the model
// (PlanarParameters::plane_y_m). Throws std::invalid_argument (see validate).
PlanarTrajectory make_planar_trajectory(const PlanarTaskParameters& p, double arm_plane_y_m);

struct PlanarTaskSample {
  TaskSample cartesian;  // 3-D X, X_dot, X_ddot in frame 0 (R_0E = RotY(phi), w = phi_dot y0)
  PlanarTask X = PlanarTask::Zero();  // (x_E, z_E, phi)
  PlanarTask Xd = PlanarTask::Zero();
  PlanarTask Xdd = PlanarTask::Zero();
};

// (3.7)-(3.9) then (3.14)-(3.16), corrected. Before t = 0 at rest at B, after the end at rest
// at the end of the slide.
PlanarTaskSample planar_task_sample(const PlanarTrajectory& traj, double t_s) noexcept;

// The environment of phase 2: the inclined plane through AB.
struct ContactPlane {
  Eigen::Vector3d point_0_m;  // A, where contact begins
  Eigen::Vector3d normal_0;   // outward unit normal (towards free space): (-sin b0, 0, cos b0)
  Eigen::Vector3d tangent_0;  // unit direction of increasing r: (cos b0, 0, sin b0)
};
ContactPlane planar_contact_plane(const PlanarTrajectory& traj) noexcept;

}  // namespace puma
