// The rigorous simulation bound of cross_check.hpp on a short run of the thesis experiments
// (the simulated error must never exceed it, and it must not be vacuous), its ingredients
// against quadrature and sampling, the affine matrix families against the library's
// inertia and Coriolis matrices, and Ipopt's lifted problem against NLopt on real states.
#include <gtest/gtest.h>

#include <cmath>

#include "cross_check.hpp"
#include "ipopt_confirm.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/scenario/scenario.hpp"
#include "search.hpp"
#include "states.hpp"

namespace puma::worst_case {
namespace {

struct Loaded {
  Experiment e;
  ResidualSetup s;
  std::vector<ArmState> samples;
};

Loaded load(const std::string& name, double t_end) {
  Loaded out;
  const Scenario sc = load_scenario_file(std::string(WORST_CASE_SCENARIOS) + "/" + name + ".json");
  out.e = make_experiment(sc);
  out.s.truth = out.e.truth;
  out.s.free_joints = out.e.plant.free_joints;
  out.s.active = nonzero_parameters(out.e.truth);
  if (sc.controller.type == "passive_pid") {
    out.s.law = PositionLaw::passive;
    out.s.K_D = Eigen::Map<const Eigen::VectorXd>(
        sc.controller.gains.K_D.data(), static_cast<Eigen::Index>(sc.controller.gains.K_D.size()));
  }
  out.samples = trajectory_states(out.e.truth.kinematics, out.s.free_joints, *out.e.reference,
                                  out.e.initial_state.q_rad, t_end, 0.05);
  return out;
}

// A 100 % error with alternating signs, pulled back inside A_hat >= 0.1 A at the start state.
ParameterVector big_error(const Loaded& u) {
  const ResidualAtState r(u.s, u.samples.front());
  Eigen::VectorXd d(r.dimension());
  for (int k = 0; k < r.dimension(); ++k) d(k) = (k % 3 == 0 ? -1.0 : 1.0) * 0.9;
  d *= pull_back_to_constraint(r, d, 0.3);
  return full_delta(u.s, d);
}

void expect_within_rigorous_bound(const std::string& name, double t_end, double min_ratio) {
  const Loaded u = load(name, t_end);
  CrossCheckOptions o;
  o.log_interval_s = 5e-4;
  const CrossCheck c = simulate_worst_case(u.e, u.s, big_error(u), u.samples, 0, t_end, o);
  ASSERT_EQ(c.status, "completed");
  EXPECT_TRUE(c.rigorous);
  EXPECT_TRUE(c.within_rigorous_bound);
  double worst = 0;
  for (std::size_t i = 0; i < c.max_abs_error.size(); ++i) {
    EXPECT_LE(c.max_abs_error[i], c.rigorous_bound[i] * (1 + kBoundMargin)) << name << " row " << i;
    worst = std::max(worst, c.ratio_to_bound[i]);
  }
  // Not vacuous: the largest row uses a sizeable part of its bound.
  EXPECT_GT(worst, min_ratio) << name;
  if (u.s.law == PositionLaw::dnl) {
    EXPECT_LT(c.identity_residual, 1e-9);  // e_dd + K_v e_d + K_p e = f at every sample
  } else {
    EXPECT_TRUE(c.comparison_holds);
    EXPECT_GT(c.rho_max, 0.2 * c.rho_bar_max);
  }
}

TEST(WorstCaseCrossCheck, SimulatedDnlErrorNeverExceedsTheRigorousBoundPlanar) {
  EXPECT_NO_FATAL_FAILURE(expect_within_rigorous_bound("planar_dnl_case1", 0.6, 0.5));
}

TEST(WorstCaseCrossCheck, SimulatedDnlErrorNeverExceedsTheRigorousBoundSphere) {
  // The compliance frame rotates: the frame-rotation term is exercised.
  EXPECT_NO_FATAL_FAILURE(expect_within_rigorous_bound("sphere_dnl_case1", 0.4, 0.5));
}

TEST(WorstCaseCrossCheck, SimulatedPassiveErrorNeverExceedsTheComparisonLemmaBound) {
  EXPECT_NO_FATAL_FAILURE(expect_within_rigorous_bound("planar_passive_case1", 0.6, 0.05));
}

// ||t h||_1 by an independent trapezoid rule, and the homogeneous peaks by sampling.
TEST(WorstCaseCrossCheck, ImpulseMomentAndHomogeneousPeaksMatchSampling) {
  for (const auto& [Kp, Kv] :
       {std::pair{25000.0, 158.0}, std::pair{100.0, 30.0}, std::pair{100.0, 20.0}}) {
    const double s = Kv / 2, d = Kp - s * s;
    auto h = [&](double t) {
      if (d > 0) return std::exp(-s * t) * std::sin(std::sqrt(d) * t) / std::sqrt(d);
      if (d == 0) return t * std::exp(-s * t);
      return (std::exp(-(s - std::sqrt(-d)) * t) - std::exp(-(s + std::sqrt(-d)) * t)) /
             (2 * std::sqrt(-d));
    };
    auto hd = [&](double t) {  // h_dot by a central difference
      return (h(t + 1e-8) - h(std::max(0.0, t - 1e-8))) / (t > 1e-8 ? 2e-8 : t + 1e-8);
    };
    const double slowest = d >= 0 ? s : s - std::sqrt(-d), dt = 1e-3 / std::sqrt(Kp);
    double moment = 0, peak_pos = 0, peak_rate = 0;
    for (int i_t = 0; i_t * dt < 50.0 / slowest; ++i_t) {
      const double t = i_t * dt;
      moment += 0.5 * dt * (t * std::abs(h(t)) + (t + dt) * std::abs(h(t + dt)));
      peak_pos = std::max(peak_pos, std::abs(hd(t) + Kv * h(t)));
      peak_rate = std::max(peak_rate, std::abs(h(t)));
    }
    EXPECT_NEAR(second_order_impulse_moment(Kp, Kv), moment, 1e-4 * moment) << Kp << " " << Kv;
    double p0 = 0, p1 = 0;
    second_order_homogeneous_peaks(Kp, Kv, p0, p1);
    EXPECT_GE(p0, peak_pos * (1 - 1e-6));  // bounds on the sups, not far above them
    EXPECT_GE(p1, peak_rate * (1 - 1e-6));
    EXPECT_LE(p0, 1.6 * peak_pos);
    EXPECT_LE(p1, 2.5 * peak_rate);
  }
}

TEST(WorstCaseResidual, AffineFamiliesEqualTheLibraryMatricesOfTheEstimate) {
  const Loaded u = load("sphere_passive_case1", 1.0);
  for (PositionLaw law : {PositionLaw::dnl, PositionLaw::passive}) {
    ResidualSetup s = u.s;
    s.law = law;
    const ResidualAtState r(s, u.samples[10]);
    Eigen::VectorXd d(r.dimension());
    for (int k = 0; k < r.dimension(); ++k) d(k) = 0.8 * std::sin(2.3 * k + 0.1);
    const DynamicModel est = estimate_for(s, d);
    const std::vector<int>& fj = s.free_joints;
    const Eigen::MatrixXd A_hat = joint_space_inertia(est, u.samples[10].q_rad)(fj, fj);
    EXPECT_LT((r.inertia_family().at(d) - A_hat).cwiseAbs().maxCoeff(),
              1e-10 * A_hat.cwiseAbs().maxCoeff());
    Eigen::MatrixXd M = law == PositionLaw::dnl
                            ? A_hat
                            : Eigen::MatrixXd(coriolis_matrix(est, u.samples[10].q_rad,
                                                              u.samples[10].qd_rad_s)(fj, fj));
    if (law == PositionLaw::passive) M.diagonal() += s.K_D;
    EXPECT_LT((r.matrix_family().at(d) - M).cwiseAbs().maxCoeff(), 1e-10 * M.cwiseAbs().maxCoeff());
    ASSERT_GT(u.samples[10].qd_rad_s.norm(), 0.01);  // C is exercised
  }
}

// Ipopt on the lifted problem, from NLopt's optimum of a real state (all parameters), reaches a
// KKT point of the ORIGINAL problem that is at least NLopt's value; the original-space
// certificate rejects a non-optimal point.
TEST(WorstCaseSearch, IpoptLiftedProblemConfirmsNloptOnRealStates) {
  const Loaded u = load("planar_dnl_case1", 3.0);
  int active_seen = 0;
  for (double x : {0.5, 1.0}) {
    const ResidualAtState r(u.s, u.samples[30]);
    DeltaSearchOptions o;
    o.box_fraction = x;
    o.isres_evaluations = 100;
    for (int i = 0; i < 3; ++i) {
      const DeltaOptimum opt = maximise_abs(r, i, o);
      const double sign = opt.f > 0 ? 1.0 : -1.0;
      const IpoptConfirmation c = confirm_with_ipopt(r, i, sign, x, 0.1, opt.delta);
      EXPECT_TRUE(c.solved) << c.status << " " << c.failure_reason << " x " << x << " direction "
                            << i;
      EXPECT_GE(sign * c.f, std::abs(opt.f) * (1 - 1e-9));
      EXPECT_LT(c.original.residual, kKktCertified);
      EXPECT_LE(c.original_infeasibility, kFeasibleTolerance);
      active_seen += c.original.constraint_active ? 1 : 0;
      // A point that is not a maximiser: the certificate must fail there.
      Eigen::VectorXd half = 0.5 * opt.delta;
      EXPECT_GT(original_kkt(r, i, sign, x, 0.1, half).residual, 1e-3);
    }
  }
  EXPECT_GT(active_seen, 0) << "the 100 % box must reach the inertia constraint";
}

}  // namespace
}  // namespace puma::worst_case
