// Property-based checks of the kinematics (RapidCheck; 100 cases a property by default,
// RC_PARAMS="max_success=10000" for a longer run).
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "property/generators.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/angles.hpp"

namespace puma {
namespace {

using testing::configuration_in_limits;
using testing::joint_rates;
using testing::uniform_double;

RC_GTEST_PROP(KinematicsProperties, InverseOfForwardContainsTheGeneratingConfiguration, ()) {
  const JointVector q = *configuration_in_limits();
  const double l6 = *uniform_double(0.0, 0.25);
  const auto p = kinematic_parameters(default_model(), l6);
  const Pose X = forward_kinematics(p, q);
  const IkResult r = inverse_kinematics(p, X);
  RC_ASSERT(r.count > 0);
  bool found = false;
  for (int i = 0; i < r.count; ++i) {
    // Every solution reproduces the pose (checked by the independent DH product).
    const Pose Xi = forward_kinematics_dh(p, r.solutions[i].q_rad);
    RC_ASSERT((Xi.matrix() - X.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    found |= testing::max_angle_difference(r.solutions[i].q_rad, q) < 1e-7;
  }
  // A wrist-singular q is recovered only up to theta4 + theta6 (theta5 = 0).
  if (r.singularities & kSingularWrist) RC_DISCARD("wrist singular");
  RC_ASSERT(found);
}

RC_GTEST_PROP(KinematicsProperties, ClosedFormForwardKinematicsEqualsDhProduct, ()) {
  const JointVector q = *joint_rates(10.0);  // any angles, not only inside the limits
  const auto p = kinematic_parameters(default_model(), *uniform_double(-0.3, 0.3));
  RC_ASSERT((forward_kinematics(p, q).matrix() - forward_kinematics_dh(p, q).matrix())
                .cwiseAbs()
                .maxCoeff() < 1e-13);
}

RC_GTEST_PROP(KinematicsProperties, JacobianEqualsCentralFiniteDifferences, ()) {
  const JointVector q = *configuration_in_limits();
  const JointVector qdot = *joint_rates(2.0);
  const auto p = kinematic_parameters(default_model(), *uniform_double(0.0, 0.25));
  // Twist of the tool along q + t qdot, by central differences of FK.
  const double h = 1e-6;
  const Pose Xp = forward_kinematics(p, q + h * qdot), Xm = forward_kinematics(p, q - h * qdot);
  const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
  const Eigen::Matrix3d W =
      (Xp.linear() - Xm.linear()) / (2 * h) * forward_kinematics(p, q).linear().transpose();
  const Vector6 twist_fd = (Vector6() << v, W(2, 1), W(0, 2), W(1, 0)).finished();
  RC_ASSERT((geometric_jacobian(p, q) * qdot - twist_fd).cwiseAbs().maxCoeff() < 1e-7);
}

RC_GTEST_PROP(KinematicsProperties, JdotQdotEqualsFiniteDifferenceOfJqdot, ()) {
  const JointVector q = *configuration_in_limits();
  const JointVector qdot = *joint_rates(2.0);
  const auto p = kinematic_parameters(default_model(), *uniform_double(0.0, 0.25));
  const double h = 1e-6;
  const Vector6 fd =
      (geometric_jacobian(p, q + h * qdot) * qdot - geometric_jacobian(p, q - h * qdot) * qdot) /
      (2 * h);
  RC_ASSERT((jdot_qdot(p, q, qdot) - fd).cwiseAbs().maxCoeff() < 1e-7);
}

RC_GTEST_PROP(KinematicsProperties, EulerAnglesRoundTripAwayFromSinBetaZero, ()) {
  const EulerZyz e{*uniform_double(-3.14, 3.14), *uniform_double(1e-3, 3.14),
                   *uniform_double(-3.14, 3.14)};
  const Eigen::Matrix3d R = rotation_from_euler_zyz(e);
  const EulerZyzResult r = euler_zyz_from_rotation(R);
  RC_ASSERT(r.euler_case == EulerCase::regular);
  RC_ASSERT(std::abs(r.angles.alpha_rad - e.alpha_rad) < 1e-9);
  RC_ASSERT(std::abs(r.angles.beta_rad - e.beta_rad) < 1e-9);
  RC_ASSERT(std::abs(r.angles.gamma_rad - e.gamma_rad) < 1e-9);
  RC_ASSERT((rotation_from_euler_zyz(r.angles) - R).cwiseAbs().maxCoeff() < 1e-14);
}

}  // namespace
}  // namespace puma
