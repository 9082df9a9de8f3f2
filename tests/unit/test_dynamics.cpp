#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/dynamics/operational_space.hpp"
#include "puma560/dynamics/regressor.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

using testing::random_configurations;
using testing::random_vectors;

DynamicModel rigid_model() {  // no friction: the rigid-body terms alone
  DynamicModel dm = dynamic_model(default_model());
  dm.options.include_friction = false;
  return dm;
}

struct MotionState {
  JointVector q_rad, qd_rad_s, qdd_rad_s2;
};

// `count` seeded states of motion: configurations inside the joint limits (seed `seed`), rates
// in [-2, 2] rad/s (seed + 1) and accelerations in [-5, 5] rad/s^2 (seed + 2).
std::vector<MotionState> random_motion(int count, std::uint64_t seed) {
  const auto qs = random_configurations(default_model(), count, seed);
  const auto qds = random_vectors(count, 2.0, seed + 1),
             qdds = random_vectors(count, 5.0, seed + 2);
  std::vector<MotionState> out;
  for (int n = 0; n < count; ++n) out.push_back({qs[n], qds[n], qdds[n]});
  return out;
}

// Largest |a - b| entry.
double max_abs_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(Dynamics, InertiaIsSymmetricPositiveDefinite) {
  const DynamicModel dm = rigid_model();
  for (const auto& q : random_configurations(default_model(), 500, 71)) {
    const Matrix6 A = joint_space_inertia(dm, q);
    EXPECT_LT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(A).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Dynamics, InertiaColumnsAreNewtonEulerWithUnitAcceleration) {
  const DynamicModel dm = rigid_model();
  for (const auto& q : random_configurations(default_model(), 200, 72)) {
    const Matrix6 A = joint_space_inertia(dm, q);
    const JointVector g = gravity_torque(dm, q);
    for (int i = 0; i < kDof; ++i)
      EXPECT_LT(
          max_abs_difference(inverse_dynamics(dm, q, JointVector::Zero(), JointVector::Unit(i)) - g,
                             A.col(i)),
          1e-12);
  }
}

TEST(Dynamics, KineticEnergyEqualsSumOverLinksFromComVelocities) {
  // Independent of CRBA: 1/2 sum (m |v_c|^2 + w^T I_c w) + 1/2 Ia qd^2, with v_c and w from
  // finite differences of the link frames.
  const DynamicModel dm = dynamic_model(default_model());
  const auto qs = random_configurations(default_model(), 50, 73);
  const auto qds = random_vectors(50, 1.5, 74);
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const LinkFrames fp = link_frames(dm.kinematics, qs[n] + h * qds[n]);
    const LinkFrames fm = link_frames(dm.kinematics, qs[n] - h * qds[n]);
    const LinkFrames f0 = link_frames(dm.kinematics, qs[n]);
    double T = 0.5 * qds[n].dot(dm.rotor_inertia_kg_m2.cwiseProduct(qds[n]));
    for (int i = 0; i < kDof; ++i) {
      const LinkInertia c = com_parameters(dm.links[i]);
      const Eigen::Vector3d vc = (fp.X_0i[i] * c.com_m - fm.X_0i[i] * c.com_m) / (2 * h);
      const Eigen::Matrix3d W =
          (fp.X_0i[i].linear() - fm.X_0i[i].linear()) / (2 * h) * f0.X_0i[i].linear().transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      const Eigen::Matrix3d R = f0.X_0i[i].linear();
      T +=
          0.5 * (c.mass_kg * vc.squaredNorm() + w.dot(R * c.inertia_com_kg_m2 * R.transpose() * w));
    }
    EXPECT_NEAR(mechanical_energy(dm, qs[n], qds[n]).kinetic_J, T, 1e-8 * std::max(1.0, T));
  }
}

