// The searches of search.hpp against brute force (a 2-parameter toy version of the real
// residual on a grid; all vertices of a frozen linear problem), NLopt against Ipopt on a toy
// where the inertia constraint is active, and the impulse-response bound of cross_check.hpp
// against quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "cross_check.hpp"
#include "ipopt_confirm.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/plant.hpp"
#include "search.hpp"
#include "support/robot_with_tool.hpp"

namespace puma::worst_case {
namespace {

using puma::testing::robot_with_tool;

ArmState planar_state(const DynamicModel& dm) {
  JointVector q, qd, qdd;
  q << 0, -0.9, 2.4, 0, 0.5, 0;
  qd << 0, 0.7, -1.1, 0, 0.4, 0;
  qdd << 0, 2.0, 3.0, 0, -1.5, 0;
  const ReferenceSample ref =
      ConstantPoseReference(ControlSpace::planar, forward_kinematics(dm.kinematics, q)).sample(0);
  return arm_state(dm.kinematics, kPlanarFreeJoints, ControlSpace::planar, ref, q, qd, qdd);
}

constexpr int kLink2Hx = 11 + 1, kLink2Izz = 11 + 9, kLink2Ia = 11 + 10, kLink3M = 22;

struct Grid {
  double best = -1;
  Eigen::Vector2d at;
};

Grid brute_force(const ResidualAtState& r, int i, double x, double alpha, int n) {
  Grid g;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const Eigen::Vector2d d(-x + 2 * x * a / n, -x + 2 * x * b / n);
      if (r.inertia_ratio(d, nullptr) < alpha) continue;
      const double v = std::abs(r.component(i, d, nullptr));
      if (v > g.best) {
        g.best = v;
        g.at = d;
      }
    }
  return g;
}

void expect_search_matches_grid(PositionLaw law, std::vector<int> active, double x, double alpha) {
  const DynamicModel dm = robot_with_tool();
  ResidualSetup s{dm, kPlanarFreeJoints, law, Eigen::VectorXd::Constant(3, 500), std::move(active)};
  const ResidualAtState r(s, planar_state(dm));
  DeltaSearchOptions o;
  o.box_fraction = x;
  o.min_inertia_ratio = alpha;
  o.isres_evaluations = 300;
  for (int i = 0; i < 3; ++i) {
    const DeltaOptimum opt = maximise_abs(r, i, o);
    const Grid g = brute_force(r, i, x, alpha, 400);
    // The search is at least the grid's best (up to the grid's resolution, 0.5 % of the box)
    // and not above the true maximum, which the grid approaches from below.
    EXPECT_GE(std::abs(opt.f), g.best * (1 - 1e-9)) << "direction " << i;
    EXPECT_LE(std::abs(opt.f), g.best * (1 + 2e-2)) << "direction " << i;
    EXPECT_GE(opt.inertia_ratio, alpha - 1e-9);
    EXPECT_LE(opt.delta.cwiseAbs().maxCoeff(), x + 1e-12);
    // (No check on where: |f| is attained at +-delta pairs and at near-ties, so the grid may
    // pick another maximiser of the same value.)
  }
}

TEST(WorstCaseSearch, TwoParameterToyMatchesBruteForceGridDnl) {
  EXPECT_NO_FATAL_FAILURE(
      expect_search_matches_grid(PositionLaw::dnl, {kLink2Hx, kLink3M}, 0.5, 0.1));
}

TEST(WorstCaseSearch, TwoParameterToyMatchesBruteForceGridPassive) {
  EXPECT_NO_FATAL_FAILURE(
      expect_search_matches_grid(PositionLaw::passive, {kLink2Hx, kLink3M}, 1.0, 0.1));
}

TEST(WorstCaseSearch, TwoParameterToyWithActiveInertiaConstraintMatchesGrid) {
  // Izz and Ia of link 2 carry most of A_22: at -100 % the estimate loses A's weakest direction.
  EXPECT_NO_FATAL_FAILURE(
      expect_search_matches_grid(PositionLaw::dnl, {kLink2Izz, kLink2Ia}, 1.0, 0.6));
}

// For a frozen matrix the maximiser is a vertex with ||a||_1: check against all 2^k vertices.
TEST(WorstCaseSearch, FrozenLinearMaximumIsTheL1NormAtAVertex) {
  const DynamicModel dm = robot_with_tool();
  ResidualSetup s{
      dm, kPlanarFreeJoints, PositionLaw::passive, Eigen::VectorXd::Constant(3, 500), {}};
  const std::vector<int> all = nonzero_parameters(dm);
  s.active.assign(all.begin() + 2, all.begin() + 12);  // 10 parameters: 1024 vertices
  const ResidualAtState r(s, planar_state(dm));
  const double x = 0.3;
  const Eigen::MatrixXd G = r.frozen_gain(Eigen::VectorXd::Zero(r.dimension()));
  for (int i = 0; i < 3; ++i) {
    double brute = 0;
    for (int v = 0; v < (1 << r.dimension()); ++v) {
      Eigen::VectorXd d(r.dimension());
      for (int k = 0; k < r.dimension(); ++k) d(k) = (v >> k) & 1 ? x : -x;
      brute = std::max(brute, std::abs(G.row(i).dot(d)));
    }
    EXPECT_NEAR(x * G.row(i).lpNorm<1>(), brute, 1e-12 * brute);
    ASSERT_GT(brute, 0.0);
  }
}

TEST(WorstCaseSearch, IpoptAgreesWithNloptOnTheConstrainedToyAndCertifiesKkt) {
  const DynamicModel dm = robot_with_tool();
  ResidualSetup s{dm, kPlanarFreeJoints, PositionLaw::dnl, {}, {kLink2Izz, kLink2Ia}};
  const ResidualAtState r(s, planar_state(dm));
  DeltaSearchOptions o;
  o.box_fraction = 1.0;
  o.min_inertia_ratio = 0.6;
  int active_seen = 0;
  for (int i = 0; i < 3; ++i) {
    const DeltaOptimum opt = maximise_abs(r, i, o);
    const double sign = opt.f > 0 ? 1.0 : -1.0;
    // Ipopt from the centre of the box, not from NLopt's answer: an independent descent.
    const IpoptConfirmation c = confirm_with_ipopt(r, i, sign, 1.0, 0.6, Eigen::VectorXd::Zero(2));
    EXPECT_TRUE(c.solved) << c.status;
    EXPECT_NEAR(c.f, opt.f, 1e-6 * std::abs(opt.f)) << "direction " << i;
    EXPECT_LT(c.kkt_residual(), 1e-6 * std::max(1.0, std::abs(opt.f)));
    active_seen += opt.constraint_active ? 1 : 0;
  }
  EXPECT_GT(active_seen, 0) << "the toy must exercise the constraint";
}

TEST(WorstCaseCrossCheck, ImpulseResponseL1NormMatchesQuadrature) {
  for (const auto& [Kp, Kv] :
       {std::pair{25000.0, 158.0}, std::pair{100.0, 5.0}, std::pair{100.0, 30.0}}) {
    const double s = Kv / 2, wd2 = Kp - s * s;
    double integral = 0;
    const double dt = 1e-6;
    const double slowest = wd2 > 0 ? s : s - std::sqrt(-wd2);
    for (int i_t = 0; 0.5 * dt + i_t * dt < 40.0 / slowest; ++i_t) {
      const double t = 0.5 * dt + i_t * dt;
      const double h =
          wd2 > 0 ? std::exp(-s * t) * std::sin(std::sqrt(wd2) * t) / std::sqrt(wd2)
                  : (std::exp(-(s - std::sqrt(-wd2)) * t) - std::exp(-(s + std::sqrt(-wd2)) * t)) /
                        (2 * std::sqrt(-wd2));
      integral += std::abs(h) * dt;
    }
    EXPECT_NEAR(second_order_impulse_l1(Kp, Kv), integral, 1e-5 * integral) << Kp << " " << Kv;
  }
}

}  // namespace
}  // namespace puma::worst_case
