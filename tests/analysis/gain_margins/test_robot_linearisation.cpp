// The linearisation of the implemented controller and plant (robot_linearisation.hpp) against
// closed forms: the DNL free-motion loop is s^2 + K_v s + K_p on every coordinate, the passive
// one has the rates Lambda and eig(A^-1 K_D) (proofs/hybrid_control.md section 4); the contact
// equilibrium of an exact model has F = F^d, z = -F^d / K_fi, bracket 0; the force-gain
// substitution equals a new linearisation; the 3-D DNL with (S J_c)^+ is unstable (mu < 0).
#include <cmath>
#include <complex>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "confirmation.hpp"
#include "force_gain_scaling.hpp"
#include "linear_loop.hpp"
#include "puma560/scenario/scenario.hpp"
#include "robot_linearisation.hpp"
#include "sweep.hpp"

using namespace puma;
using namespace puma::gain_margins;

namespace {

const Experiment& experiment(const std::string& name) {
  static std::map<std::string, Experiment> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache
             .emplace(name, make_experiment(load_scenario_file(std::string(PUMA_SOURCE_DIR) +
                                                               "/scenarios/" + name)))
             .first;
  }
  return it->second;
}

double nearest(const std::vector<std::complex<double>>& v, std::complex<double> x) {
  double best = 1e300;
  for (const auto& l : v) best = std::min(best, std::abs(l - x));
  return best;
}

// The linearised free-motion position loop of the exact-model experiment `e` at its task
// point `point` (k_e = 2000 N/m), and the poles of its closed loop.
struct FreeMotionPoles {
  PositionLoopLinearisation P;
  Stability poles;
};

FreeMotionPoles free_motion_poles(const Experiment& e, int point) {
  const double t0 = task_point_time_s(e, point);
  const OperatingSetup s = make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate);
  const PositionLoopLinearisation P = linearise_position_loop(e, t0, e.estimate, s.q_guess_rad);
  return {P, stability_of_matrix(P.closed_loop(0), 0)};
}

}  // namespace

TEST(RobotLinearisation, DnlFreeMotionPolesAreTheRootsOfS2PlusKvSPlusKp) {
  const Stability st = free_motion_poles(experiment("planar_dnl_case1.json"), 1).poles;
  const std::complex<double> root(-79, std::sqrt(25000 - 79.0 * 79.0));
  ASSERT_EQ(st.eigenvalues.size(), 6u);
  for (const auto& l : st.eigenvalues)
    EXPECT_LT(std::min(std::abs(l - root), std::abs(l - std::conj(root))), 1e-3) << l;
}

TEST(RobotLinearisation, PassiveFreeMotionRatesAreLambdaAndTheEigenvaluesOfAinvKD) {
  const Experiment& e = experiment("planar_passive_case1.json");
  const auto [P, st] = free_motion_poles(e, 0);
  // A r' + K_D r = 0 and e' + Lambda e = r: rates -Lambda (= -100, three times) and eig(-A^-1 K_D).
  const Eigen::VectorXd KD =
      Eigen::Map<const Eigen::VectorXd>(e.scenario.controller.gains.K_D.data(), 3);
  const Eigen::MatrixXd M = P.A_free.llt().solve(Eigen::MatrixXd(KD.asDiagonal()));
  const Eigen::VectorXcd ev = M.eigenvalues();
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(nearest(st.eigenvalues, -ev[i]), 1e-4 * std::abs(ev[i])) << ev[i];
  int at_lambda = 0;
  for (const auto& l : st.eigenvalues) at_lambda += std::abs(l + 100.0) < 1e-3 ? 1 : 0;
  EXPECT_EQ(at_lambda, 3);
}

TEST(RobotLinearisation, ExactModelEquilibriumHasZeroBracketAndTheIntegralAtMinusFdOverKfi) {
  const Experiment& e = experiment("planar_dnl_case1.json");
  const OperatingSetup s =
      make_operating_setup(e, task_point_time_s(e, 0), 2000, ForceLoopGains{}, e.estimate);
  const RobotLinearisation L = linearise(s);
  EXPECT_NEAR(L.equilibrium.force_N, 10, 1e-8);
  EXPECT_NEAR(L.equilibrium.z_N_s, -0.1, 1e-8);
  EXPECT_NEAR(L.equilibrium.bracket_N, 0, 1e-7);
  // z' = F^d - k_e delta: C_z is -k_e J_n on the angles, 0 on the rates; the bracket's z gain is
  // K_fi.
  EXPECT_NEAR(L.loop.k_z, 100, 1e-6);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(L.loop.C_z(j), -2000 * L.J_n(j), 1e-4 * 2000 * L.J_n.norm());
    EXPECT_NEAR(L.loop.C_z(3 + j), 0, 1e-6);
    EXPECT_NEAR(L.loop.C_u(3 + j), -500 * L.J_n(j), 1e-3);  // -K_fv x_n'
  }
  // proofs/hybrid_control.md section 7: planar mobility 0.03-0.037 /kg.
  EXPECT_GT(L.mobility_per_kg, 0.025);
  EXPECT_LT(L.mobility_per_kg, 0.04);
}

