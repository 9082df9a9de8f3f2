// Property-based checks of the dynamics (RapidCheck).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <Eigen/Eigenvalues>

#include "property/generators.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/dynamics/regressor.hpp"

namespace puma {
namespace {

using testing::configuration_in_limits;
using testing::joint_rates;

const DynamicModel& truth() {
  static const DynamicModel dm = dynamic_model(default_model());
  return dm;
}
DynamicModel rigid() {
  DynamicModel dm = truth();
  dm.options.include_friction = false;
  return dm;
}
double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

RC_GTEST_PROP(DynamicsProperties, InertiaIsSymmetricPositiveDefinite, ()) {
  const Matrix6 A = joint_space_inertia(truth(), *configuration_in_limits());
  RC_ASSERT((A - A.transpose()).cwiseAbs().maxCoeff() < 1e-15);
  RC_ASSERT(Eigen::SelfAdjointEigenSolver<Matrix6>(A).eigenvalues().minCoeff() > 0);
}

RC_GTEST_PROP(DynamicsProperties, NewtonEulerAtRestIsGravity, ()) {
  const JointVector q = *configuration_in_limits();
  RC_ASSERT((inverse_dynamics(truth(), q, JointVector::Zero(), JointVector::Zero()) -
             gravity_torque(truth(), q))
                .cwiseAbs()
                .maxCoeff() < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, NewtonEulerIsInertiaCoriolisGravityFriction, ()) {
  const JointVector q = *configuration_in_limits(), qd = *joint_rates(3.0),
                    qdd = *joint_rates(10.0);
  const DynamicModel& dm = truth();
  const JointVector rhs = joint_space_inertia(dm, q) * qdd + coriolis_matrix(dm, q, qd) * qd +
                          gravity_torque(dm, q) + friction_torque(dm, qd);
  RC_ASSERT(rel(inverse_dynamics(dm, q, qd, qdd), rhs) < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, InertiaColumnIsNewtonEulerOfAUnitAcceleration, ()) {
  const JointVector q = *configuration_in_limits();
  const int i = *rc::gen::inRange(0, kDof);
  const DynamicModel dm = rigid();
  RC_ASSERT((inverse_dynamics(dm, q, JointVector::Zero(), JointVector::Unit(i)) -
             gravity_torque(dm, q) - joint_space_inertia(dm, q).col(i))
                .cwiseAbs()
                .maxCoeff() < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, InertiaRateIsCPlusCTransposeAndAdotMinus2CIsSkew, ()) {
  const JointVector q = *configuration_in_limits(), qd = *joint_rates(3.0), x = *joint_rates(1.0);
  const DynamicModel dm = rigid();
  const double h = 1e-6;
  const Matrix6 fd =
      (joint_space_inertia(dm, q + h * qd) - joint_space_inertia(dm, q - h * qd)) / (2 * h);
  const Matrix6 C = coriolis_matrix(dm, q, qd);
  RC_ASSERT((fd - C - C.transpose()).cwiseAbs().maxCoeff() < 1e-6);
  RC_ASSERT(std::abs(x.dot((inertia_time_derivative(dm, q, qd) - 2 * C) * x)) < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, FactorisedFormIsCTimesQdot, ()) {
  const JointVector q = *configuration_in_limits(), qd = *joint_rates(3.0);
  const FactorisedCoriolis f = factorised_coriolis(truth(), q);
  RC_ASSERT(rel(f.B * velocity_products(qd) + f.C_centrifugal * velocity_squares(qd),
                coriolis_matrix(truth(), q, qd) * qd) < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, RegressorTimesParametersIsNewtonEuler, ()) {
  const JointVector q = *configuration_in_limits(), qd = *joint_rates(3.0),
                    qdd = *joint_rates(10.0);
  const DynamicModel dm =
      perturbed_model(rigid(), random_relative_error(0.5, *rc::gen::arbitrary<std::uint32_t>()));
  RC_ASSERT(rel(regressor(dm, q, qd, qdd) * parameter_vector(dm),
                inverse_dynamics(dm, q, qd, qdd)) < 1e-12);
}

RC_GTEST_PROP(DynamicsProperties, ForwardDynamicsInvertsInverseDynamics, ()) {
  const JointVector q = *configuration_in_limits(), qd = *joint_rates(3.0),
                    qdd = *joint_rates(10.0);
  const JointVector tau = inverse_dynamics(truth(), q, qd, qdd);
  RC_ASSERT((forward_dynamics(truth(), q, qd, tau) - qdd).cwiseAbs().maxCoeff() < 1e-8);
}

}  // namespace
}  // namespace puma

namespace puma {
namespace {

// With friction and torques off, free motion under gravity conserves T + V. RK4 at 0.2 ms
// for 0.1 s from a random state: the drift is O(dt^4), far below the bound, while a sign
// error in any term of the dynamics breaks conservation by orders of magnitude more.
RC_GTEST_PROP(DynamicsProperties, FreeMotionUnderGravityConservesEnergy, ()) {
  JointVector q = *testing::configuration_in_limits();
  JointVector qd = *testing::joint_rates(1.5);
  DynamicModel dm = dynamic_model(default_model());
  dm.options.include_friction = false;
  const double dt = 2e-4;
  auto f = [&](const JointVector& x, const JointVector& v) {
    return forward_dynamics(dm, x, v, JointVector::Zero());
  };
  const MechanicalEnergy e0 = mechanical_energy(dm, q, qd);
  double worst = 0, kinetic_max = e0.kinetic_J;
  for (int step = 0; step < 500; ++step) {
    const JointVector k1v = f(q, qd), k1x = qd;
    const JointVector k2x = qd + 0.5 * dt * k1v, k2v = f(q + 0.5 * dt * k1x, k2x);
    const JointVector k3x = qd + 0.5 * dt * k2v, k3v = f(q + 0.5 * dt * k2x, k3x);
    const JointVector k4x = qd + dt * k3v, k4v = f(q + dt * k3x, k4x);
    q += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const MechanicalEnergy e = mechanical_energy(dm, q, qd);
    worst = std::max(worst, std::abs(e.total_J() - e0.total_J()));
    kinetic_max = std::max(kinetic_max, e.kinetic_J);
  }
  // Relative to the largest kinetic energy (the potential's zero is arbitrary).
  RC_ASSERT(worst <= 1e-8 * std::max(kinetic_max, 1e-3));
}

}  // namespace
}  // namespace puma