TEST(Dynamics, GravityTorqueIsTheGradientOfPotentialEnergy) {
  const DynamicModel dm = rigid_model();
  const double h = 1e-6;
  for (const auto& q : random_configurations(default_model(), 100, 75)) {
    JointVector grad;
    for (int i = 0; i < kDof; ++i) {
      const JointVector e = h * JointVector::Unit(i);
      grad[i] = (mechanical_energy(dm, q + e, JointVector::Zero()).potential_J -
                 mechanical_energy(dm, q - e, JointVector::Zero()).potential_J) /
                (2 * h);
    }
    EXPECT_LT((gravity_torque(dm, q) - grad).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Dynamics, NewtonEulerAtRestIsGravity) {
  const DynamicModel dm = dynamic_model(default_model());  // friction on: zero at rest
  for (const auto& q : random_configurations(default_model(), 100, 76))
    EXPECT_LT(max_abs_difference(inverse_dynamics(dm, q, JointVector::Zero(), JointVector::Zero()),
                                 gravity_torque(dm, q)),
              1e-12);
}

TEST(Dynamics, NewtonEulerEqualsInertiaCoriolisGravityAndFriction) {
  const DynamicModel dm = dynamic_model(default_model());
  for (const MotionState& s : random_motion(300, 77)) {
    const JointVector lhs = inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2);
    const JointVector rhs = joint_space_inertia(dm, s.q_rad) * s.qdd_rad_s2 +
                            coriolis_matrix(dm, s.q_rad, s.qd_rad_s) * s.qd_rad_s +
                            gravity_torque(dm, s.q_rad) + friction_torque(dm, s.qd_rad_s);
    EXPECT_LT(rel(lhs, rhs), 1e-12);
  }
}

TEST(Dynamics, InertiaDerivativeEqualsFiniteDifferenceAndCPlusCTranspose) {
  const DynamicModel dm = rigid_model();
  const auto qs = random_configurations(default_model(), 200, 80);
  const auto qds = random_vectors(200, 2.0, 81);
  const double h = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const Matrix6 fd = (joint_space_inertia(dm, qs[n] + h * qds[n]) -
                        joint_space_inertia(dm, qs[n] - h * qds[n])) /
                       (2 * h);
    const Matrix6 Ad = inertia_time_derivative(dm, qs[n], qds[n]);
    const Matrix6 C = coriolis_matrix(dm, qs[n], qds[n]);
    EXPECT_LT((Ad - fd).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((Ad - C - C.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    // x^T (A_dot - 2C) x = 0 for every x.
    const JointVector x = random_vectors(1, 1.0, 1000 + n)[0];
    EXPECT_NEAR(x.dot((Ad - 2 * C) * x), 0, 1e-12);
  }
}

TEST(Dynamics, CoriolisMatrixIsBuiltFromChristoffelSymbols) {
  // Gamma_ijk = 1/2 (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i) by finite differences of A: this
  // singles out the Christoffel factorisation among all C with A_dot = C + C^T.
  const DynamicModel dm = rigid_model();
  const double h = 1e-6;
  for (const auto& q : random_configurations(default_model(), 30, 82)) {
    std::array<Matrix6, kDof> dA;
    for (int k = 0; k < kDof; ++k)
      dA[k] = (joint_space_inertia(dm, q + h * JointVector::Unit(k)) -
               joint_space_inertia(dm, q - h * JointVector::Unit(k))) /
              (2 * h);
    const auto gamma = christoffel_symbols(dm, q);
    for (int i = 0; i < kDof; ++i)
      for (int j = 0; j < kDof; ++j)
        for (int k = 0; k < kDof; ++k)
          EXPECT_NEAR(gamma[k](i, j), 0.5 * (dA[k](i, j) + dA[j](i, k) - dA[i](j, k)), 1e-7)
              << i << j << k;
  }
}

TEST(Dynamics, FactorisedFormReproducesCoriolisTorque) {
  // (1.79): B [qd qd] + Ccent [qd^2] = C qd.
  const DynamicModel dm = rigid_model();
  const auto qs = random_configurations(default_model(), 100, 83);
  const auto qds = random_vectors(100, 2.0, 84);
  for (int n = 0; n < 100; ++n) {
    const FactorisedCoriolis f = factorised_coriolis(dm, qs[n]);
    const JointVector lhs =
        f.B * velocity_products(qds[n]) + f.C_centrifugal * velocity_squares(qds[n]);
    EXPECT_LT(rel(lhs, coriolis_centrifugal_torque(dm, qs[n], qds[n])), 1e-12);
    EXPECT_LT(rel(lhs, coriolis_matrix(dm, qs[n], qds[n]) * qds[n]), 1e-12);
  }
}

TEST(Dynamics, CentrifugalMatrixHasZeroDiagonal) {
  // Gamma_iii = 1/2 dA_ii/dq_i = 0: a joint's own speed exerts no torque on itself...
  // only because A_ii does not depend on q_i in a serial chain.
  const DynamicModel dm = rigid_model();
  for (const auto& q : random_configurations(default_model(), 50, 85))
    EXPECT_LT(factorised_coriolis(dm, q).C_centrifugal.diagonal().cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Dynamics, RegressorTimesParametersIsNewtonEuler) {
  for (double box : {0.0, 0.5}) {
    const DynamicModel dm = perturbed_model(rigid_model(), random_relative_error(box, 86));
    for (const MotionState& s : random_motion(200, 87))
      EXPECT_LT(rel(regressor(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2) * parameter_vector(dm),
                    inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2)),
                1e-12);
  }
}

TEST(Dynamics, ParameterVectorRoundTrips) {
  const DynamicModel dm = dynamic_model(default_model());
  const ParameterVector chi = parameter_vector(dm);
  EXPECT_EQ(parameter_vector(with_parameters(dm, chi)), chi);
  EXPECT_EQ(chi[11], 17.4);  // link 2 mass
  EXPECT_EQ(parameter_name(11), "link 2 m");
  EXPECT_EQ(parameter_name(65), "link 6 Ia");
}

TEST(Dynamics, ForwardDynamicsInvertsInverseDynamics) {
  const DynamicModel dm = dynamic_model(default_model());
  for (const MotionState& s : random_motion(300, 90)) {
    const JointVector tau = inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2);
    EXPECT_LT(max_abs_difference(forward_dynamics(dm, s.q_rad, s.qd_rad_s, tau), s.qdd_rad_s2),
              1e-9);
  }
}

TEST(Dynamics, ToolWrenchEntersAsJacobianTranspose) {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics.tool_length_m = 0.15;
  const auto qs = random_configurations(default_model(), 100, 93);
  const auto F = random_vectors(100, 20.0, 94);
  for (int n = 0; n < 100; ++n) {
    const JointVector qd = JointVector::Constant(0.3), qdd = JointVector::Constant(-0.2);
    const JointVector diff =
        inverse_dynamics(dm, qs[n], qd, qdd, F[n]) - inverse_dynamics(dm, qs[n], qd, qdd);
    EXPECT_LT(
        (diff - geometric_jacobian(dm.kinematics, qs[n]).transpose() * F[n]).cwiseAbs().maxCoeff(),
        1e-12);
    // and forward dynamics subtracts it
    const JointVector tau = inverse_dynamics(dm, qs[n], qd, qdd, F[n]);
    EXPECT_LT((forward_dynamics(dm, qs[n], qd, tau, F[n]) - qdd).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Dynamics, FreeMotionUnderGravityConservesEnergy) {
  // RK4 at 0.1 ms for 1 s from a state away from the limits, torques and friction off.
  const DynamicModel dm = rigid_model();
  JointVector q = (JointVector() << 0.2, -0.8, 1.1, 0.4, 0.7, -0.3).finished();
  JointVector qd = (JointVector() << 0.5, -0.3, 0.4, 1.0, -0.8, 0.6).finished();
  const double E0 = mechanical_energy(dm, q, qd).total_J();
  const double dt = 1e-4;
  auto f = [&](const JointVector& x, const JointVector& v) {
    return forward_dynamics(dm, x, v, JointVector::Zero());
  };
  double worst = 0;
  for (int step = 0; step < 10000; ++step) {
    const JointVector k1v = f(q, qd), k1x = qd;
    const JointVector k2v = f(q + 0.5 * dt * k1x, qd + 0.5 * dt * k1v), k2x = qd + 0.5 * dt * k1v;
    const JointVector k3v = f(q + 0.5 * dt * k2x, qd + 0.5 * dt * k2v), k3x = qd + 0.5 * dt * k2v;
    const JointVector k4v = f(q + dt * k3x, qd + dt * k3v), k4x = qd + dt * k3v;
    q += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    worst = std::max(worst, std::abs(mechanical_energy(dm, q, qd).total_J() - E0));
  }
  EXPECT_LT(worst, 1e-8 * std::max(1.0, std::abs(E0)));
  // ...and the motion was not trivial.
  EXPECT_GT(qd.norm(), 0.1);
}

TEST(Dynamics, ModelErrorScalesEveryInertialParameter) {
  const DynamicModel truth = dynamic_model(default_model());
  const DynamicModel est = scaled_model(truth, 1.0);  // "100 % model error"
  EXPECT_LT((parameter_vector(est) - 2 * parameter_vector(truth)).cwiseAbs().maxCoeff(), 1e-15);
  const JointVector q = (JointVector() << 0.1, -0.5, 0.9, 0.3, -0.6, 1.2).finished();
  EXPECT_LT((joint_space_inertia(est, q) - 2 * joint_space_inertia(truth, q)).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_LT((gravity_torque(est, q) - 2 * gravity_torque(truth, q)).cwiseAbs().maxCoeff(), 1e-12);
  // Friction is not part of the estimate's error.
  EXPECT_EQ(est.friction[1].viscous_N_m_s_rad, truth.friction[1].viscous_N_m_s_rad);
  EXPECT_THROW(scaled_model(truth, -1.0), std::invalid_argument);
  EXPECT_THROW(scaled_model(truth, std::nan("")), std::invalid_argument);
}

TEST(Dynamics, RandomParameterErrorIsSeededAndInsideTheBox) {
  const ParameterVector a = random_relative_error(0.1, 5), b = random_relative_error(0.1, 5);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, random_relative_error(0.1, 6));
  EXPECT_LE(a.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_GT(a.cwiseAbs().maxCoeff(), 0.05);
}

TEST(Dynamics, FrictionIsLinkSideCoulombViscousAndStribeck) {
  const Model& m = default_model();
  const DynamicModel dm = dynamic_model(m);
  // Link side from motor side: B G^2 and Tc |G| (SPEC.md).
  const double G = m.joints[0].motor.gear_ratio;
  EXPECT_DOUBLE_EQ(dm.friction[0].viscous_N_m_s_rad, 1.48e-3 * G * G);
  EXPECT_DOUBLE_EQ(dm.friction[0].coulomb_positive_N_m, 0.395 * std::abs(G));
  JointFriction f;
  f.coulomb_positive_N_m = 2;
  f.coulomb_negative_N_m = 3;
  f.viscous_N_m_s_rad = 0.5;
  f.stribeck_N_m = 1;
  f.stribeck_velocity_rad_s = 0.1;
  f.stribeck_exponent = 2;
  EXPECT_DOUBLE_EQ(joint_friction_torque(f, 0.2, FrictionSign::exact, 1e-3),
                   2 + 0.1 + std::exp(-4));
  EXPECT_DOUBLE_EQ(joint_friction_torque(f, -0.2, FrictionSign::exact, 1e-3),
                   -3 - 0.1 - std::exp(-4));
  EXPECT_EQ(joint_friction_torque(f, 0.0, FrictionSign::exact, 1e-3), 0.0);
  // The smooth sign is continuous through zero and equals the exact one away from it.
  EXPECT_EQ(joint_friction_torque(f, 0.0, FrictionSign::smooth, 1e-3), 0.0);
  EXPECT_NEAR(joint_friction_torque(f, 0.2, FrictionSign::smooth, 1e-3),
              joint_friction_torque(f, 0.2, FrictionSign::exact, 1e-3), 1e-12);
  EXPECT_LT(std::abs(joint_friction_torque(f, 1e-6, FrictionSign::smooth, 1e-3)), 0.01);
  // Switched off: zero.
  DynamicModel off = dm;
  off.options.include_friction = false;
  EXPECT_EQ(friction_torque(off, JointVector::Constant(1.0)), JointVector::Zero());
}

TEST(Dynamics, RotorInertiaSwitchAddsJmG2OnTheDiagonal) {
  DynamicModel with = rigid_model(), without = rigid_model();
  without.options.include_rotor_inertia = false;
  const JointVector q = (JointVector() << 0.1, -0.5, 0.9, 0.3, -0.6, 1.2).finished();
  const Matrix6 d = joint_space_inertia(with, q) - joint_space_inertia(without, q);
  const Model& m = default_model();
  for (int i = 0; i < kDof; ++i)
    EXPECT_DOUBLE_EQ(d(i, i),
                     m.joints[i].motor.inertia_kg_m2 * std::pow(m.joints[i].motor.gear_ratio, 2));
  EXPECT_EQ((d - Matrix6(d.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Dynamics, OperationalSpaceInertiaInvertsTheMobility) {
  const DynamicModel dm = rigid_model();
  const JointVector q = (JointVector() << 0.1, -0.5, 0.9, 0.3, -0.6, 1.2).finished();
  const OperationalSpace os = operational_space(dm, q);
  ASSERT_FALSE(os.singular);
  const Matrix6 J = geometric_jacobian(dm.kinematics, q);
  const Matrix6 mobility = J * joint_space_inertia(dm, q).inverse() * J.transpose();
  EXPECT_LT((os.Lambda * mobility - Matrix6::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((J * os.J_bar - Matrix6::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(operational_space(dm, qz()).singular);
}

TEST(Dynamics, NonFiniteStatesAreRejected) {
  const DynamicModel dm = dynamic_model(default_model());
  JointVector bad = JointVector::Zero();
  bad[2] = std::nan("");
  const JointVector z = JointVector::Zero();
  EXPECT_THROW(inverse_dynamics(dm, bad, z, z), std::invalid_argument);
  EXPECT_THROW(inverse_dynamics(dm, z, bad, z), std::invalid_argument);
  EXPECT_THROW(inverse_dynamics(dm, z, z, bad), std::invalid_argument);
  EXPECT_THROW(joint_space_inertia(dm, bad), std::invalid_argument);
  EXPECT_THROW(coriolis_matrix(dm, z, bad), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(dm, z, z, bad), std::invalid_argument);
  EXPECT_THROW(regressor(dm, z, z, bad), std::invalid_argument);
  bad[2] = INFINITY;
  EXPECT_THROW(gravity_torque(dm, bad), std::invalid_argument);
}

TEST(Dynamics, HeavyPointMassFarFromTheOriginIsPhysical) {
  // Round-off of the parallel-axis shift must not reject a valid point mass.
  DynamicModel dm = dynamic_model(default_model());
  for (int n = 0; n < 200; ++n) {
    LinkInertia point;
    point.mass_kg = 100 + 2 * n;
    point.com_m = Eigen::Vector3d(4.9 * std::sin(n), -4.7 * std::cos(3 * n), 4.8 * std::sin(7 * n));
    dm.links[2] = standard_parameters(point);
    EXPECT_NO_THROW(validate_physical_consistency(dm)) << n;
  }
}

TEST(Dynamics, PhysicallyImpossibleParametersAreRejected) {
  const DynamicModel truth = dynamic_model(default_model());
  EXPECT_NO_THROW(validate_physical_consistency(truth));
  ParameterVector delta = ParameterVector::Zero();
  delta[11] = -2;  // link 2 mass -> -17.4
  try {
    validate_physical_consistency(perturbed_model(truth, delta));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("link 2"), std::string::npos) << e.what();
  }
  delta.setZero();
  delta[11 + 4] = -1.5;  // link 2 Ixx about O negative beyond the parallel-axis part
  EXPECT_THROW(validate_physical_consistency(perturbed_model(truth, delta)), std::invalid_argument);
}

// --- Numerical edge cases (issue 9): every corner of the joint-limit box. Oracles: Newton-Euler
// with unit accelerations and Eigen's eigen-solver for A(q).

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

}  // namespace
}  // namespace puma
