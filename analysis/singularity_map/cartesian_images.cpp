#include "cartesian_images.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma::singularity_map {

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d wrist_at(const KinematicParameters& p, double t1, double t2, double t3) {
  JointVector q = JointVector::Zero();
  q[0] = t1;
  q[1] = t2;
  q[2] = t3;
  return wrist_centre(p, q);
}

// A parametric grid surface: rows of `columns` vertices, two triangles per quad.
void add_grid(Mesh& m, const std::vector<Eigen::Vector3d>& v, int rows, int columns) {
  const int base = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), v.begin(), v.end());
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j + 1 < columns; ++j) {
      const int a = base + i * columns + j, b = a + 1, c = a + columns, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
}

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = i + 1 == n ? hi : lo + (hi - lo) * i / (n - 1);
  return x;
}

// Evenly spaced (by index) subset of a polyline's points, keeping both ends.
std::vector<Eigen::Vector2d> thin(const std::vector<Eigen::Vector2d>& pts, int n) {
  if (static_cast<int>(pts.size()) <= n) return pts;
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    out.push_back(
        pts[static_cast<std::size_t>(std::llround(double(i) * (pts.size() - 1) / (n - 1)))]);
  return out;
}

void finish(SingularSurface& s) {
  s.z_min_m = s.z_max_m = s.mesh.vertices.empty() ? 0 : s.mesh.vertices[0].z();
  for (const Eigen::Vector3d& v : s.mesh.vertices) {
    const double d = s.shape == "cylinder" ? std::hypot(v.x(), v.y()) : v.norm();
    s.max_deviation_m = std::max(s.max_deviation_m, std::abs(d - s.radius_m));
    s.z_min_m = std::min(s.z_min_m, v.z());
    s.z_max_m = std::max(s.z_max_m, v.z());
  }
}

}  // namespace

std::string to_off(const Mesh& m, const std::vector<std::string>& comments) {
  std::string s = "OFF\n";
  for (const std::string& c : comments) s += "# " + c + "\n";
  s += fmt::format("{} {} 0\n", m.vertices.size(), m.triangles.size());
  for (const Eigen::Vector3d& v : m.vertices) {
    s += fmt::format("{:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
  }
  for (const auto& t : m.triangles) {
    s += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  }
  return s;
}

std::vector<SingularSurface> cartesian_images(const KinematicParameters& p,
                                              const SingularCurves& curves, int theta1_steps,
                                              int curve_points) {
  if (theta1_steps < 2 || curve_points < 2)
    throw std::invalid_argument("mesh resolution must be at least 2");
  const double d23 = p.shoulder_offset_m();
  const std::vector<double> t1_lim =
      linspace(p.lower_limit_rad[0], p.upper_limit_rad[0], theta1_steps);
  std::vector<SingularSurface> out;

  SingularSurface cyl;
  cyl.name = "shoulder_cylinder";
  cyl.shape = "cylinder";
  cyl.radius_m = std::abs(d23);
  for (const CurvePiece& piece : curves.pieces) {
    if (piece.kind != CurveKind::shoulder) continue;
    const std::vector<Eigen::Vector2d> pts = thin(piece.points, curve_points);
    std::vector<Eigen::Vector3d> v;
    for (double t1 : t1_lim)
      for (const Eigen::Vector2d& x : pts) v.push_back(wrist_at(p, t1, x.x(), x.y()));
    add_grid(cyl.mesh, v, theta1_steps, static_cast<int>(pts.size()));
    std::vector<Eigen::Vector2d> sec;
    for (const Eigen::Vector2d& x : pts) {
      const Eigen::Vector3d w = wrist_at(p, 0, x.x(), x.y());
      sec.emplace_back(std::hypot(w.x(), w.y()), w.z());
    }
    cyl.section.push_back(sec);
  }
  finish(cyl);
  out.push_back(cyl);

  // Both elbow-singular values of theta3 on the circle: beta (stretched for the PUMA) and
  // beta - pi.
  const double beta = std::atan2(p.d4_m, p.a3_m);
  for (double t3 : {beta, beta - kPi}) {
    const double P = p.a2_m + p.a3_m * std::cos(t3) + p.d4_m * std::sin(t3);
    SingularSurface sph;
    sph.name = P > 0 ? "elbow_sphere_stretched" : "elbow_sphere_folded";
    sph.shape = "sphere";
    sph.radius_m = std::hypot(P, d23);
    // The alias of t3 inside the theta3 limits, if any.
    double t3_in = t3;
    sph.within_limits = false;
    for (int k = -2; k <= 2; ++k) {
      const double c = t3 + 2 * kPi * k;
      if (c > p.lower_limit_rad[2] && c < p.upper_limit_rad[2]) {
        t3_in = c;
        sph.within_limits = true;
      }
    }
    const std::vector<double> t1 = sph.within_limits ? t1_lim : linspace(-kPi, kPi, theta1_steps);
    const std::vector<double> t2 =
        sph.within_limits ? linspace(p.lower_limit_rad[1], p.upper_limit_rad[1], curve_points)
                          : linspace(-kPi, kPi, curve_points);
    std::vector<Eigen::Vector3d> v;
    for (double a : t1)
      for (double b : t2) v.push_back(wrist_at(p, a, b, t3_in));
    add_grid(sph.mesh, v, theta1_steps, curve_points);
    std::vector<Eigen::Vector2d> sec;
    for (double b : t2) {
      const Eigen::Vector3d w = wrist_at(p, 0, b, t3_in);
      sec.emplace_back(std::hypot(w.x(), w.y()), w.z());
    }
    sph.section.push_back(sec);
    finish(sph);
    out.push_back(sph);
  }
  return out;
}

}  // namespace puma::singularity_map
