// Numerical edge cases (issue 9): the inverse kinematics exactly on, just inside and just
// outside its singular loci (s5 = +-1e-12, the shoulder cylinder, the elbow reach boundary,
// the three at once); the Z-Y-Z Euler angles and the analytic Jacobian (1.67) at sin(beta) = 0;
// the dynamics at every corner of the joint-limit box; and closed-loop simulations driven
// into a singularity, which must end with a status naming the time and the cause, never
// with a NaN in the trace.
//
// Oracles: forward kinematics (the DH product, independent of the closed forms the IK
// inverts) for every IK solution; the rotation rebuilt from the Euler angles; Newton-Euler
// with unit accelerations and Eigen's eigen-solver for A(q); the geometry of the reach
// boundary for the simulation's failure time.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/operational_space.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/sim/simulate.hpp"
#include "support/angles.hpp"

namespace puma {
namespace {

constexpr double kPi = std::numbers::pi;

KinematicParameters params(double l6 = 0.0) { return kinematic_parameters(default_model(), l6); }

// Every number of every solution is finite, and every solution reproduces the pose by the
// DH product (not the closed form the solver inverts) within `tol`.
void expect_finite_solutions_reproducing(const KinematicParameters& p, const Pose& X,
                                         const IkResult& r, double tol) {
  for (int i = 0; i < r.count; ++i) {
    const IkSolution& s = r.solutions[i];
    ASSERT_TRUE(s.q_rad.allFinite()) << "solution " << i;
    ASSERT_TRUE(std::isfinite(s.position_error_m) && std::isfinite(s.rotation_error_rad));
    const Pose Xs = forward_kinematics_dh(p, s.q_rad);
    EXPECT_LT((Xs.matrix() - X.matrix()).cwiseAbs().maxCoeff(), tol)
        << "solution " << i << " (" << to_string(s.branch) << ") q = " << s.q_rad.transpose();
    EXPECT_LT(s.residual(), tol);
  }
}

// theta2 in [lo, hi] that puts the wrist centre on the shoulder locus at this theta3: the root
// of 1Px = d4 s23 + a2 c2 + a3 c23, by bisection on its sign change (independent of the IK's
// formulas). A failure when [lo, hi] does not bracket a root.
::testing::AssertionResult shoulder_locus_theta2(const KinematicParameters& p, double q3, double lo,
                                                 double hi, double* q2) {
  auto px = [&](double x) {
    return p.d4_m * std::sin(x + q3) + p.a2_m * std::cos(x) + p.a3_m * std::cos(x + q3);
  };
  if (!(px(lo) * px(hi) < 0.0))
    return ::testing::AssertionFailure() << "no sign change of 1Px on [" << lo << ", " << hi << "]";
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (px(lo) * px(mid) <= 0 ? hi : lo) = mid;
  }
  *q2 = 0.5 * (lo + hi);
  return ::testing::AssertionSuccess();
}

bool contains(const IkResult& r, const JointVector& q, double tol) {
  for (int i = 0; i < r.count; ++i)
    if (testing::max_angle_difference(r.solutions[i].q_rad, q) < tol) return true;
  return false;
}

// --- Inverse kinematics ------------------------------------------------------------------

TEST(IkEdgeCases, Sin5OfPlusMinusOneEMinus12IsWristSingularFiniteAndExact) {
  for (double l6 : {0.0, 0.1}) {
    const auto p = params(l6);
    for (double s5 : {1e-12, -1e-12, 0.0, -0.0}) {
      const JointVector q = (JointVector() << 0.4, -0.7, 1.1, -0.6, s5, 0.9).finished();
      const Pose X = forward_kinematics(p, q);
      const IkResult r = inverse_kinematics(p, X);
      EXPECT_EQ(r.status, IkStatus::singular) << "s5 = " << s5;
      EXPECT_TRUE(r.singularities & kSingularWrist);
      EXPECT_TRUE(r.infinitely_many());
      // The generating arm branch is one one-parameter family (one representative, the
      // flip partner is the same family); the three other arm branches are regular wrists
      // with their flip partners: 1 + 3 x 2 = 7.
      ASSERT_EQ(r.count, 7) << "s5 = " << s5;
      EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-11));
      int wrist_flagged = 0;
      for (int i = 0; i < r.count; ++i) {
        if (!(r.solutions[i].flags & kIkWristSingular)) continue;
        ++wrist_flagged;
        EXPECT_TRUE(r.solutions[i].flags & kIkOneParameterFamily);
      }
      EXPECT_EQ(wrist_flagged, 1);
      // Seeded with the generating configuration, the first solution is it (theta4 from the
      // seed on the continuum theta4 + theta6 = const).
      IkOptions o;
      o.seed_rad = q;
      const IkResult rs = inverse_kinematics(p, X, o);
      ASSERT_GT(rs.count, 0);
      EXPECT_LT(testing::max_angle_difference(rs.solutions[0].q_rad, q), 1e-9);
    }
  }
}

