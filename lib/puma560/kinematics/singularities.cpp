#include "puma560/kinematics/singularities.hpp"

#include <cmath>

namespace puma {

SingularFactors singular_factors(const KinematicParameters& p, const JointVector& q) noexcept {
  const double c2 = std::cos(q[1]);
  const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  SingularFactors f;
  f.wrist = std::sin(q[4]);
  f.elbow_m = p.d4_m * c3 - p.a3_m * s3;
  f.shoulder_m = p.d4_m * s23 + p.a2_m * c2 + p.a3_m * c23;
  return f;
}

double jacobian_determinant(const KinematicParameters& p, const JointVector& q) noexcept {
  const SingularFactors f = singular_factors(p, q);
  return p.a2_m * f.elbow_m * f.shoulder_m * f.wrist;
}

}  // namespace puma
