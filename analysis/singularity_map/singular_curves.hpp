// The arm's singular loci in the (theta2, theta3) plane, inside the joint-limit box, as
// polylines with a proven bound on their distance from the true curves.
//
// With P(theta3) = a2 + a3 c3 + d4 s3 and E(theta3) = d4 c3 - a3 s3 (the wrist centre in
// the arm plane, in the axes of frame 2 at theta2 = 0):
//   elbow factor     E(theta3)                     = 0 <=> theta3 = atan2(d4, a3) + k pi
//   shoulder factor  d4 s23 + a2 c2 + a3 c23 = c2 P + s2 E
//                                                  = 0 <=> theta2 = phi(theta3) + pi/2 + k pi
// with phi = atan2(E, P) (continuous: R^2 = P^2 + E^2 >= (a2 - sqrt(a3^2 + d4^2))^2 > 0).
// So every shoulder branch is a graph over theta3, and the elbow branches are lines of
// constant theta3. Derivatives (P' = E, E' = a2 - P):
//   phi'  = a2 P / R^2 - 1,   phi'' = a2 E (r^2 - a2^2) / R^4,   r^2 = a3^2 + d4^2,
// and R^2 = a2^2 + r^2 + 2 a2 r cos(theta3 - beta), beta = atan2(d4, a3). A chord over
// [t0, t1] of a graph theta2 = g(theta3) is within (t1 - t0)^2 / 8 max|g''| of the curve in
// theta2; |phi''| <= a2 |r^2 - a2^2| r / min(R^2)^2 on the interval bounds that exactly.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma::singularity_map {

// The (theta2, theta3) joint-limit rectangle (rad), from the model's limits.
struct JointBox {
  double theta2_min = 0, theta2_max = 0, theta3_min = 0, theta3_max = 0;
  double area() const noexcept { return (theta2_max - theta2_min) * (theta3_max - theta3_min); }
  bool contains(const Eigen::Vector2d& x) const noexcept {
    return x.x() >= theta2_min && x.x() <= theta2_max && x.y() >= theta3_min && x.y() <= theta3_max;
  }
};
JointBox joint_box(const KinematicParameters& p) noexcept;

// The two arm factors of det J (the third, s5, does not involve theta2, theta3).
double elbow_factor(const KinematicParameters& p, double theta3) noexcept;                    // m
double shoulder_factor(const KinematicParameters& p, double theta2, double theta3) noexcept;  // m

// phi(theta3) = atan2(E, P) in (-pi, pi], and its second derivative (closed form above).
double shoulder_phase(const KinematicParameters& p, double theta3) noexcept;
double shoulder_phase_second_derivative(const KinematicParameters& p, double theta3) noexcept;
// max |phi''| over [t0, t1], from the bound above (exact in R^2's minimum).
double shoulder_phase_curvature_bound(const KinematicParameters& p, double t0, double t1) noexcept;

enum class CurveKind { shoulder, elbow };
const char* to_string(CurveKind k) noexcept;

// One connected piece of a singular curve inside the box: points (theta2, theta3) in rad,
// consecutive points joined by segments; endpoints on the box boundary have the bounding
// coordinate exactly.
struct CurvePiece {
  CurveKind kind = CurveKind::shoulder;
  int branch = 0;  // k of the formulas above
  std::vector<Eigen::Vector2d> points;
};

struct SingularCurves {
  std::vector<CurvePiece> pieces;
  double tolerance_rad = 0;           // requested deviation bound
  double deviation_bound_rad = 0;     // proven max distance (in theta2) polyline - curve
  double measured_deviation_rad = 0;  // largest deviation met at the segments' midpoints
  // Bound on how much any face area can change from the true one: the sum over shoulder
  // pieces of deviation_bound times the piece's theta3 extent (rad^2).
  double area_error_bound_rad2 = 0;
  int segments = 0;  // segments of all pieces
};

// Traces every branch that meets the box. The shoulder branches share one subdivision of
// [theta3_min, theta3_max], refined (halving) until each interval's chord bound is within
// `tolerance_rad`, starting from `min_intervals` equal intervals.
// Throws std::invalid_argument when tolerance_rad <= 0 or min_intervals < 1.
SingularCurves singular_curves(const KinematicParameters& p, const JointBox& box,
                               double tolerance_rad, int min_intervals = 64);

}  // namespace puma::singularity_map
