// The force-loop mobility (control/force_mobility.hpp) against the constrained dynamics it
// stands for (proofs/hybrid_control.md section 7), solved as a KKT system without any null
// vector: the Euclidean law's reaction A B^T lambda, the inertia-weighted law's B^T lambda, and
// the unconstrained A dq_dd = J_n^T; on a hand-worked 2 x 2 case with mu < 0, on random SPD A
// and random J_c, and at a robot state through task_coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "puma560/control/force_mobility.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "puma560/sim/plant.hpp"

namespace puma {
namespace {

Eigen::MatrixXd without_row(const Eigen::MatrixXd& J, int row) {
  Eigen::MatrixXd B(J.rows() - 1, J.cols());
  for (Eigen::Index i = 0, r = 0; i < J.rows(); ++i)
    if (i != row) B.row(r++) = J.row(i);
  return B;
}

// Normal acceleration J_n dq_dd per unit w of
//   A dq_dd = J_n^T w + R^T lambda,  B dq_dd = 0,
// with R = B A (Euclidean law: the position torque is A B^T lambda) or R = B (inertia-weighted).
double constrained_normal_acceleration(const Eigen::MatrixXd& A, const Eigen::MatrixXd& J,
                                       int normal_row, bool euclidean) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd B = without_row(J, normal_row);
  const Eigen::MatrixXd R = euclidean ? Eigen::MatrixXd(B * A) : B;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n - 1, 2 * n - 1);
  K.topLeftCorner(n, n) = A;
  K.topRightCorner(n, n - 1) = -R.transpose();
  K.bottomLeftCorner(n - 1, n) = B;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n - 1);
  rhs.head(n) = J.row(normal_row).transpose();
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  EXPECT_LT((K * x - rhs).norm(), 1e-9 * (1 + rhs.norm()));
  return J.row(normal_row).dot(x.head(n));
}