TEST(IkEdgeCases, Sin5JustOutsideTheSingularToleranceIsRegularAndExact) {
  // |s5| = 1e-9 > singular_sin5_tolerance = 1e-10: the regular formulas (1.46)-(1.58) with a
  // tiny divisor. theta4 and theta6 are then ill-conditioned but their combination is not:
  // the pose must still be reproduced.
  const auto p = params(0.1);
  for (double s5 : {1e-9, -1e-9}) {
    const JointVector q = (JointVector() << -0.3, -1.2, 0.4, 0.7, s5, -0.5).finished();
    const Pose X = forward_kinematics(p, q);
    const IkResult r = inverse_kinematics(p, X);
    EXPECT_EQ(r.singularities & kSingularWrist, 0u) << "s5 = " << s5;
    ASSERT_EQ(r.count, 8);
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  }
}

// A pose whose wrist centre is at horizontal distance rho from z0, azimuth phi, height z
// (l6 = 0: the wrist centre is the tool point).
Pose pose_with_wrist_at(double rho, double phi, double z) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z);
  return X;
}

TEST(IkEdgeCases, ExactlyOnTheShoulderCylinderAtAnyAzimuthIsSingularAndExact) {
  const auto p = params();
  const double r0 = std::abs(p.shoulder_offset_m());
  for (double phi : {0.0, 0.3, 1.9, -2.6, kPi}) {
    const Pose X = pose_with_wrist_at(r0, phi, 0.45);
    const IkResult r = inverse_kinematics(p, X);
    EXPECT_EQ(r.status, IkStatus::singular) << "phi = " << phi;
    EXPECT_TRUE(r.singularities & kSingularShoulder);
    ASSERT_EQ(r.count, 4) << "the two shoulder branches merge";
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
    for (int i = 0; i < r.count; ++i)
      EXPECT_NEAR(singular_factors(p, r.solutions[i].q_rad).shoulder_m, 0, 1e-9);
  }
}

TEST(IkEdgeCases, ShoulderCylinderToleranceSeparatesSingularFromUnreachable) {
  const auto p = params();
  const double r0 = std::abs(p.shoulder_offset_m());
  // 1e-11 m inside (within singular_length_tolerance_m = 1e-10): merged, residual bounded by
  // about the distance to the cylinder.
  const Pose inside_a_little = pose_with_wrist_at(r0 - 1e-11, 0.8, 0.3);
  const IkResult a = inverse_kinematics(p, inside_a_little);
  EXPECT_EQ(a.status, IkStatus::singular);
  EXPECT_TRUE(a.singularities & kSingularShoulder);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, inside_a_little, a, 1e-9));
  // 1e-8 m inside: no real root of (1.31), no solution, no NaN anywhere.
  const IkResult b = inverse_kinematics(p, pose_with_wrist_at(r0 - 1e-8, 0.8, 0.3));
  EXPECT_EQ(b.status, IkStatus::unreachable_shoulder);
  EXPECT_EQ(b.count, 0);
  // 1e-8 m outside: two distinct, regular shoulder branches.
  const Pose outside = pose_with_wrist_at(r0 + 1e-8, 0.8, 0.3);
  const IkResult c = inverse_kinematics(p, outside);
  EXPECT_EQ(c.singularities & kSingularShoulder, 0u);
  EXPECT_EQ(c.count, 8);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, outside, c, 1e-9));
}

