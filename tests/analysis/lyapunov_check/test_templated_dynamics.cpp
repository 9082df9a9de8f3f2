// The templated dynamics (double) against lib/puma560/dynamics at random states: A(q) (CRBA), g(q)
// (Newton-Euler), the Christoffel symbols (lib's momentum-gradient construction), and the
// Slotine-Li regressor against A a + C v + g.
#include <gtest/gtest.h>

#include <random>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/model/model.hpp"
#include "slotine_li.hpp"
#include "templated_dynamics.hpp"

namespace {

using namespace puma;
using namespace puma::lyapunov;

struct Fixture {
  Model model = default_model();
  DynamicModel dm = dynamic_model(model);
};

JointVector random_q(const Model& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  JointVector q;
  for (int k = 0; k < 6; ++k)
    q[k] = m.lower_limits_rad()[k] + (m.upper_limits_rad()[k] - m.lower_limits_rad()[k]) * u(rng);
  return q;
}

Vec6<double> arr(const JointVector& q) {
  Vec6<double> a;
  for (int k = 0; k < 6; ++k) a[k] = q[k];
  return a;
}

TEST(TemplatedDynamics, InertiaGravityAndChristoffelMatchTheLibraryTo1e12) {
  const Fixture f;
  std::mt19937_64 rng(7);
  for (int n = 0; n < 300; ++n) {
    const JointVector q = random_q(f.model, rng);
    const InertiaWithGradient<double> ag = inertia_with_gradient(f.dm, arr(q));
    const Matrix6 A = joint_space_inertia(f.dm, q);
    const JointVector g = gravity_torque(f.dm, q);
    const Vec6<double> gt = gravity_vector(f.dm, arr(q));
    const auto G = christoffel_from_gradient(ag.dA);
    const auto Gl = christoffel_symbols(f.dm, q);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(gt[i], g[i], 1e-12 * g.cwiseAbs().maxCoeff());
      for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(ag.A[i][j], A(i, j), 1e-12 * A.cwiseAbs().maxCoeff());
        for (int k = 0; k < 6; ++k)
          EXPECT_NEAR(G[k][i][j], Gl[k](i, j), 1e-12 * (1 + std::abs(Gl[k](i, j))));
      }
    }
  }
}

TEST(TemplatedDynamics, GradientMatchesCentralDifferences) {
  const Fixture f;
  std::mt19937_64 rng(8);
  const JointVector q = random_q(f.model, rng);
  const InertiaWithGradient<double> ag = inertia_with_gradient(f.dm, arr(q));
  const double h = 1e-5;
  for (int k = 0; k < 6; ++k) {
    JointVector qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const Matrix6 d = (joint_space_inertia(f.dm, qp) - joint_space_inertia(f.dm, qm)) / (2 * h);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(ag.dA[k][i][j], d(i, j), 1e-8);
  }
}

TEST(TemplatedDynamics, InertiaAndGravityDoNotDependOnJoints1And6) {
  const Fixture f;
  std::mt19937_64 rng(9);
  for (int n = 0; n < 50; ++n) {
    JointVector q = random_q(f.model, rng), q2 = q;
    q2[0] += 1.3;
    q2[5] -= 2.1;
    EXPECT_LT((joint_space_inertia(f.dm, q) - joint_space_inertia(f.dm, q2)).cwiseAbs().maxCoeff(),
              1e-13);
    EXPECT_LT((gravity_torque(f.dm, q) - gravity_torque(f.dm, q2)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(SlotineLiRegressor, ReproducesInertiaCoriolisAndGravityTerms) {
  const Fixture f;
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-2, 2);
  const ParameterVector chi = parameter_vector(f.dm);
  for (int n = 0; n < 50; ++n) {
    const JointVector q = random_q(f.model, rng);
    JointVector qd, v, a;
    for (int k = 0; k < 6; ++k) {
      qd[k] = u(rng);
      v[k] = u(rng);
      a[k] = u(rng);
    }
    const JointVector direct = joint_space_inertia(f.dm, q) * a + coriolis_matrix(f.dm, q, qd) * v +
                               gravity_torque(f.dm, q);
    const JointVector viaY = slotine_li_regressor(f.dm, q, qd, v, a) * chi;
    EXPECT_LT((direct - viaY).norm(), 1e-10 * (1 + direct.norm()));
  }
}

}  // namespace
