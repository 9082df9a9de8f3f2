// First- and second-order kinematics of the planar reduced model, Annex D (D.10)-(D.19),
// checked against finite differences and the 6-DOF Jacobians at theta1 = theta4 = theta6 = 0.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/planar/planar_differential_inverse.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

std::vector<PlanarJoints> random_planar_configurations(int count, std::uint64_t seed) {
  std::vector<PlanarJoints> out;
  for (const auto& q : testing::random_configurations(default_model(), count, seed))
    out.push_back(planar_joints_of(q));
  return out;
}

std::vector<PlanarJoints> random_planar_vectors(int count, double limit, std::uint64_t seed) {
  std::vector<PlanarJoints> out;
  for (const auto& v : testing::random_vectors(count, limit, seed))
    out.push_back(planar_joints_of(v));
  return out;
}

// Rows (vx, vz, wy) and columns (2, 3, 5) of a 6x6 base-frame matrix.
PlanarMatrix planar_block(const Matrix6& M) {
  const std::array<int, 3> rows = {0, 2, 4};
  PlanarMatrix B;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) B(r, c) = M(rows[r], kPlanarJointIndex[c]);
  return B;
}

TEST(PlanarJacobian, EqualsRowsVxVzWyOfTheSixDofToolJacobian) {
  for (double l6 : {0.0, 0.2}) {
    const KinematicParameters p = kinematic_parameters(default_model(), l6);
    const PlanarParameters pp = planar_parameters(p);
    for (const auto& q : random_planar_configurations(500, 201)) {
      const Matrix6 J6 = geometric_jacobian(p, embed_planar_joints(q));
      EXPECT_LT((planar_jacobian(pp, q) - planar_block(J6)).cwiseAbs().maxCoeff(), 1e-15);
      // The planar joints produce no out-of-plane motion: rows vy, wx, wz vanish.
      for (int row : {1, 3, 5})
        for (int c : kPlanarJointIndex) EXPECT_NEAR(J6(row, c), 0.0, 1e-15);
    }
  }
}

TEST(PlanarJacobian, EqualsFiniteDifferencesOfPlanarForwardKinematics) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const double h = 1e-6;
  for (const auto& q : random_planar_configurations(300, 202)) {
    PlanarMatrix fd;
    for (int j = 0; j < 3; ++j) {
      PlanarJoints qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      fd.col(j) = (planar_forward_kinematics(pp, qp) - planar_forward_kinematics(pp, qm)) / (2 * h);
    }
    EXPECT_LT((planar_jacobian(pp, q) - fd).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(PlanarJacobian, DerivativeEqualsFiniteDifferenceAlongThePathAndTheSixDofDerivative) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  const PlanarParameters pp = planar_parameters(p);
  const auto qs = random_planar_configurations(300, 203);
  const auto rates = random_planar_vectors(300, 2.0, 204);
  const double h = 1e-6;
  for (int i = 0; i < 300; ++i) {
    const PlanarMatrix fd =
        (planar_jacobian(pp, qs[i] + h * rates[i]) - planar_jacobian(pp, qs[i] - h * rates[i])) /
        (2 * h);
    const PlanarMatrix Jd = planar_jacobian_derivative(pp, qs[i], rates[i]);
    EXPECT_LT((Jd - fd).cwiseAbs().maxCoeff(), 1e-8);
    const Matrix6 Jd6 =
        geometric_jacobian_derivative(p, embed_planar_joints(qs[i]), embed_planar_joints(rates[i]));
    EXPECT_LT((Jd - planar_block(Jd6)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((planar_jdot_qdot(pp, qs[i], rates[i]) - Jd * rates[i]).cwiseAbs().maxCoeff(), 1e-15);
  }
}

// (3.37) as printed, before the compliance rotation: the tool terms are those of a tool
// along (c235, s235), and J_dot_22 has a3 s3 for a3 s23.
PlanarMatrix printed_jdot_eq337(const PlanarParameters& pp, const PlanarJoints& q,
                                const PlanarJoints& qd) {
  const double a2 = pp.a2_m, a3 = pp.a3_m, d4 = pp.d4_m, l6 = pp.tool_length_m;
  const double c2 = std::cos(q[0]), s2 = std::sin(q[0]), s3 = std::sin(q[1]);
  const double c23 = std::cos(q[0] + q[1]), s23 = std::sin(q[0] + q[1]);
  const double c235 = std::cos(q.sum()), s235 = std::sin(q.sum());
  const double w2 = qd[0], w23 = qd[0] + qd[1], w235 = qd.sum();
  PlanarMatrix J;
  // clang-format off
  J << -(a2 * c2 * w2 + a3 * c23 * w23 + d4 * s23 * w23 + l6 * c235 * w235),
       -(a3 * c23 * w23 + d4 * s23 * w23 + l6 * c235 * w235), -l6 * c235 * w235,
       a2 * s2 * w2 + a3 * s23 * w23 - d4 * c23 * w23 - l6 * s235 * w235,
       a3 * s3 * w23 - d4 * c23 * w23 - l6 * s235 * w235, -l6 * s235 * w235,
       0, 0, 0;
  // clang-format on
  return J;
}

TEST(PlanarJacobian, PrintedEq337DerivativeIsWrongWithATool) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const PlanarJoints q(-1.2, 2.9, 0.8), qd(0.7, -0.4, 1.1);
  const PlanarMatrix err = printed_jdot_eq337(pp, q, qd) - planar_jacobian_derivative(pp, q, qd);
  EXPECT_GT(std::abs(err(0, 2)), 0.01);  // tool terms
  EXPECT_GT(std::abs(err(1, 1)), 0.01);  // a3 s3 typo and tool terms
}

TEST(PlanarJacobian, DeterminantIsEqD19IndependentOfToolLengthAndEqualsTheSixDofElbowFactor) {
  const KinematicParameters p0 = kinematic_parameters(default_model(), 0.0);
  for (double l6 : {0.0, 0.25}) {
    const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), l6));
    for (const auto& q : random_planar_configurations(300, 205)) {
      const double det = planar_jacobian(pp, q).determinant();
      EXPECT_NEAR(planar_jacobian_determinant(pp, q), det, 1e-15);
      EXPECT_NEAR(det, p0.a2_m * singular_factors(p0, embed_planar_joints(q)).elbow_m, 1e-15);
    }
  }
}