TEST(RobotLinearisation, ForceGainSubstitutionEqualsANewLinearisation) {
  const Experiment& e = experiment("planar_dnl_case1.json");
  const double t0 = task_point_time_s(e, 1);
  const RobotLinearisation L =
      linearise(make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate));
  const ForceLoopGains other{40, 120, 300, 10};
  const RobotLinearisation M = linearise(make_operating_setup(e, t0, 2000, other, e.estimate));
  const ForceLoopModel sub = with_force_gains(L.loop, L.J_n, other);
  EXPECT_LT((sub.C_u - M.loop.C_u).norm(), 1e-5 * M.loop.C_u.norm());
  EXPECT_NEAR(sub.k_z, M.loop.k_z, 1e-6);
  EXPECT_LT((sub.K_pos - M.loop.K_pos).norm(), 1e-5 * M.loop.K_pos.norm());
}

TEST(RobotLinearisation, SphereDnlWithTheEuclideanInverseIsUnstableAndTheWeightedOneStable) {
  // The old sphere placement (issue 17), where the Euclidean mobility is negative.
  const Experiment& e = experiment("variants/sphere_dnl_case1_old_placement.json");
  const double t0 = task_point_time_s(e, 0);
  const RobotLinearisation L =
      linearise(make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate));
  EXPECT_LT(L.mobility_per_kg, 0);  // the thesis' (S J_c)^+: negative mobility
  const Stability s = stability(continuous_open_loop(L.loop));
  EXPECT_FALSE(s.stable);
  const Experiment& w = experiment("variants/sphere_dnl_case1_inertia_weighted.json");
  const RobotLinearisation W =
      linearise(make_operating_setup(w, t0, 2000, ForceLoopGains{}, w.estimate));
  EXPECT_TRUE(stability(continuous_open_loop(W.loop)).stable);
}

// The reference sphere placement keeps the Euclidean mobility positive (issue 17): the same
// linearisation of the thesis' (S J_c)^+ law at its contact point is stable.
TEST(RobotLinearisation, SphereDnlAtTheReferencePlacementIsStable) {
  const Experiment& e = experiment("sphere_dnl_case1.json");
  const double t0 = task_point_time_s(e, 0);
  const RobotLinearisation L =
      linearise(make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate));
  EXPECT_GT(L.mobility_per_kg, 0.2 / L.Lambda_nn_kg);  // the placement's margin
  EXPECT_TRUE(stability(continuous_open_loop(L.loop)).stable);
}

// The full robot simulation with a sampled controller on both sides of the sampled boundary of
// the planar DNL loop (T_s = 2 ms): the linearisation's verdict is the simulation's.
TEST(Confirmation, FullRobotRunsAgreeWithTheSampledBoundary) {
  const Experiment& e = experiment("planar_dnl_case1.json");
  const double t0 = task_point_time_s(e, 0);
  const double T = 2e-3;
  auto stable = [&](double k) {
    return stability(
               sampled_open_loop(
                   linearise(make_operating_setup(e, t0, k, ForceLoopGains{}, e.estimate)).loop, T))
        .stable;
  };
  double a = 2000, b = 1e6;
  ASSERT_TRUE(stable(a));
  ASSERT_FALSE(stable(b));
  for (int i = 0; i < 10; ++i) {
    const double m = std::sqrt(a * b);
    (stable(m) ? a : b) = m;
  }
  ConfirmationOptions o;
  o.duration_s = 0.6;
  const ConfirmationRun in = confirm(e, t0, a * 0.7, T, e.estimate, o);
  const ConfirmationRun out = confirm(e, t0, b * 1.4, T, e.estimate, o);
  EXPECT_TRUE(in.predicted_stable);
  EXPECT_TRUE(in.simulated_stable) << in.fitted_growth_rate_s << " " << in.status;
  EXPECT_FALSE(out.predicted_stable);
  EXPECT_FALSE(out.simulated_stable) << out.fitted_growth_rate_s << " " << out.status;
  EXPECT_NEAR(out.fitted_growth_rate_s, out.predicted_growth_rate_s,
              0.3 * out.predicted_growth_rate_s);
}

TEST(Confirmation, EnvelopeGrowthRateOfADampedSineIsItsDecay) {
  std::vector<double> t, y;
  for (int i = 0; i < 3000; ++i) {
    t.push_back(i * 1e-3);
    y.push_back(std::exp(-2.0 * t.back()) * std::sin(60 * t.back()));
  }
  EXPECT_NEAR(envelope_growth_rate(t, y, 0.05, 1.0), -2.0, 0.1);
}
