// The numeric inverse kinematics (lib/puma560/kinematics/numeric_inverse_kinematics.hpp), the
// oracle of ik_verify: it must find every solution the closed form has, and only those, on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/numeric_inverse_kinematics.hpp"
#include "puma560/model/model.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;

double angle_distance(const JointVector& a, const JointVector& b) {
  double d = 0;
  for (int i = 0; i < kDof; ++i) d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2 * kPi)));
  return d;
}

KinematicParameters params(double l6 = 0.1) { return kinematic_parameters(default_model(), l6); }

JointVector generic_q() {
  JointVector q;
  q << 0.3, -0.8, 1.1, 0.4, 0.9, -0.5;
  return q;
}

bool has(const NumericIkResult& r, const JointVector& q, double tol) {
  for (const NumericIkSolution& s : r.solutions)
    if (angle_distance(s.q_rad, q) <= tol) return true;
  return false;
}

TEST(NumericInverseKinematics, FindsTheSameEightSolutionsAsTheClosedFormOnAGenericPose) {
  const KinematicParameters p = params();
  const Pose X = forward_kinematics_dh(p, generic_q());
  const NumericIkResult n = numeric_inverse_kinematics(p, X);
  const IkResult a = inverse_kinematics(p, X);
  ASSERT_EQ(a.count, 8);
  EXPECT_FALSE(n.infinitely_many());
  ASSERT_EQ(n.solutions.size(), 8u);
  // As sets: every analytic solution has a numeric partner and vice versa.
  for (int i = 0; i < a.count; ++i)
    EXPECT_TRUE(has(n, a.solutions[i].q_rad, 1e-8)) << "analytic solution " << i;
  for (const NumericIkSolution& s : n.solutions) {
    bool found = false;
    for (int i = 0; i < a.count; ++i)
      found = found || angle_distance(a.solutions[i].q_rad, s.q_rad) <= 1e-8;
    EXPECT_TRUE(found) << s.q_rad.transpose();
    EXPECT_LE(s.residual(), 1e-10);
  }
}

TEST(NumericInverseKinematics, RecoversTheGeneratingConfiguration) {
  const KinematicParameters p = params();
  JointVector q;
  q << -1.2, -2.1, 0.3, 2.5, -1.4, 3.9;  // joint 6 beyond pi: compared modulo 2 pi
  const Pose X = forward_kinematics_dh(p, q);
  EXPECT_TRUE(has(numeric_inverse_kinematics(p, X), q, 1e-8));
  // A single descent from nearby lands on it.
  JointVector start = q;
  start.array() += 0.05;
  const NumericIkDescent d = numeric_ik_descent(p, X, start);
  EXPECT_TRUE(d.converged);
  EXPECT_LE(angle_distance(d.q_rad, q), 1e-8);
}

TEST(NumericInverseKinematics, WristSingularPoseIsAOneParameterFamily) {
  const KinematicParameters p = params();
  JointVector q = generic_q();
  q[4] = 0;  // s5 = 0: joints 4 and 6 aligned
  const Pose X = forward_kinematics_dh(p, q);
  const NumericIkResult n = numeric_inverse_kinematics(p, X);
  EXPECT_TRUE(n.infinitely_many());
  // Members of the family differ in theta4 and theta6 but share theta4 + theta6.
  int members = 0;
  for (const NumericIkSolution& s : n.solutions) {
    bool same_arm = std::abs(std::remainder(s.q_rad[4], 2 * kPi)) <= 1e-6;
    for (int j = 0; j < 3; ++j)
      same_arm = same_arm && std::abs(std::remainder(s.q_rad[j] - q[j], 2 * kPi)) <= 1e-6;
    if (!same_arm) continue;
    ++members;
    EXPECT_TRUE(s.on_family);
    EXPECT_NEAR(std::remainder(s.q_rad[3] + s.q_rad[5] - q[3] - q[5], 2 * kPi), 0.0, 1e-6);
  }
  EXPECT_GE(members, 3);
  EXPECT_TRUE(inverse_kinematics(p, X).infinitely_many());
}