TEST(PlanarJacobian, BothSingularTheta3ValuesZeroTheDeterminant) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const auto t = planar_singular_theta3_rad(pp);
  EXPECT_NEAR(std::abs(std::remainder(t[0] - t[1], 2 * std::numbers::pi)), std::numbers::pi, 1e-15);
  for (double theta3 : t) {
    EXPECT_NEAR(std::tan(theta3), pp.d4_m / pp.a3_m, 1e-12);
    EXPECT_NEAR(planar_jacobian(pp, PlanarJoints(0.4, theta3, -0.9)).determinant(), 0.0, 1e-15);
  }
}

TEST(PlanarDifferentialInverse, ClosedFormInverseIsTheInverseOfTheJacobian) {
  for (double l6 : {0.0, 0.2}) {
    const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), l6));
    for (const auto& q : random_planar_configurations(500, 206)) {
      const PlanarJacobianInverse inv = planar_jacobian_inverse(pp, q);
      if (std::abs(inv.determinant_m2) < 1e-3) continue;
      ASSERT_FALSE(inv.singular);
      EXPECT_LT(
          (inv.J_inv * planar_jacobian(pp, q) - PlanarMatrix::Identity()).cwiseAbs().maxCoeff(),
          1e-12);
    }
  }
}

TEST(PlanarDifferentialInverse, PrintedEqD17Entry32SignIsWrong) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.0));
  const PlanarJoints q(-1.2, 2.9, 0.8);
  PlanarMatrix printed = planar_jacobian_inverse(pp, q).J_inv;
  printed(2, 1) = -pp.a2_m * std::sin(q[0]) / planar_jacobian_determinant(pp, q);  // as printed
  EXPECT_GT((printed * planar_jacobian(pp, q) - PlanarMatrix::Identity()).cwiseAbs().maxCoeff(),
            0.5);
}

TEST(PlanarDifferentialInverse, JointMotionFromTaskMotionReproducesTheJointMotion) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const auto qs = random_planar_configurations(300, 207);
  const auto qd = random_planar_vectors(300, 2.0, 208);
  const auto qdd = random_planar_vectors(300, 5.0, 209);
  for (int i = 0; i < 300; ++i) {
    if (std::abs(planar_jacobian_determinant(pp, qs[i])) < 1e-3) continue;
    const PlanarMatrix J = planar_jacobian(pp, qs[i]);
    // Task motion by (D.13) computed with the 6-DOF-checked J and J_dot.
    const PlanarTask Xd = J * qd[i];
    const PlanarTask Xdd = J * qdd[i] + planar_jacobian_derivative(pp, qs[i], qd[i]) * qd[i];
    const PlanarJointMotion m = planar_joint_motion(pp, qs[i], Xd, Xdd);  // (D.17), (D.19)
    ASSERT_FALSE(m.singular);
    EXPECT_LT((m.qd_rad_s - qd[i]).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((m.qdd_rad_s2 - qdd[i]).cwiseAbs().maxCoeff(), 1e-9);
    const PlanarJointMotion a = planar_joint_acceleration(pp, qs[i], qd[i], Xdd);  // (D.18)
    EXPECT_LT((a.qdd_rad_s2 - qdd[i]).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(PlanarDifferentialInverse, PrintedEqD18And19MissTheInverseOnTheVelocityTerm) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const PlanarJoints q(-1.2, 2.9, 0.8), qd(0.7, -0.4, 1.1), qdd(0.2, 0.3, -0.5);
  const PlanarMatrix J = planar_jacobian(pp, q), Jd = planar_jacobian_derivative(pp, q, qd);
  const PlanarTask Xdd = J * qdd + Jd * qd;
  const PlanarMatrix J_inv = J.inverse();
  const PlanarJoints printed_d18 = J_inv * Xdd - Jd * qd;                // as printed
  const PlanarJoints printed_d19 = J_inv * Xdd - Jd * J_inv * (J * qd);  // as printed
  EXPECT_GT((printed_d18 - qdd).norm(), 0.1);
  EXPECT_GT((printed_d19 - qdd).norm(), 0.1);
}

TEST(PlanarDifferentialInverse, ElbowSingularityIsReportedNotInverted) {
  const PlanarParameters pp = planar_parameters(kinematic_parameters(default_model(), 0.1));
  const PlanarJoints q(0.3, planar_singular_theta3_rad(pp)[0], 0.2);
  EXPECT_TRUE(planar_jacobian_inverse(pp, q).singular);
  const PlanarJointMotion m = planar_joint_motion(pp, q, PlanarTask(0.1, 0, 0), PlanarTask::Zero());
  EXPECT_TRUE(m.singular);
  EXPECT_TRUE(m.qd_rad_s.allFinite());
}

}  // namespace
}  // namespace puma
