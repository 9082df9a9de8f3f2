#include "singular_curves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "puma560/kinematics/singularities.hpp"
#include "puma560/model/angles.hpp"

namespace puma::singularity_map {

namespace {

constexpr double kPi = std::numbers::pi;

JointVector arm_state(double theta2, double theta3) noexcept {
  JointVector q = JointVector::Zero();
  q[1] = theta2;
  q[2] = theta3;
  return q;
}

struct ArmPlane {
  double P, E;
};
ArmPlane arm_plane(const KinematicParameters& p, double theta3) noexcept {
  const double c3 = std::cos(theta3), s3 = std::sin(theta3);
  return {p.a2_m + p.a3_m * c3 + p.d4_m * s3, p.d4_m * c3 - p.a3_m * s3};
}

// Halves [t0, t1] until its chord bound is within tol; appends the right ends.
void subdivide(const KinematicParameters& p, double t0, double t1, double tol,
               std::vector<double>& ends, double& worst_bound, int depth = 0) {
  const double h = t1 - t0;
  const double bound = h * h / 8 * shoulder_phase_curvature_bound(p, t0, t1);
  if (bound <= tol || depth > 60) {
    ends.push_back(t1);
    worst_bound = std::max(worst_bound, bound);
    return;
  }
  const double mid = 0.5 * (t0 + t1);
  subdivide(p, t0, mid, tol, ends, worst_bound, depth + 1);
  subdivide(p, mid, t1, tol, ends, worst_bound, depth + 1);
}

// Splits a polyline that spans the box in theta3 into its pieces inside
// [theta2_min, theta2_max]; crossing points get the bound exactly.
std::vector<std::vector<Eigen::Vector2d>> clip_theta2(const std::vector<Eigen::Vector2d>& line,
                                                      double lo, double hi) {
  std::vector<std::vector<Eigen::Vector2d>> pieces;
  std::vector<Eigen::Vector2d> cur;
  auto inside = [&](const Eigen::Vector2d& x) { return x.x() >= lo && x.x() <= hi; };
  auto crossing = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double bound) {
    const double t = (bound - a.x()) / (b.x() - a.x());
    return Eigen::Vector2d(bound, a.y() + t * (b.y() - a.y()));
  };
  auto flush = [&]() {
    if (cur.size() >= 2 && (cur.front() - cur.back()).norm() > 0) pieces.push_back(cur);
    cur.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d& b = line[i];
    if (i == 0) {
      if (inside(b)) cur.push_back(b);
      continue;
    }
    const Eigen::Vector2d& a = line[i - 1];
    const bool ia = inside(a), ib = inside(b);
    if (ia && ib) {
      cur.push_back(b);
    } else if (ia && !ib) {
      cur.push_back(crossing(a, b, b.x() < lo ? lo : hi));
      flush();
    } else if (!ia && ib) {
      cur.push_back(crossing(a, b, a.x() < lo ? lo : hi));
      cur.push_back(b);
    } else if ((a.x() < lo && b.x() > hi) || (a.x() > hi && b.x() < lo)) {
      // Crosses the whole box in one segment (only with a very coarse subdivision).
      cur.push_back(crossing(a, b, a.x() < lo ? lo : hi));
      cur.push_back(crossing(a, b, a.x() < lo ? hi : lo));
      flush();
    }
  }
  flush();
  return pieces;
}

}  // namespace

JointBox joint_box(const KinematicParameters& p) noexcept {
  return {p.lower_limit_rad[1], p.upper_limit_rad[1], p.lower_limit_rad[2], p.upper_limit_rad[2]};
}

double elbow_factor(const KinematicParameters& p, double theta3) noexcept {
  return singular_factors(p, arm_state(0, theta3)).elbow_m;
}

double shoulder_factor(const KinematicParameters& p, double theta2, double theta3) noexcept {
  return singular_factors(p, arm_state(theta2, theta3)).shoulder_m;
}

double shoulder_phase(const KinematicParameters& p, double theta3) noexcept {
  const ArmPlane a = arm_plane(p, theta3);
  return std::atan2(a.E, a.P);
}

double shoulder_phase_second_derivative(const KinematicParameters& p, double theta3) noexcept {
  const ArmPlane a = arm_plane(p, theta3);
  const double R2 = a.P * a.P + a.E * a.E;
  const double r2 = p.a3_m * p.a3_m + p.d4_m * p.d4_m;
  return p.a2_m * a.E * (r2 - p.a2_m * p.a2_m) / (R2 * R2);
}