TEST(IkEdgeCases, ConfigurationOnTheShoulderLocusIsRecovered) {
  // 1Px = d4 s23 + a2 c2 + a3 c23 = 0 solved for theta2 at a given theta3 (bisection on the
  // sign change, independent of the IK's formulas): the wrist centre is on the cylinder.
  const auto p = params(0.1);
  const double q3 = 0.6;
  double q2 = 0;
  ASSERT_TRUE(shoulder_locus_theta2(p, q3, -2.0, 0.5, &q2));
  const JointVector q = (JointVector() << 0.7, q2, q3, 0.3, 0.9, -0.4).finished();
  ASSERT_NEAR(singular_factors(p, q).shoulder_m, 0, 1e-15);
  const Pose X = forward_kinematics(p, q);
  const IkResult r = inverse_kinematics(p, X);
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_TRUE(r.singularities & kSingularShoulder);
  EXPECT_TRUE(contains(r, q, 1e-6));
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
}

TEST(IkEdgeCases, ElbowReachBoundaryToleranceSeparatesSingularFromUnreachable) {
  // The wrist centre at distance |k| from the shoulder, pushed along the reach direction of
  // the stretched arm (theta3 = atan2(d4, a3) is the elbow locus, the arm's maximal reach).
  const auto p = params();
  const JointVector q =
      (JointVector() << 0.2, -0.9, std::atan2(p.d4_m, p.a3_m), 0.4, 0.8, 0.1).finished();
  ASSERT_NEAR(singular_factors(p, q).elbow_m, 0, 1e-15);
  const Pose X = forward_kinematics(p, q);
  // The shoulder point (origin of frame 2 offset by d2 + d3 along y1 is where the wrist
  // circle is centred); moving the wrist away from frame 2's origin along the line to it
  // leaves the reach sphere.
  const LinkFrames f = link_frames(p, q);
  const Eigen::Vector3d shoulder = f.X_0i[1].translation() + p.d3_m * f.X_0i[1].linear().col(2);
  const Eigen::Vector3d out = (X.translation() - shoulder).normalized();
  for (double d : {0.0, 1e-11, -1e-11}) {
    Pose Xd = X;
    Xd.translation() += d * out;
    const IkResult r = inverse_kinematics(p, Xd);
    EXPECT_EQ(r.status, IkStatus::singular) << "d = " << d;
    EXPECT_TRUE(r.singularities & kSingularElbow) << "d = " << d;
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, Xd, r, 1e-9));
  }
  Pose beyond = X;
  beyond.translation() += 1e-8 * out;
  const IkResult r = inverse_kinematics(p, beyond);
  EXPECT_EQ(r.status, IkStatus::unreachable_elbow);
  EXPECT_EQ(r.count, 0);
}

TEST(IkEdgeCases, ElbowJointExactlyOnItsLimitsIsKeptByTheLimitFilter) {
  const auto p = params(0.1);
  IkOptions o;
  o.apply_joint_limits = true;
  for (double q3 : {p.lower_limit_rad[2], p.upper_limit_rad[2]}) {
    const JointVector q = (JointVector() << 0.3, -0.8, q3, 0.2, 0.7, 0.5).finished();
    const Pose X = forward_kinematics(p, q);
    const IkResult r = inverse_kinematics(p, X, o);
    ASSERT_GT(r.count, 0) << "q3 = " << q3;
    EXPECT_TRUE(contains(r, q, 1e-7)) << "q3 = " << q3;
    for (int i = 0; i < r.count; ++i) {
      EXPECT_TRUE(r.solutions[i].flags & kIkWithinLimits);
      EXPECT_GE(r.solutions[i].q_rad[2], p.lower_limit_rad[2]);
      EXPECT_LE(r.solutions[i].q_rad[2], p.upper_limit_rad[2]);
    }
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  }
}

TEST(IkEdgeCases, AllThreeSingularitiesAtOnceStayFiniteAndExact) {
  // Elbow stretched, theta2 from the shoulder locus at that theta3 (bisection), s5 = 0.
  const auto p = params();
  const double q3 = std::atan2(p.d4_m, p.a3_m);
  double q2 = 0;
  ASSERT_TRUE(shoulder_locus_theta2(p, q3, -3.0, 0.0, &q2));
  const JointVector q = (JointVector() << -0.5, q2, q3, 0.6, 0.0, 0.2).finished();
  const Pose X = forward_kinematics(p, q);
  const IkResult r = inverse_kinematics(p, X);
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_EQ(r.singularities, kSingularShoulder | kSingularElbow | kSingularWrist)
      << singularities_to_string(r.singularities);
  ASSERT_GT(r.count, 0);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  EXPECT_NEAR(jacobian_determinant(p, q), 0, 1e-12);
}

// --- Euler angles and the analytic Jacobian at sin(beta) = 0 -------------------------------

