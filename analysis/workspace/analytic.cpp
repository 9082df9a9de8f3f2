#include "analytic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "puma560/model/angles.hpp"

namespace puma::workspace {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// Measure of the union of arcs [start_k, start_k + length) on the circle (k < count <= 2).
double union_of_arcs(const double* start, int count, double length) noexcept {
  if (count == 0) return 0;
  if (length >= kTwoPi) return kTwoPi;
  if (count == 1) return length;
  const double d = wrap_to_two_pi(start[1] - start[0]);
  const double overlap = std::max(0.0, length - d) + std::max(0.0, length - (kTwoPi - d));
  return std::min(kTwoPi, 2 * length - overlap);
}

double elbow_length(const KinematicParameters& p) noexcept { return std::hypot(p.a3_m, p.d4_m); }

// The elbow angles theta3 (up to two, mod 2 pi) that put the wrist at distance r from the
// shoulder point: r^2 = a2^2 + L^2 + 2 a2 L cos(theta3 - gamma), gamma = atan2(d4, a3).
int elbow_angles(const KinematicParameters& p, double r, double theta3[2]) noexcept {
  const double L = elbow_length(p);
  const double c = (r * r - p.a2_m * p.a2_m - L * L) / (2 * p.a2_m * L);
  if (c < -1 || c > 1) return 0;
  const double gamma = std::atan2(p.d4_m, p.a3_m), delta = std::acos(c);
  theta3[0] = gamma + delta;
  theta3[1] = gamma - delta;
  return delta == 0 ? 1 : 2;
}

// psi(theta3): polar angle of w = (a2, 0) + R(-theta3)(a3, d4); the wrist's polar angle is
// psi - theta2.
double elbow_polar_angle(const KinematicParameters& p, double theta3) noexcept {
  const double c3 = std::cos(theta3), s3 = std::sin(theta3);
  return std::atan2(-s3 * p.a3_m + c3 * p.d4_m, p.a2_m + c3 * p.a3_m + s3 * p.d4_m);
}

void require_intervals(int n, const char* what) {
  if (n < 1) throw std::invalid_argument(std::string(what) + " must be at least 1");
}

}  // namespace

Eigen::Vector2d arm_plane_wrist(const KinematicParameters& p, double theta2,
                                double theta3) noexcept {
  const double c2 = std::cos(theta2), s2 = std::sin(theta2);
  const double c23 = std::cos(theta2 + theta3), s23 = std::sin(theta2 + theta3);
  return {p.a2_m * c2 + p.a3_m * c23 + p.d4_m * s23, -p.a2_m * s2 - p.a3_m * s23 + p.d4_m * c23};
}

double Annulus::area_m2() const noexcept { return kPi * (outer_m * outer_m - inner_m * inner_m); }

Annulus planar_wrist_annulus(const KinematicParameters& p) noexcept {
  const double L = elbow_length(p);
  return {std::abs(p.a2_m - L), p.a2_m + L};
}

double free_arm_wrist_volume(const KinematicParameters& p) noexcept {
  const Annulus a = planar_wrist_annulus(p);
  return 4 * kPi / 3 * (std::pow(a.outer_m, 3) - std::pow(a.inner_m, 3));
}

double free_arm_wrist_horizontal_area(const KinematicParameters& p, double z) noexcept {
  const Annulus a = planar_wrist_annulus(p);
  if (std::abs(z) > a.outer_m) return 0;
  return kPi * (a.outer_m * a.outer_m - std::max(z * z, a.inner_m * a.inner_m));
}

bool has_alias_in(double x, double lower, double upper) noexcept {
  if (upper - lower >= kTwoPi) return true;
  return lower + wrap_to_two_pi(x - lower) <= upper;
}

bool arm_plane_reachable(const KinematicParameters& p, const JointBox& box, double x1,
                         double z) noexcept {
  double theta3[2];
  const int n = elbow_angles(p, std::hypot(x1, z), theta3);
  const double phi = std::atan2(z, x1);
  for (int k = 0; k < n; ++k) {
    if (!has_alias_in(theta3[k], box.lower[2], box.upper[2])) continue;
    if (has_alias_in(elbow_polar_angle(p, theta3[k]) - phi, box.lower[1], box.upper[1]))
      return true;
  }
  return false;
}

double arm_plane_area_reference(const KinematicParameters& p, const JointBox& box, int intervals) {
  require_intervals(intervals, "quadrature intervals");
  const Annulus a = planar_wrist_annulus(p);
  const double span2 = box.upper[1] - box.lower[1];
  const double h = (a.outer_m - a.inner_m) / intervals;
  double area = 0;
  for (int i = 0; i < intervals; ++i) {
    const double r = a.inner_m + (i + 0.5) * h;
    double theta3[2], start[2];
    const int n = elbow_angles(p, r, theta3);
    int arcs = 0;
    for (int k = 0; k < n; ++k)
      if (has_alias_in(theta3[k], box.lower[2], box.upper[2]))
        start[arcs++] =
            elbow_polar_angle(p, theta3[k]) - box.upper[1];  // psi - theta2, theta2 at its maximum
    area += r * union_of_arcs(start, arcs, span2);
  }
  return area * h;
}

double wrist_horizontal_area_reference(const KinematicParameters& p, const JointBox& box, double z,
                                       int intervals) {
  require_intervals(intervals, "quadrature intervals");
  const Annulus a = planar_wrist_annulus(p);
  const double o = p.shoulder_offset_m();
  const double span1 = box.upper[0] - box.lower[0];
  const double h = a.outer_m / intervals;
  double area = 0;
  for (int i = 0; i < intervals; ++i) {
    const double X = (i + 0.5) * h;
    double start[2];
    int arcs = 0;
    for (const double x1 : {X, -X})
      if (arm_plane_reachable(p, box, x1, z))
        start[arcs++] =
            box.lower[0] + std::atan2(o, x1);  // azimuth of (x1, o) turned by theta1_min
    area += X * union_of_arcs(start, arcs, span1);
  }
  return area * h;
}

double wrist_volume_reference(const KinematicParameters& p, const JointBox& box, int z_intervals,
                              int x_intervals, int threads) {
  require_intervals(z_intervals, "quadrature intervals");
  const double R = planar_wrist_annulus(p).outer_m;
  const double h = 2 * R / z_intervals;
  std::vector<double> slice(static_cast<std::size_t>(z_intervals));
  parallel_for(0, slice.size(), threads, [&](std::size_t i) {
    slice[i] = wrist_horizontal_area_reference(p, box, -R + (static_cast<double>(i) + 0.5) * h,
                                               x_intervals);
  });
  double volume = 0;
  for (const double s : slice) volume += s;  // in index order: independent of the threads
  return volume * h;
}

}  // namespace puma::workspace