TEST(NumericInverseKinematics, GenericSolutionsAreNotAFamily) {
  const KinematicParameters p = params();
  const NumericIkResult n = numeric_inverse_kinematics(p, forward_kinematics_dh(p, generic_q()));
  for (const NumericIkSolution& s : n.solutions) EXPECT_FALSE(s.on_family) << s.q_rad.transpose();
}

TEST(NumericInverseKinematics, UnreachablePoseHasNoSolution) {
  const KinematicParameters p = params();
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(1.5, 0.2, 0.3);  // beyond the reach of about 0.96 m
  const NumericIkResult n = numeric_inverse_kinematics(p, X);
  EXPECT_TRUE(n.solutions.empty());
  EXPECT_EQ(n.converged_starts, 0);
  EXPECT_GT(n.best_residual, 0.4);
  EXPECT_EQ(inverse_kinematics(p, X).count, 0);
}

TEST(NumericInverseKinematics, BoxSearchFindsSolutionsOnTheLimitsAndNoneOutside) {
  const KinematicParameters p = params();
  JointVector q = generic_q();
  q[0] = p.upper_limit_rad[0];  // exactly on the waist limit
  const NumericIkOptions box = [] {
    NumericIkOptions o;
    o.within_joint_limits = true;
    return o;
  }();
  const NumericIkResult n = numeric_inverse_kinematics(p, forward_kinematics_dh(p, q), box);
  ASSERT_FALSE(n.solutions.empty());
  bool on_limit = false;
  for (const NumericIkSolution& s : n.solutions) {
    for (int j = 0; j < kDof; ++j) {
      EXPECT_GE(s.q_rad[j], p.lower_limit_rad[j]);
      EXPECT_LE(s.q_rad[j], p.upper_limit_rad[j]);
    }
    on_limit = on_limit || (s.q_rad - q).cwiseAbs().maxCoeff() <= 1e-8;
  }
  EXPECT_TRUE(on_limit);
}

TEST(NumericInverseKinematics, SameSeedSameSolutions) {
  const KinematicParameters p = params();
  const Pose X = forward_kinematics_dh(p, generic_q());
  const NumericIkResult a = numeric_inverse_kinematics(p, X), b = numeric_inverse_kinematics(p, X);
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (std::size_t i = 0; i < a.solutions.size(); ++i)
    EXPECT_EQ(a.solutions[i].q_rad, b.solutions[i].q_rad);
}

TEST(NumericInverseKinematics, RejectsBadOptionsAndPoses) {
  const KinematicParameters p = params();
  const Pose X = forward_kinematics_dh(p, generic_q());
  NumericIkOptions o;
  o.starts = 0;
  EXPECT_THROW(numeric_inverse_kinematics(p, X, o), std::invalid_argument);
  o = NumericIkOptions{};
  o.tolerance = 0;
  EXPECT_THROW(numeric_inverse_kinematics(p, X, o), std::invalid_argument);
  Pose bad = X;
  bad.matrix()(0, 0) = 2.0;  // not a rotation
  EXPECT_THROW(numeric_inverse_kinematics(p, bad), std::invalid_argument);
}

TEST(RotationLog, InvertsTheExponentialUpToPi) {
  for (double angle : {0.0, 1e-12, 1e-6, 0.5, 2.0, kPi - 1e-9, kPi}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Vector3d w = rotation_log(R);
    EXPECT_NEAR(w.norm(), angle, 1e-9) << angle;
    const Eigen::Matrix3d back =
        w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                     : Eigen::Matrix3d::Identity();
    EXPECT_LE((back - R).cwiseAbs().maxCoeff(), 1e-9) << angle;
  }
}

}  // namespace
}  // namespace puma