TEST(EulerEdgeCases, SinBetaZeroAndBelowTheThresholdGiveFiniteAnglesThatRebuildR) {
  for (double beta : {0.0, 1e-13, -1e-13, kPi, kPi - 1e-13, 5e-13}) {
    for (double alpha : {0.0, 0.7, -2.9}) {
      const Eigen::Matrix3d R = rotation_from_euler_zyz({alpha, beta, 0.4});
      const EulerZyzResult e = euler_zyz_from_rotation(R);
      EXPECT_NE(e.euler_case, EulerCase::regular) << "beta = " << beta;
      EXPECT_TRUE(std::isfinite(e.angles.alpha_rad) && std::isfinite(e.angles.beta_rad) &&
                  std::isfinite(e.angles.gamma_rad));
      EXPECT_EQ(e.angles.alpha_rad, 0.0);
      EXPECT_EQ(e.angles.beta_rad, e.euler_case == EulerCase::beta_zero ? 0.0 : kPi);
      // Only alpha +- gamma is defined; the rebuilt rotation differs from R by about the
      // neglected sin(beta).
      EXPECT_LT((rotation_from_euler_zyz(e.angles) - R).cwiseAbs().maxCoeff(), 1e-12)
          << "beta = " << beta;
      EXPECT_TRUE(euler_zyz_rate_matrix(e.angles).allFinite());
      EXPECT_NEAR(euler_zyz_rate_matrix(e.angles).determinant(), 0, 1e-15);
    }
  }
}