double shoulder_phase_curvature_bound(const KinematicParameters& p, double t0, double t1) noexcept {
  // R^2 = a2^2 + r^2 + 2 a2 r cos(theta3 - beta): its minimum on [t0, t1] is at an end
  // unless the interval contains beta + pi (mod 2 pi), where cos = -1.
  const double r = std::hypot(p.a3_m, p.d4_m);
  const double beta = std::atan2(p.d4_m, p.a3_m);
  const double sign = p.a2_m >= 0 ? 1.0 : -1.0;  // 2 a2 r cos is smallest where a2 cos is
  auto R2 = [&](double t) { return p.a2_m * p.a2_m + r * r + 2 * p.a2_m * r * std::cos(t - beta); };
  double min_R2 = std::min(R2(t0), R2(t1));
  const double worst = sign > 0 ? beta + kPi : beta;  // argmin of a2 cos(t - beta)
  const double k = std::ceil((t0 - worst) / (2 * kPi));
  if (worst + 2 * kPi * k <= t1) min_R2 = std::pow(std::abs(p.a2_m) - r, 2);
  // Rounding of R2 near its minimum is far below it for the PUMA (min R = 1.8 mm).
  return std::abs(p.a2_m) * std::abs(r * r - p.a2_m * p.a2_m) * r / (min_R2 * min_R2);
}

const char* to_string(CurveKind k) noexcept {
  return k == CurveKind::shoulder ? "shoulder" : "elbow";
}

SingularCurves singular_curves(const KinematicParameters& p, const JointBox& box,
                               double tolerance_rad, int min_intervals) {
  if (!(tolerance_rad > 0)) throw std::invalid_argument("the curve tolerance must be positive");
  if (min_intervals < 1) throw std::invalid_argument("min_intervals must be at least 1");
  SingularCurves out;
  out.tolerance_rad = tolerance_rad;

  // ---- shoulder branches: theta2 = phi(theta3) + pi/2 + k pi ----
  std::vector<double> t = {box.theta3_min};
  const double span = box.theta3_max - box.theta3_min;
  for (int i = 0; i < min_intervals; ++i) {
    const double t0 = box.theta3_min + span * i / min_intervals;
    const double t1 =
        i + 1 == min_intervals ? box.theta3_max : box.theta3_min + span * (i + 1) / min_intervals;
    subdivide(p, t0, t1, tolerance_rad, t, out.deviation_bound_rad);
  }
  // phi, unwrapped along theta3 (continuous: R > 0 everywhere).
  std::vector<double> phi(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    phi[i] = shoulder_phase(p, t[i]);
    if (i > 0) phi[i] = phi[i - 1] + remainder_2pi(phi[i] - phi[i - 1]);
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    double mid = shoulder_phase(p, 0.5 * (t[i - 1] + t[i]));
    mid = phi[i - 1] + remainder_2pi(mid - phi[i - 1]);
    out.measured_deviation_rad =
        std::max(out.measured_deviation_rad, std::abs(mid - 0.5 * (phi[i - 1] + phi[i])));
  }
  const auto [phi_min, phi_max] = std::minmax_element(phi.begin(), phi.end());
  const int k_lo = static_cast<int>(std::ceil((box.theta2_min - *phi_max - kPi / 2) / kPi));
  const int k_hi = static_cast<int>(std::floor((box.theta2_max - *phi_min - kPi / 2) / kPi));
  for (int k = k_lo; k <= k_hi; ++k) {
    std::vector<Eigen::Vector2d> line(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) line[i] = {phi[i] + kPi / 2 + k * kPi, t[i]};
    for (auto& pts : clip_theta2(line, box.theta2_min, box.theta2_max)) {
      out.area_error_bound_rad2 +=
          out.deviation_bound_rad * std::abs(pts.back().y() - pts.front().y());
      out.segments += static_cast<int>(pts.size()) - 1;
      out.pieces.push_back({CurveKind::shoulder, k, std::move(pts)});
    }
  }

  // ---- elbow branches: theta3 = beta + k pi, lines across the box ----
  const double beta = std::atan2(p.d4_m, p.a3_m);
  for (int k = static_cast<int>(std::ceil((box.theta3_min - beta) / kPi));
       beta + k * kPi < box.theta3_max; ++k) {
    const double theta3 = beta + k * kPi;
    if (theta3 <= box.theta3_min) continue;
    out.pieces.push_back(
        {CurveKind::elbow,
         k,
         {Eigen::Vector2d(box.theta2_min, theta3), Eigen::Vector2d(box.theta2_max, theta3)}});
    out.segments += 1;
  }
  return out;
}

}  // namespace puma::singularity_map