Eigen::MatrixXd random_spd(SplitMix64& g, int n) {
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = g.uniform(-1, 1);
  return M * M.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::MatrixXd random_matrix(SplitMix64& g, int n) {
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = g.uniform(-1, 1);
  return M;
}

// By hand: B = (1 0), N = (0 1), J_n = (1 1), J_n N = 1; A^-1 = [[5 -2] [-2 1]], so
// A^-1 J_n^T = (3, -1): mu = 1 * (-1) = -1, J_n A^-1 J_n^T = 2, N^T A N = 5: weighted 1/5.
TEST(ForceMobility, HandWorkedCaseHasTheNegativeEuclideanMobilityComputedByHand) {
  Eigen::MatrixXd A(2, 2), J(2, 2);
  A << 1, 2, 2, 5;
  J << 1, 0, 1, 1;
  const ForceMobility m = force_mobility(A, J, 1);
  EXPECT_NEAR(m.euclidean_per_kg, -1.0, 1e-14);
  EXPECT_NEAR(m.inertia_weighted_per_kg, 0.2, 1e-14);
  EXPECT_NEAR(m.unconstrained_per_kg, 2.0, 1e-14);
  EXPECT_NEAR(std::abs(m.J_n_N), 1.0, 1e-14);
  EXPECT_NEAR(constrained_normal_acceleration(A, J, 1, true), -1.0, 1e-12);
  EXPECT_NEAR(constrained_normal_acceleration(A, J, 1, false), 0.2, 1e-12);
}

TEST(ForceMobility, EqualsTheConstrainedSolveOnRandomInertiasAndJacobians) {
  SplitMix64 g{17};
  int negative = 0, draws = 0;
  for (int n : {3, 6}) {
    for (int k = 0; k < 300; ++k, ++draws) {
      const Eigen::MatrixXd A = random_spd(g, n);
      const Eigen::MatrixXd J = random_matrix(g, n);
      const int row = static_cast<int>(g.next() % static_cast<std::uint64_t>(n));
      const ForceMobility m = force_mobility(A, J, row);
      const double scale = m.unconstrained_per_kg;
      const double mu_kkt = constrained_normal_acceleration(A, J, row, true);
      const double w_kkt = constrained_normal_acceleration(A, J, row, false);
      ASSERT_NEAR(m.euclidean_per_kg, mu_kkt, 1e-8 * (std::abs(mu_kkt) + scale)) << n << " " << k;
      ASSERT_NEAR(m.inertia_weighted_per_kg, w_kkt, 1e-8 * (w_kkt + scale)) << n << " " << k;
      ASSERT_NEAR(m.unconstrained_per_kg,
                  J.row(row).dot(A.fullPivLu().solve(J.row(row).transpose())), 1e-9 * scale);
      // The weighted law's mobility is positive and at most the unconstrained one (a
      // constraint cannot make the normal direction lighter).
      EXPECT_GT(m.inertia_weighted_per_kg, 0);
      EXPECT_LE(m.inertia_weighted_per_kg, scale * (1 + 1e-9));
      EXPECT_NEAR(m.null_vector.norm(), 1.0, 1e-12);
      EXPECT_LT((without_row(J, row) * m.null_vector).norm(), 1e-9 * J.norm());
      if (m.euclidean_per_kg < 0) ++negative;
    }
  }
  // proofs section 7: the Euclidean mobility has no sign (29 % of such draws are negative).
  EXPECT_GT(negative, draws / 10);
  EXPECT_LT(negative, draws / 2);
}

TEST(ForceMobility, RefusesBadSizesRowsAndMatrices) {
  Eigen::MatrixXd A(2, 2), J(2, 2);
  A << 1, 2, 2, 5;
  J << 1, 0, 1, 1;
  EXPECT_THROW(force_mobility(A, Eigen::MatrixXd::Ones(3, 2), 1), std::invalid_argument);
  EXPECT_THROW(force_mobility(Eigen::MatrixXd::Identity(3, 3), J, 1), std::invalid_argument);
  EXPECT_THROW(force_mobility(A, J, 2), std::invalid_argument);
  EXPECT_THROW(force_mobility(A, J, -1), std::invalid_argument);
  Eigen::MatrixXd bad = J;
  bad(0, 0) = std::nan("");
  EXPECT_THROW(force_mobility(A, bad, 1), std::invalid_argument);
  Eigen::MatrixXd indefinite(2, 2);
  indefinite << 1, 2, 2, 1;
  EXPECT_THROW(force_mobility(indefinite, J, 1), std::domain_error);
  Eigen::MatrixXd asym = A;
  asym(0, 1) = 2.5;
  EXPECT_THROW(force_mobility(asym, J, 1), std::domain_error);
  Eigen::MatrixXd rank_deficient(2, 2);
  rank_deficient << 0, 0, 1, 1;  // B = (0 0): ker B is the whole plane
  EXPECT_THROW(force_mobility(A, rank_deficient, 1), std::domain_error);
}

// At a robot state the overload uses the true A (rotor inertias on) and J_c = P J of the 3-D
// control coordinates with the compliance frame the tool frame.
TEST(ForceMobility, AtARobotStateUsesTheTrueInertiaAndTheControlCoordinates) {
  const Model& model = default_model();
  DynamicModel dm = dynamic_model(model);
  dm.kinematics = kinematic_parameters(model, 0.1);
  const JointVector q = (JointVector() << 0.3, -0.7, 0.9, 0.4, 0.8, -0.2).finished();
  const Pose X = forward_kinematics(dm.kinematics, q);
  ReferenceSample ref;
  ref.mode = ControlMode::contact;
  ref.R_c0 = X.linear().transpose();
  ref.desired.p_0E_m = X.translation();
  ref.desired.R_0E = X.linear();
  ref.desired.euler = euler_zyz_from_rotation(X.linear()).angles;
  ref.desired.euler_defined = true;
  const TaskCoordinates c = task_coordinates(dm.kinematics, kAllJoints, ControlSpace::spatial, ref,
                                             q, JointVector::Zero(), false);
  const ForceMobility m = force_mobility(dm, kAllJoints, q, c);
  const Eigen::MatrixXd A = joint_space_inertia(dm, q);
  const Eigen::MatrixXd Jc = c.P * c.J;
  EXPECT_NEAR(m.euclidean_per_kg, constrained_normal_acceleration(A, Jc, 2, true),
              1e-10 * m.unconstrained_per_kg);
  // The normal row is z_E . J_v: J_n A^-1 J_n^T from the geometric Jacobian directly.
  const Eigen::RowVectorXd Jn = X.linear().col(2).transpose() * c.J_0E.topRows<3>();
  EXPECT_NEAR(m.unconstrained_per_kg, Jn.dot(A.ldlt().solve(Jn.transpose())),
              1e-12 * m.unconstrained_per_kg);
  // Without the rotor inertias the value changes (A is not the rigid-body one alone).
  DynamicModel no_rotor = dm;
  no_rotor.options.include_rotor_inertia = false;
  EXPECT_GT(
      std::abs(force_mobility(no_rotor, kAllJoints, q, c).euclidean_per_kg - m.euclidean_per_kg),
      1e-6);
  EXPECT_THROW(force_mobility(dm, kPlanarFreeJoints, q, c), std::invalid_argument);
}

}  // namespace
}  // namespace puma
