// The adaptive Slotine-Li law (2.29)-(2.30) with chi_hat_dot = -Gamma^-1 Y_r^T r
// (lib/puma560/control/adaptive_slotine_li_controller, proofs/adaptive_control.md): the regressor
// Y_r reproduces A q_dd_r + C q_dot_r + g with the Christoffel C of lib/puma560/dynamics/coriolis;
// with an exact regressor (no friction in the plant) V = 1/2 r^T A r + 1/2 chi~^T Gamma chi~
// never increases; on the thesis' 100 % model error the tracking error converges.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "support/adaptive_run.hpp"

#include "puma560/control/adaptive_slotine_li_controller.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"

namespace puma {
namespace {

using puma::testing::frictionless_robot;

TEST(AdaptiveSlotineLi, RegressorIsAqddrPlusChristoffelCqdrPlusG) {
  const DynamicModel dm = frictionless_robot();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int s = 0; s < 20; ++s) {
    JointVector q, qd, qd_r, qdd_r;
    for (int j = 0; j < kDof; ++j) {
      q[j] = U(rng);
      qd[j] = U(rng);
      qd_r[j] = U(rng);
      qdd_r[j] = U(rng);
    }
    const JointVector expected = joint_space_inertia(dm, q) * qdd_r +
                                 coriolis_matrix(dm, q, qd) * qd_r + gravity_torque(dm, q);
    const JointVector got = slotine_li_regressor(dm, q, qd, qd_r, qdd_r) * parameter_vector(dm);
    EXPECT_LT((got - expected).norm(), 1e-9 * (1 + expected.norm()));
  }
}

struct AdaptiveRun {
  puma::testing::AdaptiveTrace trace;
  std::vector<double> V = {};  // along the trace
};

AdaptiveRun run(double t_end) {
  const DynamicModel truth = frictionless_robot();
  const auto ref = puma::testing::planar_cosine_reference();
  SlotineLiAdaptiveGains g;
  g.Lambda_1_s = Eigen::Vector3d::Constant(5.0);
  g.K_D_N_m_s_rad = Eigen::Vector3d::Constant(30.0).asDiagonal();
  g.Gamma_inverse = ParameterVector::Constant(20.0);
  const DynamicModel estimate = scaled_model(truth, 1.0);  // the thesis' 100 % model error
  const SlotineLiAdaptiveController c(estimate, kPlanarFreeJoints, ref, g);
  const puma::testing::AdaptiveTrace trace =
      puma::testing::run_adaptive(puma::testing::planar_plant(truth), c, *ref, t_end);
  AdaptiveRun out{.trace = trace};
  for (std::size_t k = 0; k < trace.inputs.size(); ++k) {
    const JointVector r = c.sliding_variable(trace.inputs[k]);
    const ParameterVector& chi_err = trace.chi_error[k];
    out.V.push_back(0.5 * r.dot(joint_space_inertia(truth, trace.inputs[k].q_rad) * r) +
                    0.5 * chi_err.dot(g.Gamma_inverse.cwiseInverse().cwiseProduct(chi_err)));
  }
  return out;
}

TEST(AdaptiveSlotineLi, LyapunovFunctionNeverIncreasesWithAnExactRegressor) {
  const AdaptiveRun r = run(2.0);
  ASSERT_EQ(r.trace.result.summary.status, SimulationStatus::completed)
      << r.trace.result.summary.message;
  EXPECT_LE(puma::testing::worst_increase(r.V), 1e-9 * r.V.front());
  EXPECT_LT(r.V.back(), r.V.front());  // and it does decrease (K_D r^T r > 0 along the run)
}

TEST(AdaptiveSlotineLi, TrackingErrorConvergesUnderTheHundredPercentModelError) {
  const AdaptiveRun r = run(6.0);
  ASSERT_EQ(r.trace.result.summary.status, SimulationStatus::completed)
      << r.trace.result.summary.message;
  const auto [first, last] = puma::testing::first_and_last_second(r.trace);
  EXPECT_LT(last, 0.1 * first) << "first second " << first << " rad, last second " << last
                               << " rad";
}

}  // namespace
}  // namespace puma
