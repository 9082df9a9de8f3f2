// The checks must be able to fail: a Coriolis matrix with the right C qd but not
// Christoffel-consistent breaks the skew-symmetry check; flipping the sign of the damping in
// the applied torque (halving K_D) breaks the V_dot check and the envelope; the unmodified law
// passes both.
#include <gtest/gtest.h>

#include "passive_runs.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/model/model.hpp"
#include "puma560/scenario/scenario.hpp"
#include "skew_check.hpp"
#include "templated_dynamics.hpp"

namespace {

using namespace puma;
using namespace puma::lyapunov;

// C'_ij = sum_k (dA_ij/dq_k - 1/2 dA_jk/dq_i) qd_k: C' qd = C qd, but A_dot - 2C' is not skew.
Matrix6 wrong_coriolis(const DynamicModel& dm, const JointVector& q, const JointVector& qd) {
  Vec6<double> qa;
  for (int k = 0; k < 6; ++k) qa[k] = q[k];
  const auto dA = inertia_with_gradient(dm, qa).dA;
  Matrix6 C = Matrix6::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) C(i, j) += (dA[k][i][j] - 0.5 * dA[i][j][k]) * qd[k];
  return C;
}

TEST(Detectors, SkewCheckFlagsANonChristoffelCoriolisMatrix) {
  const Model& model = default_model();
  const DynamicModel dm = dynamic_model(model);
  const JointVector q =
      (model.lower_limits_rad() + model.upper_limits_rad()) / 2 + JointVector::Constant(0.3);
  const JointVector qd = JointVector::LinSpaced(6, -1, 1.5);
  // Same velocity term as the library's C (so only the skew test can tell them apart).
  EXPECT_LT((wrong_coriolis(dm, q, qd) * qd - coriolis_matrix(dm, q, qd) * qd).norm(), 1e-10);
  const SkewCheckResult good =
      skew_check(dm, model.lower_limits_rad(), model.upper_limits_rad(), 3, 2000, 1, 2);
  const SkewCheckResult bad = skew_check(dm, model.lower_limits_rad(), model.upper_limits_rad(), 3,
                                         2000, 1, 2, &wrong_coriolis);
  EXPECT_EQ(good.violations, 0);
  EXPECT_LT(good.worst_relative, 1e-12);
  EXPECT_GT(bad.violations, 1000);
  EXPECT_GT(bad.worst_relative, 1e-2);
}

Experiment planar_case2() {
  const std::string dir = std::string(PUMA_SOURCE_DIR) + "/scenarios";
  return make_experiment(load_scenario_file(dir + "/planar_passive_case2.json"), dir);
}

TEST(Detectors, VdotCheckPassesTheLawAndFlagsAWrongDampingGain) {
  const Experiment e = planar_case2();  // 100 % model error: r is not zero
  RunCheckSettings s;
  s.end_time_s = 0.4;
  s.identity_samples = 20;
  const RunCheck good = check_passive_run(e, s);
  EXPECT_EQ(good.status, "completed");
  EXPECT_GT(good.vdot_checked, 350);
  EXPECT_EQ(good.vdot_violations, 0);
  EXPECT_EQ(good.envelope_violations, 0);
  EXPECT_EQ(good.identity_violations, 0);
  EXPECT_LT(good.identity_worst_relative, 1e-10);

  const std::vector<double>& kd = e.scenario.controller.gains.K_D;
  const std::vector<int> fj = e.plant.free_joints;
  s.perturbation = [kd, fj](const ControllerInput&, const HybridEvaluation& ev) {
    JointVector p = JointVector::Zero();
    for (std::size_t i = 0; i < fj.size(); ++i)
      p[fj[i]] = 0.5 * kd[i] * ev.r_rad_s[static_cast<Eigen::Index>(i)];
    return p;  // Gamma_p - K_D r + K_D r / 2: the law damps with K_D / 2, V_dot = -r^T K_D r / 2 +
               // ...
    // (a flipped sign, + 2 K_D r, diverges within 5 ms: too few samples to differentiate)
  };
  const RunCheck bad = check_passive_run(e, s);
  EXPECT_GT(bad.vdot_violations, 100)
      << bad.status << " " << bad.end_time_s << " checked " << bad.vdot_checked << " excl "
      << bad.vdot_excluded << " env " << bad.envelope_checked << " worst "
      << bad.vdot_worst_relative << " maxr " << bad.free.max_r;
  EXPECT_GT(bad.violations_total, 0);
  ASSERT_FALSE(bad.violations.empty());
  EXPECT_EQ(bad.violations.front().check, "vdot");
  EXPECT_GT(bad.violations.front().t_s, 0);
}

}  // namespace
