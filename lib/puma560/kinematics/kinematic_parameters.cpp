#include "puma560/kinematics/kinematic_parameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace puma {

namespace {
constexpr double kHalfPi = std::numbers::pi / 2;
// The twists, and which offsets are structurally zero, in Table 1.1.
constexpr std::array<double, kDof> kPumaTwist_rad = {0, -kHalfPi, 0, kHalfPi, -kHalfPi, kHalfPi};
constexpr double kStructureTolerance = 1e-12;
// The shortest upper arm a2 and forearm sqrt(a3^2 + d4^2) the closed forms accept: the elbow
// equation (1.34) divides by 2 a2 and (1.36) by sqrt(a3^2 + d4^2); an arm of 1e-300 m loaded
// and made every pose "unreachable". The PUMA 560's are 0.43 m and 0.43 m.
constexpr double kMinArmLength_m = 1e-3;

void require_structure(const Model& model, bool ok, int row, const std::string& what) {
  if (!ok)
    throw ModelError(model.origin + ": key 'joints[" + std::to_string(row) + "].dh': " + what +
                     " (the closed-form kinematics assume the PUMA 560 structure of Table 1.1)");
}
}  // namespace

KinematicParameters kinematic_parameters(const Model& model) {
  KinematicParameters p;
  for (int i = 0; i < kDof; ++i) {
    const DhRow& row = model.joints[i].dh;
    require_structure(model, std::abs(row.alpha_prev_rad - kPumaTwist_rad[i]) < kStructureTolerance,
                      i,
                      "alpha_prev must be " +
                          std::to_string(kPumaTwist_rad[i] * 180 / std::numbers::pi) + " deg");
    // cos/sin of exact multiples of 90 degrees, rounded to exact 0, +-1.
    p.cos_alpha_prev[i] = std::round(std::cos(kPumaTwist_rad[i]));
    p.sin_alpha_prev[i] = std::round(std::sin(kPumaTwist_rad[i]));
    p.a_prev_m[i] = row.a_prev_m;
    p.d_m[i] = row.d_m;
  }
  for (int i : {0, 1, 4, 5}) require_structure(model, p.a_prev_m[i] == 0, i, "a_prev must be 0");
  for (int i : {0, 4, 5}) require_structure(model, p.d_m[i] == 0, i, "d must be 0");
  p.a2_m = p.a_prev_m[2];
  p.a3_m = p.a_prev_m[3];
  p.d2_m = p.d_m[1];
  p.d3_m = p.d_m[2];
  p.d4_m = p.d_m[3];
  require_structure(model, p.a2_m >= kMinArmLength_m, 2,
                    "a_prev (a2) must be at least 1 mm, the upper arm (1.34)");
  p.elbow_radius_m = std::hypot(p.a3_m, p.d4_m);
  require_structure(model, p.elbow_radius_m >= kMinArmLength_m, 3,
                    "sqrt(a_prev^2 + d^2) (sqrt(a3^2 + d4^2)) must be at least 1 mm, the forearm "
                    "(1.36)");
  p.elbow_offset_rad = std::atan2(p.a3_m, p.d4_m);
  p.tool_length_m = model.tool_length_m;
  p.lower_limit_rad = model.lower_limits_rad();
  p.upper_limit_rad = model.upper_limits_rad();
  return p;
}

KinematicParameters kinematic_parameters(const Model& model, double tool_length_m) {
  if (!std::isfinite(tool_length_m))
    throw std::invalid_argument("tool length l6 must be a finite number of metres");
  KinematicParameters p = kinematic_parameters(model);
  p.tool_length_m = tool_length_m;
  return p;
}

}  // namespace puma