TEST(EulerEdgeCases, JustAboveTheThresholdTheRegularCaseIsExact) {
  for (double beta : {1e-11, kPi - 1e-11, 1e-8}) {
    const Eigen::Matrix3d R = rotation_from_euler_zyz({0.3, beta, -1.2});
    const EulerZyzResult e = euler_zyz_from_rotation(R);
    EXPECT_EQ(e.euler_case, EulerCase::regular) << "beta = " << beta;
    EXPECT_LT((rotation_from_euler_zyz(e.angles) - R).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(EulerEdgeCases, SlightlyNonOrthonormalRotationAtBetaZeroStaysFinite) {
  // |r33| a few ulps above 1 (accumulated rounding): atan2-based formulas must not NaN.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(2, 2) = 1 + 4e-16;
  R(0, 0) = R(1, 1) = 1 + 2e-16;
  const EulerZyzResult e = euler_zyz_from_rotation(R);
  EXPECT_EQ(e.euler_case, EulerCase::beta_zero);
  EXPECT_TRUE(std::isfinite(e.angles.gamma_rad));
  EXPECT_NEAR(e.angles.gamma_rad, 0, 1e-15);
}

// Arm in the x0-z0 plane (theta1 = theta4 = theta6 = 0): the tool z axis turns with
// theta2 + theta3 + theta5 and is z0 at sum 0 and -z0 at sum pi.
JointVector planar_pitch(double q2, double q3, double sum) {
  return (JointVector() << 0, q2, q3, 0, sum - q2 - q3, 0).finished();
}

TEST(AnalyticJacobianEdgeCases, SinBetaZeroIsReportedAsSingularWithAZeroMatrixNotNaN) {
  const auto p = params(0.1);
  for (const JointVector& q : {planar_pitch(-0.3, 0.9, 0.0), planar_pitch(-0.3, 0.9, kPi),
                               planar_pitch(-0.8, 1.2, -kPi)}) {
    const AnalyticJacobian Ja = analytic_jacobian(p, q);
    EXPECT_TRUE(Ja.singular) << q.transpose();
    EXPECT_TRUE(Ja.J.allFinite());
    EXPECT_EQ(Ja.J.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_TRUE(std::isfinite(Ja.angles.alpha_rad) && std::isfinite(Ja.angles.beta_rad) &&
                std::isfinite(Ja.angles.gamma_rad));
    // The robot itself is not singular there: the geometric Jacobian is regular.
    EXPECT_GT(std::abs(geometric_jacobian(p, q).determinant()), 1e-4);
  }
}

TEST(AnalyticJacobianEdgeCases, NearTheRepresentationSingularityItIsFiniteAndConsistent) {
  // sin(beta) = 1e-9: large but finite rows, still satisfying E_zyz J_a(orientation rows) =
  // J_0E(angular rows), (1.67) read backwards.
  const auto p = params(0.1);
  const JointVector q = planar_pitch(-0.3, 0.9, 1e-9);
  const AnalyticJacobian Ja = analytic_jacobian(p, q);
  ASSERT_FALSE(Ja.singular);
  EXPECT_TRUE(Ja.J.allFinite());
  const Matrix6 J0E = geometric_jacobian(p, q);
  const Eigen::Matrix3d E = euler_zyz_rate_matrix(Ja.angles);
  EXPECT_LT((E * Ja.J.bottomRows<3>() - J0E.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(Ja.J.topRows<3>(), J0E.topRows<3>());
}

// --- Dynamics at the joint limits ----------------------------------------------------------

TEST(DynamicsEdgeCases, EveryCornerOfTheJointLimitBoxHasFiniteTermsAndSpdInertia) {
  DynamicModel dm = dynamic_model(default_model());
  const JointVector lo = default_model().lower_limits_rad(),
                    hi = default_model().upper_limits_rad();
  const JointVector qd = (JointVector() << 2, -2, 3, -4, 4, -5).finished();
  for (bool rotors : {true, false}) {
    dm.options.include_rotor_inertia = rotors;
    dm.options.include_friction = false;
    for (int corner = 0; corner < 64; ++corner) {
      JointVector q;
      for (int j = 0; j < kDof; ++j) q[j] = (corner >> j & 1) ? hi[j] : lo[j];
      const Matrix6 A = joint_space_inertia(dm, q);
      ASSERT_TRUE(A.allFinite()) << "corner " << corner;
      EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-14);
      const double lambda_min = Eigen::SelfAdjointEigenSolver<Matrix6>(A).eigenvalues().minCoeff();
      // With the rotors, lyapunov_check certifies lambda_min(A) >= 0.1799 over the whole
      // joint-limit box (proofs/lyapunov_bounds.md); without them the wrist link inertias
      // alone are ~1e-5 kg m^2.
      EXPECT_GT(lambda_min, rotors ? 0.17 : 1e-6) << "corner " << corner << " rotors " << rotors;
      // A column by column from Newton-Euler with unit accelerations (independent algorithm).
      const JointVector h = inverse_dynamics(dm, q, JointVector::Zero(), JointVector::Zero());
      for (int j = 0; j < kDof; ++j) {
        const JointVector col =
            inverse_dynamics(dm, q, JointVector::Zero(), JointVector::Unit(j)) - h;
        EXPECT_LT((col - A.col(j)).cwiseAbs().maxCoeff(),
                  1e-10 * std::max(1.0, A.cwiseAbs().maxCoeff()));
      }
      // Forward dynamics inverts inverse dynamics at speed, with friction on.
      DynamicModel with_friction = dm;
      with_friction.options.include_friction = true;
      const JointVector qdd = (JointVector() << 1, -3, 2, 5, -6, 7).finished();
      const JointVector tau = inverse_dynamics(with_friction, q, qd, qdd);
      ASSERT_TRUE(tau.allFinite());
      const JointVector back = forward_dynamics(with_friction, q, qd, tau);
      ASSERT_TRUE(back.allFinite());
      EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-8) << "corner " << corner;
      EXPECT_TRUE(gravity_torque(dm, q).allFinite());
    }
  }
}

TEST(DynamicsEdgeCases, OperationalSpaceAtTheLimitsIsFiniteOrFlaggedSingular) {
  const DynamicModel dm = dynamic_model(default_model());
  const JointVector lo = default_model().lower_limits_rad(),
                    hi = default_model().upper_limits_rad();
  int regular = 0;
  for (int corner = 0; corner < 64; ++corner) {
    JointVector q;
    for (int j = 0; j < kDof; ++j) q[j] = (corner >> j & 1) ? hi[j] : lo[j];
    const OperationalSpace os = operational_space(dm, q);
    EXPECT_TRUE(os.Lambda.allFinite() && os.J_bar.allFinite() && std::isfinite(os.sigma_min));
    if (os.singular) {
      EXPECT_EQ(os.Lambda.cwiseAbs().maxCoeff(), 0.0);
      continue;
    }
    ++regular;
    // Lambda is the inverse of the mobility J A^-1 J^T.
    const Matrix6 J = geometric_jacobian(dm.kinematics, q);
    const Matrix6 mobility = J * joint_space_inertia(dm, q).inverse() * J.transpose();
    EXPECT_LT((os.Lambda * mobility - Matrix6::Identity()).cwiseAbs().maxCoeff(), 1e-6)
        << "corner " << corner;
  }
  EXPECT_GT(regular, 0);
}

// --- Simulations driven into a singularity -----------------------------------------------

// A free-motion reference for all six joints: the tool orientation fixed, the tool point
// moving from p0 along `direction` at constant speed after a smooth start (the speed ramps
// up over t_ramp as 3x^2 - 2x^3, x = t / t_ramp).
class LineReference final : public TaskReference {
 public:
  LineReference(Pose X0, const Eigen::Vector3d& direction, double speed_m_s, double t_ramp_s)
      : X0_(std::move(X0)), u_(direction.normalized()), v_(speed_m_s), T_(t_ramp_s) {}
  ControlSpace space() const noexcept override { return ControlSpace::spatial; }
  ReferenceSample sample(double t) const override {
    // s(t): distance travelled; speed ramps as v (3 (t/T)^2 - 2 (t/T)^3) up to T.
    double s = 0, sd = 0, sdd = 0;
    if (t < T_) {
      const double x = t / T_;
      s = v_ * T_ * (x * x * x - 0.5 * x * x * x * x);
      sd = v_ * (3 * x * x - 2 * x * x * x);
      sdd = v_ / T_ * (6 * x - 6 * x * x);
    } else {
      s = v_ * T_ * 0.5 + v_ * (t - T_);
      sd = v_;
    }
    ReferenceSample r;
    r.desired.t_s = t;
    r.desired.p_0E_m = X0_.translation() + s * u_;
    r.desired.v_0E_m_s = sd * u_;
    r.desired.a_0E_m_s2 = sdd * u_;
    r.desired.R_0E = X0_.linear();
    fill_euler_zyz(r.desired);
    return r;
  }

 private:
  Pose X0_;
  Eigen::Vector3d u_;
  double v_, T_;
};

// A reference that holds the position and turns the orientation about a fixed axis (frame 0)
// by `angle_rad` in `duration_s`, rest to rest (quintic a(t) = A (10x^3 - 15x^4 + 6x^5),
// x = t / D), then holds it.
class TurnReference final : public TaskReference {
 public:
  TurnReference(Pose X0, const Eigen::Vector3d& axis_0, double angle_rad, double duration_s)
      : X0_(std::move(X0)), k_(axis_0.normalized()), A_(angle_rad), D_(duration_s) {}
  ControlSpace space() const noexcept override { return ControlSpace::spatial; }
  double angle(double t) const {
    const double x = std::min(t / D_, 1.0);
    return A_ * x * x * x * (10 - 15 * x + 6 * x * x);
  }
  ReferenceSample sample(double t) const override {
    const double x = std::min(t / D_, 1.0);
    const double ad = A_ / D_ * 30 * x * x * (1 - x) * (1 - x);
    const double add = A_ / (D_ * D_) * 60 * x * (1 - x) * (1 - 2 * x);
    ReferenceSample r;
    r.desired.t_s = t;
    r.desired.p_0E_m = X0_.translation();
    r.desired.R_0E = Eigen::AngleAxisd(angle(t), k_).toRotationMatrix() * X0_.linear();
    r.desired.w_0E_rad_s = ad * k_;
    r.desired.wd_0E_rad_s2 = add * k_;
    fill_euler_zyz(r.desired);
    return r;
  }

 private:
  Pose X0_;
  Eigen::Vector3d k_;
  double A_, D_;
};

// The spatial DNL law with the thesis gains (Kp = 25000, Kv = 158) and an exact model,
// friction off in plant and model (it plays no part in a singularity, and without its stiff
// smooth sign a 0.5 ms RK4 step is accurate: |h lambda| = 0.08 for the 158 rad/s loop).
SimulationResult run_dnl(const std::shared_ptr<const TaskReference>& ref, const JointVector& q0,
                         double end_s) {
  SimulationModel sm;
  sm.robot = dynamic_model(default_model());
  sm.robot.options.include_friction = false;
  const DynamicModel estimate = sm.robot;
  DnlGains g;
  g.Kp = TaskVector::Constant(6, 25000);
  g.Kv = TaskVector::Constant(6, 158);
  const HybridController ctl(estimate, kAllJoints, ref, g, ForceLoopGains{});
  InitialState x0;
  x0.q_rad = q0;
  SimulationOptions o;
  o.end_time_s = end_s;
  o.step_s = 5e-4;
  o.log_interval_s = 1e-2;
  return simulate(sm, ctl, x0, o);
}

void expect_reported_not_nan(const SimulationResult& r, double end_s) {
  EXPECT_NE(r.summary.status, SimulationStatus::completed) << r.summary.message;
  EXPECT_GT(r.summary.end_time_s, 0.0);
  EXPECT_LT(r.summary.end_time_s, end_s);
  EXPECT_FALSE(r.summary.quantity.empty());
  EXPECT_NE(r.summary.message.find("t = "), std::string::npos) << r.summary.message;
  EXPECT_TRUE(std::isfinite(r.summary.value));
  ASSERT_FALSE(r.trace.empty());
  for (const TraceSample& s : r.trace) {
    ASSERT_TRUE(s.q_rad.allFinite() && s.qd_rad_s.allFinite() && s.tau_N_m.allFinite() &&
                s.p_0E_m.allFinite())
        << "t = " << s.t_s;
    EXPECT_LE(s.t_s, r.summary.end_time_s);
  }
  EXPECT_TRUE(r.q_rad.allFinite() && r.qd_rad_s.allFinite());
}

TEST(SimSingularity, StretchingTheArmBeyondReachIsReportedAtTheElbowSingularity) {
  // Start well inside the workspace, elbow bent, and pull the tool straight away from the
  // shoulder at 0.1 m/s: the desired point leaves the reach sphere; the arm stretches into
  // the elbow singularity (sigma_min of J -> 0) and the run must stop there with a status.
  const auto p = params();
  const JointVector q0 = (JointVector() << 0.1, -0.6, 0.9, 0.3, 0.7, 0.2).finished();
  const Pose X0 = forward_kinematics(p, q0);
  const LinkFrames f = link_frames(p, q0);
  const Eigen::Vector3d shoulder = f.X_0i[1].translation() + p.d3_m * f.X_0i[1].linear().col(2);
  const Eigen::Vector3d out = X0.translation() - shoulder;
  // The wrist centre moves in the arm plane (perpendicular to z2 through this shoulder point),
  // at a distance from it of at most a2 + sqrt(a3^2 + d4^2), reached with the elbow stretched;
  // it starts at |out| (l6 = 0: the tool point is the wrist centre).
  const double reach = p.a2_m + p.elbow_radius_m;
  const double gap = reach - out.norm();
  ASSERT_GT(gap, 0.05);
  const double speed = 0.2, ramp = 0.2;
  const auto ref = std::make_shared<LineReference>(X0, out, speed, ramp);
  const double t_boundary =
      ramp + (gap - 0.5 * speed * ramp) / speed;  // desired point at the bound
  const double end = t_boundary + 1.0;
  const SimulationResult r = run_dnl(ref, q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  // It cannot stop much before the desired point reaches the reach bound (the arm tracks
  // up to the boundary region) and stops within the 1 s after it.
  EXPECT_GT(r.summary.end_time_s, t_boundary - 0.5) << r.summary.message;
}

// Arm in the x0-z0 plane with the tool z axis tilted 0.4 rad from z0; the axis that turns it
// back toward z0.
struct TiltedTool {
  JointVector q0;
  Pose X0;
  Eigen::Vector3d axis;
  double beta0 = 0;
};
TiltedTool tilted_tool() {
  TiltedTool t;
  t.q0 = planar_pitch(-0.5, 1.2, 0.4);
  t.X0 = forward_kinematics(params(), t.q0);
  const Eigen::Vector3d zE = t.X0.linear().col(2);
  t.axis = zE.cross(Eigen::Vector3d::UnitZ()).normalized();
  t.beta0 = std::acos(zE.z());
  return t;
}

TEST(SimSingularity, TurningTheToolOntoTheEulerSingularityIsReportedNotNaN) {
  // The tool is turned by beta0 about a horizontal axis, onto z0, and held there: the desired
  // beta reaches 0, where the Z-Y-Z representation of the orientation degenerates; the
  // controller cannot form its task coordinates and the run reports it.
  const TiltedTool tool = tilted_tool();
  ASSERT_NEAR(tool.beta0, 0.4, 1e-12);
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(tool.X0, tool.axis, tool.beta0, D);
  // t_trip: where the desired |sin beta| reaches the 1e-6 guard (bisection on the turned
  // angle, which is monotonic: sin(beta0 - a(t)) = 1e-6).
  double lo = 0, hi = D;
  for (int i = 0; i < 100; ++i)
    ((tool.beta0 - ref->angle(0.5 * (lo + hi)) > 1e-6) ? lo : hi) = 0.5 * (lo + hi);
  const double t_trip = 0.5 * (lo + hi);
  ASSERT_GT(t_trip, 0.9 * D);
  const double end = D + 0.5;
  const SimulationResult r = run_dnl(ref, tool.q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  EXPECT_NE(r.summary.message.find("Euler"), std::string::npos) << r.summary.message;
  // The desired orientation trips the guard at t_trip; the actual one, lagging by the
  // tracking error, later. The run stops at the first RK4 stage past the first of the two.
  EXPECT_GT(r.summary.end_time_s, t_trip - 1e-3) << r.summary.message;
  EXPECT_LT(r.summary.end_time_s, t_trip + 0.05) << r.summary.message;
}

TEST(SimSingularity, TurningTheToolThroughTheEulerSingularityStaysFinite) {
  // The same turn continued 0.2 rad past z0: beta passes through 0 between two integration
  // stages, where no sample sees |sin beta| <= 1e-6. Either the guard trips (reported), or
  // the run goes on, and then the Euler error, which jumps by pi in alpha and gamma at the
  // crossing, must still drive the arm to the desired orientation (no silent wrong answer).
  const TiltedTool tool = tilted_tool();
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(tool.X0, tool.axis, tool.beta0 + 0.2, D);
  const double end = D + 0.5;
  const SimulationResult r = run_dnl(ref, tool.q0, end);
  for (const TraceSample& s : r.trace)
    ASSERT_TRUE(s.q_rad.allFinite() && s.qd_rad_s.allFinite()) << s.t_s;
  if (r.summary.status == SimulationStatus::completed) {
    const Eigen::Matrix3d R = forward_kinematics(params(), r.q_rad).linear();
    const Eigen::Matrix3d Rd = ref->sample(end).desired.R_0E;
    EXPECT_LT(Eigen::AngleAxisd(Rd.transpose() * R).angle(), 1e-3);
    EXPECT_LT((forward_kinematics(params(), r.q_rad).translation() - tool.X0.translation()).norm(),
              1e-3);
  } else {
    EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  }
}

TEST(SimSingularity, DrivingTheWristIntoItsSingularityIsReportedNotNaN) {
  // theta5 from 0.6 rad to 0 by turning the tool about joint 5's axis (z of frame 5, which
  // only joint 5 changes; the tool point, the wrist centre at l6 = 0, does not move), then
  // held there: the arm converges onto s5 = 0, where S J_c = J loses rank, and the law
  // must stop with a status rather than divide by a vanishing singular value.
  const auto p = params();
  const JointVector q0 = (JointVector() << 0.3, -0.7, 1.0, 0.5, 0.6, -0.2).finished();
  const LinkFrames f = link_frames(p, q0);
  const Pose X0 = forward_kinematics(p, q0);
  const Eigen::Vector3d z5 = f.X_0i[4].linear().col(2);
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(X0, z5, -0.6, D);
  // The desired path is the motion of joint 5 alone (an independent check of the reference)
  // and stays clear of the Euler singularity, so the wrist is what this test is about.
  for (int i_t = 0; i_t * 0.05 <= D; ++i_t) {
    const double t = i_t * 0.05;
    JointVector q = q0;
    q[4] = 0.6 + ref->angle(t);
    const ReferenceSample s = ref->sample(t);
    ASSERT_LT((forward_kinematics(p, q).linear() - s.desired.R_0E).cwiseAbs().maxCoeff(), 1e-12)
        << t;
    ASSERT_TRUE(s.desired.euler_defined);
    ASSERT_GT(std::sin(s.desired.euler.beta_rad), 0.1);
  }
  const double end = D + 1.0;
  const SimulationResult r = run_dnl(ref, q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  EXPECT_NE(r.summary.message.find("singular"), std::string::npos) << r.summary.message;
  EXPECT_GT(r.summary.end_time_s, 0.8 * D) << r.summary.message;
  // Up to the stop the arm tracked the turn: theta5 near 0 at the end.
  EXPECT_LT(std::abs(r.q_rad[4]), 0.05) << r.q_rad.transpose();
}

}  // namespace
}  // namespace puma
