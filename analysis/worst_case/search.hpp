// The worst case of one direction of the residual (residual.hpp) over the parameter box
// |delta_k| <= x, subject to the estimate keeping a positive definite inertia:
//   maximise s f_i(delta)  s.t.  -x <= delta <= x,  rho(delta) = lambda_min(L^-1 A_hat L^-T) >=
//   alpha
// (s = +-1; the worst |f_i| is the larger of the two signs). Without the constraint the box
// of x = 100 % contains delta = -1, A_hat = 0, and the DNL residual is unbounded.
//
// Stages, each keeping the best feasible point:
//  1. vertex alternation (the regressor's linearity): M frozen at M(delta^k), the exact
//     maximiser of the frozen linear problem is delta^{k+1} = s x sign(gain row); pulled back
//     along the ray to the constraint when infeasible;
//  2. global: NLopt ISRES (constrained, derivative-free, seeded);
//  3. local polish: NLopt SLSQP with the analytic gradient and the constraint;
// and over states: the trajectory samples, or NLopt DIRECT-L over (q, q_d) in the state box
// with q_dd at the vertex of its box that maximises the frozen linear bound (exact for
// frozen M: ||a(q_dd)||_1 is convex in q_dd, so its maximum over the box is at a vertex).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "residual.hpp"
#include "states.hpp"

namespace puma::worst_case {

struct DeltaSearchOptions {
  double box_fraction = 0.5;       // x
  double min_inertia_ratio = 0.1;  // alpha
  int alternation_iterations = 6;
  int isres_evaluations = 400;  // 0: skip the global stage
  int polish_evaluations = 300;
  std::uint64_t seed = 1;
};

struct DeltaOptimum {
  Eigen::VectorXd delta;     // active parameters
  double f = 0;              // f_i(delta)
  double inertia_ratio = 1;  // rho(delta)
  double linear_bound = 0;   // x ||gain row||_1 with M frozen at M(0): the first-order worst case
  double after_alternation = 0, after_global = 0, after_polish = 0;  // |f| after each stage
  long evaluations = 0;
  bool constraint_active = false;
};

// The largest feasible t in [0, 1] with rho(t delta) >= alpha (bisection; rho(0) = 1).
double pull_back_to_constraint(const ResidualAtState& r, const Eigen::VectorXd& delta,
                               double alpha);

// Stage 1 only, for one sign.
Eigen::VectorXd vertex_alternation(const ResidualAtState& r, int i, double sign,
                                   const DeltaSearchOptions& o);

// All stages for one sign s.
DeltaOptimum maximise_signed(const ResidualAtState& r, int i, double sign,
                             const DeltaSearchOptions& o);
// Both signs: the worst |f_i|.
DeltaOptimum maximise_abs(const ResidualAtState& r, int i, const DeltaSearchOptions& o);

// The cheap inner value used to rank states: max over both signs of |f_i| after the vertex
// alternation (no NLopt), and the delta that gives it.
double alternation_value(const ResidualAtState& r, int i, const DeltaSearchOptions& o,
                         Eigen::VectorXd* delta);

struct StateOptimum {
  ArmState state;
  double ranking_value = 0;  // alternation value at the chosen state
  long state_evaluations = 0;
  DeltaOptimum delta;  // the full search at the chosen state
};

// Over trajectory samples: the `refine` best samples by alternation value (direction i among
// each sample's position-controlled rows) get the full search; the best is returned.
StateOptimum worst_over_samples(const ResidualSetup& setup, const std::vector<ArmState>& samples,
                                int i, const DeltaSearchOptions& o, int refine = 3);

// Over the state box: DIRECT-L on (q, q_d) (maxeval evaluations), spatial states with
// |sin beta| or sigma_min(P J) below the box's thresholds are infeasible (value 0); `seeds`
// (trajectory states, every 10th) are evaluated as extra candidates before the local polish.
StateOptimum worst_over_box(const ResidualSetup& setup, const KinematicParameters& kp,
                            ControlSpace space, const JointVector& q_locked, const StateBox& box,
                            int i, const DeltaSearchOptions& o, int maxeval,
                            const std::vector<ArmState>& seeds = {});

}  // namespace puma::worst_case
