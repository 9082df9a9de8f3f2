// Analytic and semi-analytic references for the wrist-centre workspace, to compare the
// sampled alpha shapes with.
//
// Geometry (wrist_centre, (1.26)): in frame 1 the wrist centre is
//   x1 = a2 c2 + a3 c23 + d4 s23,   y1 = d2 + d3 (the shoulder offset o),   z = -a2 s2 - a3 s23 +
//   d4 c23,
// i.e. a planar two-link arm in the arm plane y1 = o: p = R(-theta2) [(a2, 0) + R(-theta3) (a3,
// d4)] with R(phi) the rotation by phi in the (x1, z) plane. Its links are a2 and L = sqrt(a3^2 +
// d4^2), so with theta2 and theta3 free the planar wrist centre fills the annulus about the
// shoulder point with radii |a2 - L| and a2 + L. Joint 1 turns the arm plane about z0; a point (x1,
// o, z) of it sweeps the circle of radius sqrt(x1^2 + o^2).
#pragma once

#include <Eigen/Core>

#include "puma560/kinematics/kinematic_parameters.hpp"
#include "sampling.hpp"

namespace puma::workspace {

// The wrist centre in the arm plane, (x1, z) (m), shoulder point at the origin.
Eigen::Vector2d arm_plane_wrist(const KinematicParameters& p, double theta2_rad,
                                double theta3_rad) noexcept;

struct Annulus {
  double inner_m = 0;               // |a2 - sqrt(a3^2 + d4^2)|
  double outer_m = 0;               // a2 + sqrt(a3^2 + d4^2)
  double area_m2() const noexcept;  // pi (R^2 - r^2)
};
Annulus planar_wrist_annulus(const KinematicParameters& p) noexcept;

// Volume of the wrist-centre workspace with joints 1-3 free: 4 pi / 3 (R^3 - r^3) with r, R
// the annulus radii, whatever the shoulder offset o: the horizontal slice at height z is the
// ring swept by the points (x1, z) of the annulus, of area pi |{x1^2}| = pi (R^2 - max(z^2, r^2))
// (rho^2 = x1^2 + o^2, so the offset only shifts rho^2), integrated over |z| <= R.
double free_arm_wrist_volume(const KinematicParameters& p) noexcept;

// Area of the horizontal slice at height z of that free-arm workspace:
// pi (R^2 - max(z^2, r^2)) for |z| <= R, else 0.
double free_arm_wrist_horizontal_area(const KinematicParameters& p, double z_m) noexcept;

// Whether some theta2, theta3 of the box (any 2 pi alias) put the planar wrist centre at
// (x1, z): the closed-form planar inverse kinematics. Joints other than 2 and 3 are ignored.
bool arm_plane_reachable(const KinematicParameters& p, const JointBox& box, double x1_m,
                         double z_m) noexcept;

// Whether some alias x + 2 pi k lies in [lower, upper].
bool has_alias_in(double x_rad, double lower_rad, double upper_rad) noexcept;

// Area of the planar wrist-centre section (joints 2, 3 of the box) by quadrature in polar
// coordinates about the shoulder point: A = int r m(r) dr over [|a2 - L|, a2 + L], where m(r),
// the angle of the circle of radius r that is reached, is exact (a union of at most two arcs
// of length theta2_max - theta2_min, one per elbow solution inside the theta3 range).
// Midpoint rule with `intervals` intervals: exact for joints free, O(1/intervals) otherwise.
double arm_plane_area_reference(const KinematicParameters& p, const JointBox& box, int intervals);

// Area of the horizontal slice at height z of the wrist-centre workspace of the box
// (joints 1-3): int X M(X) dX over X = |x1| in [0, a2 + L], with M(X) the exact angle about
// z0 swept by the arm-plane points x1 = +X, -X that are reachable (arcs of length
// theta1_max - theta1_min starting at atan2(o, x1)). Midpoint rule, `intervals` in X.
double wrist_horizontal_area_reference(const KinematicParameters& p, const JointBox& box,
                                       double z_m, int intervals);

// Volume of the wrist-centre workspace of the box: the horizontal areas integrated over z
// (midpoint rule, z_intervals slices of x_intervals each), on `threads` threads
// (the result does not depend on it).
double wrist_volume_reference(const KinematicParameters& p, const JointBox& box, int z_intervals,
                              int x_intervals, int threads);

}  // namespace puma::workspace
