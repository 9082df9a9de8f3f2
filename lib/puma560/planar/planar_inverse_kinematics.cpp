#include "puma560/planar/planar_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "puma560/model/angles.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"

namespace puma {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string vec_str(const Eigen::Vector3d& v) {
  return "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) +
         ")";
}

// The 2 pi alias of x nearest `target`.
double alias_nearest(double x, double target) noexcept {
  return x + kTwoPi * std::round((target - x) / kTwoPi);
}

// Among the aliases x + 2 pi k inside [lower, upper], the one nearest `target`; none if no
// alias fits.
std::optional<double> alias_within(double x, double lower, double upper, double target) noexcept {
  std::optional<double> best;
  const double k_lo = std::ceil((lower - x) / kTwoPi), k_hi = std::floor((upper - x) / kTwoPi);
  // k is integer-valued (exact in double; an integer type could overflow for huge x).
  for (double k = k_lo; k <= k_hi; k += 1) {  // NOLINT(clang-analyzer-security.FloatLoopCounter)
    const double cand = x + kTwoPi * k;
    if (!best || std::abs(cand - target) < std::abs(*best - target)) best = cand;
  }
  return best;
}

void set_residuals(const PlanarParameters& pp, const PlanarTask& X, PlanarIkSolution& s) {
  const PlanarTask fk = planar_forward_kinematics(pp, s.q_rad);
  s.position_error_m = std::hypot(fk[0] - X[0], fk[1] - X[1]);
  s.orientation_error_rad = angle_distance(fk[2], X[2]);
}

}  // namespace

PlanarIkResult planar_inverse_kinematics(const PlanarParameters& pp, const PlanarTask& X,
                                         const PlanarIkOptions& opt) {
  if (!X.allFinite())
    throw std::invalid_argument("planar IK: desired (x_E, z_E, phi) has a non-finite entry: " +
                                vec_str(X));
  if (opt.seed_rad && !opt.seed_rad->allFinite())
    throw std::invalid_argument("planar IK: seed has a non-finite joint angle: " +
                                vec_str(*opt.seed_rad));
  if (!(opt.singular_length_tolerance_m >= 0))
    throw std::invalid_argument("planar IK: singular_length_tolerance_m must be >= 0, got " +
                                std::to_string(opt.singular_length_tolerance_m));

  PlanarIkResult out;
  const double a2 = pp.a2_m, a3 = pp.a3_m, d4 = pp.d4_m, tol = opt.singular_length_tolerance_m;
  const double phi = X[2];
  // Wrist centre from the tool point: p_w = p_E - l6 (sin phi, cos phi).
  const double xw = X[0] - pp.tool_length_m * std::sin(phi);
  const double zw = X[1] - pp.tool_length_m * std::cos(phi);
  const double rw = std::hypot(xw, zw);
  const double rho = std::hypot(a3, d4);  // (D.6)
  const double r_outer = a2 + rho, r_inner = std::abs(a2 - rho);

  if (rw > r_outer + tol || rw < r_inner - tol) {
    out.status = PlanarIkStatus::unreachable;
    return out;
  }
  const bool elbow_singular = std::abs(rw - r_outer) <= tol || std::abs(rw - r_inner) <= tol;
  const bool shoulder_singular = rw <= tol;

  // (D.5)-(D.6): a3 c3 + d4 s3 = A, clamped to [-rho, rho] inside the singular band.
  const double A = std::clamp((rw * rw - (a2 * a2 + a3 * a3 + d4 * d4)) / (2 * a2), -rho, rho);
  const double root = elbow_singular ? 0.0 : std::sqrt(std::max(0.0, rho * rho - A * A));
  const double psi = std::atan2(a3, d4);

  const int n = elbow_singular ? 1 : 2;
  std::array<PlanarIkSolution, 2> raw{};
  for (int b = 0; b < n; ++b) {
    // b = 0: the - root (k2 < 0, elbow up); b = 1: the + root.
    const double k2_root = b == 0 ? -root : root;
    PlanarIkSolution& s = raw[b];
    const double theta3 = remainder_2pi(std::atan2(A, k2_root) - psi);  // (D.7)
    const double c3 = std::cos(theta3), s3 = std::sin(theta3);
    const double k1 = a2 + a3 * c3 + d4 * s3, k2 = d4 * c3 - a3 * s3;
    double theta2 = 0;
    if (shoulder_singular) {
      theta2 = opt.seed_rad ? (*opt.seed_rad)[0] : 0.0;
      s.flags |= kPlanarIkShoulderSingular;
    } else {
      theta2 = std::atan2(k2 * xw - k1 * zw, k1 * xw + k2 * zw);  // (D.8)
    }
    const double theta5 = remainder_2pi(phi - theta2 - theta3);  // (D.9)
    s.q_rad = {theta2, theta3, theta5};
    s.elbow = b == 0 ? PlanarElbow::up : PlanarElbow::down;
    if (elbow_singular) {
      s.flags |= kPlanarIkElbowSingular;
      s.elbow = k2 <= 0 ? PlanarElbow::up : PlanarElbow::down;
    }
  }

  for (int b = 0; b < n; ++b) {
    PlanarIkSolution s = raw[b];
    bool keep = true;
    for (int j = 0; j < 3; ++j) {
      const double x = s.q_rad[j];
      if (opt.apply_joint_limits) {
        const double target = opt.seed_rad ? (*opt.seed_rad)[j] : x;
        const auto fit = alias_within(x, pp.lower_limit_rad[j], pp.upper_limit_rad[j], target);
        if (!fit) {
          keep = false;
          break;
        }
        s.q_rad[j] = *fit;
      } else if (opt.seed_rad) {
        s.q_rad[j] = alias_nearest(x, (*opt.seed_rad)[j]);
      }
      if (s.q_rad[j] != x) s.flags |= kPlanarIkAliased;
    }
    if (!keep) {
      ++out.rejected_by_limits;
      continue;
    }
    if (opt.apply_joint_limits) s.flags |= kPlanarIkWithinLimits;
    set_residuals(pp, X, s);
    out.solutions[out.count++] = s;
  }

  if (opt.seed_rad && out.count == 2) {
    const PlanarJoints seed = *opt.seed_rad;
    if ((out.solutions[1].q_rad - seed).norm() < (out.solutions[0].q_rad - seed).norm())
      std::swap(out.solutions[0], out.solutions[1]);
  }
  if (out.count == 0)
    out.status = PlanarIkStatus::outside_joint_limits;
  else if (shoulder_singular)
    out.status = PlanarIkStatus::shoulder_singular;
  else if (elbow_singular)
    out.status = PlanarIkStatus::elbow_singular;
  else
    out.status = PlanarIkStatus::regular;
  return out;
}

std::string to_string(PlanarIkStatus s) {
  switch (s) {
    case PlanarIkStatus::regular: return "regular";
    case PlanarIkStatus::elbow_singular: return "elbow_singular";
    case PlanarIkStatus::shoulder_singular: return "shoulder_singular";
    case PlanarIkStatus::unreachable: return "unreachable";
    case PlanarIkStatus::outside_joint_limits: return "outside_joint_limits";
  }
  return "unknown";
}

std::string to_string(PlanarElbow e) { return e == PlanarElbow::up ? "up" : "down"; }

}  // namespace puma
