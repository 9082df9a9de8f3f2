// Worst case of one residual direction over the parameter box and over states (search.hpp).
#include "search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include <Eigen/SVD>
#include <nlopt.hpp>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma::worst_case {
namespace {

// The best feasible point any stage has seen, for one sign.
struct Tracker {
  const ResidualAtState* r;
  int i;
  double sign;
  double alpha;
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_delta{};  // empty until the first offer()
  long evaluations = 0;

  void offer(const Eigen::VectorXd& d, double value) {
    if (value > best && r->inertia_ratio(d, nullptr) >= alpha) {
      best = value;
      best_delta = d;
    }
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* t = static_cast<Tracker*>(data);
  const Eigen::Map<const Eigen::VectorXd> d(x, n);
  ++t->evaluations;
  Eigen::VectorXd g;
  const double f = t->r->component(t->i, d, grad != nullptr ? &g : nullptr);
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = t->sign * g;
  const double value = t->sign * f;
  if (!std::isfinite(value)) return -1e300;
  t->offer(d, value);
  return value;
}

// alpha - rho(delta) <= 0
double constraint(unsigned n, const double* x, double* grad, void* data) {
  auto* t = static_cast<Tracker*>(data);
  const Eigen::Map<const Eigen::VectorXd> d(x, n);
  Eigen::VectorXd g;
  const double rho = t->r->inertia_ratio(d, grad != nullptr ? &g : nullptr);
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = -g;
  return t->alpha - rho;
}

void run(nlopt::opt& opt, std::vector<double>& x) {
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const nlopt::forced_stop&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
    // NLopt's generic failure: the tracker keeps the best feasible point anyway.
  }
}

std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// Sets what every search here shares: the box lb..ub, the objective to maximise and the budget.
void set_box_search(nlopt::opt& opt, const std::vector<double>& lb, const std::vector<double>& ub,
                    nlopt::func f, void* data, int maxeval) {
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_max_objective(f, data);
  opt.set_maxeval(maxeval);
}

}  // namespace

double pull_back_to_constraint(const ResidualAtState& r, const Eigen::VectorXd& delta,
                               double alpha) {
  if (r.inertia_ratio(delta, nullptr) >= alpha) return 1.0;
  double lo = 0, hi = 1;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (r.inertia_ratio(mid * delta, nullptr) >= alpha ? lo : hi) = mid;
  }
  return lo;
}

Eigen::VectorXd vertex_alternation(const ResidualAtState& r, int i, double sign,
                                   const DeltaSearchOptions& o) {
  const int n = r.dimension();
  Eigen::VectorXd frozen_at = Eigen::VectorXd::Zero(n), best = Eigen::VectorXd::Zero(n);
  double best_value = 0;
  for (int it = 0; it < o.alternation_iterations; ++it) {
    const Eigen::VectorXd a = r.frozen_gain(frozen_at).row(i).transpose();
    Eigen::VectorXd d(n);
    for (int k = 0; k < n; ++k)
      d(k) = a(k) == 0.0 ? 0.0 : sign * o.box_fraction * (a(k) > 0 ? 1.0 : -1.0);
    d *= pull_back_to_constraint(r, d, o.min_inertia_ratio);
    const double value = sign * r.component(i, d, nullptr);
    if (value > best_value) {
      best_value = value;
      best = d;
    }
    if (d == frozen_at) break;
    frozen_at = d;
  }
  return best;
}

DeltaOptimum maximise_signed(const ResidualAtState& r, int i, double sign,
                             const DeltaSearchOptions& o) {
  const int n = r.dimension();
  Tracker t{&r, i, sign, o.min_inertia_ratio};
  DeltaOptimum out;
  out.linear_bound = o.box_fraction * r.frozen_gain(Eigen::VectorXd::Zero(n)).row(i).lpNorm<1>();
  t.offer(Eigen::VectorXd::Zero(n), 0.0);
  const Eigen::VectorXd start = vertex_alternation(r, i, sign, o);
  t.offer(start, sign * r.component(i, start, nullptr));
  out.after_alternation = t.best;
  const std::vector<double> lb(static_cast<std::size_t>(n), -o.box_fraction),
      ub(static_cast<std::size_t>(n), o.box_fraction);
  if (o.isres_evaluations > 0) {
    nlopt::opt g(nlopt::GN_ISRES, static_cast<unsigned>(n));
    set_box_search(g, lb, ub, objective, &t, o.isres_evaluations);
    g.add_inequality_constraint(constraint, &t, 1e-10);
    g.set_population(static_cast<unsigned>(std::max(20, 2 * n)));
    nlopt::srand(static_cast<unsigned long>(
        o.seed * 1000003ULL + static_cast<unsigned long>(i) * 2 + (sign > 0 ? 1 : 0)));
    std::vector<double> x = to_std(t.best_delta);
    run(g, x);
  }
  out.after_global = t.best;
  if (o.polish_evaluations > 0) {
    nlopt::opt l(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    set_box_search(l, lb, ub, objective, &t, o.polish_evaluations);
    l.add_inequality_constraint(constraint, &t, 1e-12);
    l.set_xtol_rel(1e-12);
    l.set_ftol_rel(1e-14);
    std::vector<double> x = to_std(t.best_delta);
    run(l, x);
  }
  out.after_polish = t.best;
  out.delta = t.best_delta;
  out.f = r.component(i, out.delta, nullptr);
  out.inertia_ratio = r.inertia_ratio(out.delta, nullptr);
  out.constraint_active = out.inertia_ratio < o.min_inertia_ratio + 1e-6;
  out.evaluations = t.evaluations;
  return out;
}

DeltaOptimum maximise_abs(const ResidualAtState& r, int i, const DeltaSearchOptions& o) {
  const DeltaOptimum plus = maximise_signed(r, i, +1.0, o);
  const DeltaOptimum minus = maximise_signed(r, i, -1.0, o);
  DeltaOptimum best = std::abs(plus.f) >= std::abs(minus.f) ? plus : minus;
  best.evaluations = plus.evaluations + minus.evaluations;
  return best;
}

double alternation_value(const ResidualAtState& r, int i, const DeltaSearchOptions& o,
                         Eigen::VectorXd* delta) {
  double best = -1;
  for (double sign : {1.0, -1.0}) {
    const Eigen::VectorXd d = vertex_alternation(r, i, sign, o);
    const double v = std::abs(r.component(i, d, nullptr));
    if (v > best) {
      best = v;
      if (delta != nullptr) *delta = d;
    }
  }
  return best;
}

StateOptimum worst_over_samples(const ResidualSetup& setup, const std::vector<ArmState>& samples,
                                int i, const DeltaSearchOptions& o, int refine) {
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ArmState& s = samples[k];
    if (std::find(s.rows.begin(), s.rows.end(), i) == s.rows.end())
      continue;  // force-controlled here
    const ResidualAtState r(setup, s);
    ranked.emplace_back(alternation_value(r, i, o, nullptr), k);
  }
  // Largest first; ties by sample index (deterministic).
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  StateOptimum best;
  best.state_evaluations = static_cast<long>(ranked.size());
  double best_value = -1;
  for (std::size_t j = 0; j < ranked.size() && j < static_cast<std::size_t>(refine); ++j) {
    const ResidualAtState r(setup, samples[ranked[j].second]);
    const DeltaOptimum d = maximise_abs(r, i, o);
    if (std::abs(d.f) > best_value) {
      best_value = std::abs(d.f);
      best.state = samples[ranked[j].second];
      best.ranking_value = ranked[j].first;
      best.delta = d;
    }
  }
  return best;
}

namespace {

struct BoxProblem {
  const ResidualSetup* setup;
  const KinematicParameters* kp;
  ControlSpace space;
  JointVector q_locked;
  const StateBox* box;
  int i;
  const DeltaSearchOptions* o;
  long evaluations = 0;
  double best = -1;
  ArmState best_state{};  // meaningful once best >= 0
};

// The state of z = (q_free, qd_free) with q_dd at the vertex maximising the frozen (M(0))
// linear bound; nullopt when infeasible.
std::optional<ArmState> box_state(const BoxProblem& p, const double* z) {
  const std::vector<int>& fj = p.setup->free_joints;
  const auto n = static_cast<Eigen::Index>(fj.size());
  JointVector q = p.q_locked, qd = JointVector::Zero();
  for (Eigen::Index j = 0; j < n; ++j) {
    q(fj[static_cast<std::size_t>(j)]) = z[j];
    qd(fj[static_cast<std::size_t>(j)]) = z[n + j];
  }
  const ReferenceSample ref =
      ConstantPoseReference(p.space, forward_kinematics(*p.kp, q)).sample(0);
  TaskCoordinates c;
  try {
    c = task_coordinates(*p.kp, fj, p.space, ref, q, qd, false);
  } catch (const std::domain_error&) {
    return std::nullopt;
  }
  if (p.space == ControlSpace::spatial && std::abs(c.sin_beta) < p.box->min_sin_beta)
    return std::nullopt;
  const Eigen::MatrixXd PJ = c.P * c.J;
  if (Eigen::JacobiSVD<Eigen::MatrixXd>(PJ).singularValues().minCoeff() < p.box->min_sigma)
    return std::nullopt;
  // Frozen M(0): the row g = (PJ M0^-1)_i, and a(q_dd) = g W(q_dd) with W linear in q_dd.
  ArmState s0 = arm_state(*p.kp, fj, p.space, ref, q, qd, JointVector::Zero());
  const ResidualAtState r0(*p.setup, s0);
  const Eigen::MatrixXd M0 = r0.matrix(Eigen::VectorXd::Zero(r0.dimension()));
  const Eigen::RowVectorXd gi =
      M0.transpose().partialPivLu().solve(PJ.row(p.i).transpose()).transpose();
  // W(q_dd) = W(0) + sum_j q_dd_j dW_j, dW_j from Y(q, 0, e_j) - Y(q, 0, 0).
  const ParameterVector chi = parameter_vector(p.setup->truth);
  const Regressor Yg = regressor(p.setup->truth, q, JointVector::Zero(), JointVector::Zero());
  std::vector<Eigen::RowVectorXd> dA(static_cast<std::size_t>(n));  // g dW_j over active parameters
  for (Eigen::Index j = 0; j < n; ++j) {
    JointVector e = JointVector::Zero();
    e(fj[static_cast<std::size_t>(j)]) = 1;
    const Regressor Ya = regressor(p.setup->truth, q, JointVector::Zero(), e) - Yg;
    Eigen::RowVectorXd row(r0.dimension());
    for (int a = 0; a < r0.dimension(); ++a) {
      const int k = p.setup->active[static_cast<std::size_t>(a)];
      double v = 0;
      for (Eigen::Index rr = 0; rr < n; ++rr) v += gi(rr) * Ya(fj[static_cast<std::size_t>(rr)], k);
      row(a) = -chi(k) * v;
    }
    dA[static_cast<std::size_t>(j)] = row;
  }
  const Eigen::RowVectorXd base = gi * r0.W();
  double best = -1;
  long best_vertex = 0;
  for (long v = 0; v < (1L << n); ++v) {
    Eigen::RowVectorXd a = base;
    for (Eigen::Index j = 0; j < n; ++j)
      a += ((v >> j) & 1 ? 1.0 : -1.0) * p.box->qdd_max(j) * dA[static_cast<std::size_t>(j)];
    const double l1 = a.lpNorm<1>();
    if (l1 > best) {
      best = l1;
      best_vertex = v;
    }
  }
  JointVector qdd = JointVector::Zero();
  for (Eigen::Index j = 0; j < n; ++j)
    qdd(fj[static_cast<std::size_t>(j)]) =
        ((best_vertex >> j) & 1 ? 1.0 : -1.0) * p.box->qdd_max(j);
  s0.qdd_rad_s2 = qdd;
  return s0;
}

double box_objective(unsigned /*n*/, const double* z, double* /*grad*/, void* data) {
  auto* p = static_cast<BoxProblem*>(data);
  ++p->evaluations;
  const std::optional<ArmState> s = box_state(*p, z);
  if (!s) return 0.0;
  const ResidualAtState r(*p->setup, *s);
  const double v = alternation_value(r, p->i, *p->o, nullptr);
  if (v > p->best) {
    p->best = v;
    p->best_state = *s;
  }
  return v;
}

// The search variable z of a state: the free joints' angles [rad], then their rates [rad/s].
std::vector<double> free_joint_state(const ArmState& s, const std::vector<int>& free_joints) {
  const std::size_t n = free_joints.size();
  std::vector<double> z(2 * n);
  for (std::size_t j = 0; j < n; ++j) {
    z[j] = s.q_rad(free_joints[j]);
    z[n + j] = s.qd_rad_s(free_joints[j]);
  }
  return z;
}

}  // namespace

StateOptimum worst_over_box(const ResidualSetup& setup, const KinematicParameters& kp,
                            ControlSpace space, const JointVector& q_locked, const StateBox& box,
                            int i, const DeltaSearchOptions& o, int maxeval,
                            const std::vector<ArmState>& seeds) {
  const auto n = static_cast<Eigen::Index>(setup.free_joints.size());
  BoxProblem p{&setup, &kp, space, q_locked, &box, i, &o};
  std::vector<double> lb(static_cast<std::size_t>(2 * n)), ub(static_cast<std::size_t>(2 * n));
  for (Eigen::Index j = 0; j < n; ++j) {
    lb[static_cast<std::size_t>(j)] = box.q_lower(j);
    ub[static_cast<std::size_t>(j)] = box.q_upper(j);
    lb[static_cast<std::size_t>(n + j)] = -box.qd_max(j);
    ub[static_cast<std::size_t>(n + j)] = box.qd_max(j);
  }
  nlopt::opt d(nlopt::GN_DIRECT_L, static_cast<unsigned>(2 * n));
  set_box_search(d, lb, ub, box_objective, &p, maxeval);
  std::vector<double> z(static_cast<std::size_t>(2 * n));
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = 0.5 * (lb[k] + ub[k]);
  run(d, z);
  // The trajectory states are inside the box too (its rate bounds are their maxima): every
  // 10th is a candidate, so the box result is never below the trajectory's ranking.
  for (std::size_t k = 0; k < seeds.size(); k += 10) {
    std::vector<double> zs = free_joint_state(seeds[k], setup.free_joints);
    for (std::size_t j = 0; j < setup.free_joints.size(); ++j)
      zs[j] = std::clamp(zs[j], lb[j], ub[j]);
    box_objective(static_cast<unsigned>(2 * n), zs.data(), nullptr, &p);
  }
  StateOptimum out;
  out.state_evaluations = p.evaluations;
  if (p.best < 0) throw std::runtime_error("worst_over_box: no feasible state found");
  // Local polish of the state: a short bound-constrained derivative-free search around the
  // DIRECT-L optimum (BOBYQA), then the full parameter search at the best state.
  {
    nlopt::opt l(nlopt::LN_BOBYQA, static_cast<unsigned>(2 * n));
    set_box_search(l, lb, ub, box_objective, &p, std::max(50, maxeval / 4));
    std::vector<double> z0 = free_joint_state(p.best_state, setup.free_joints);
    for (std::size_t k = 0; k < z0.size(); ++k) z0[k] = std::clamp(z0[k], lb[k], ub[k]);
    run(l, z0);
  }
  out.state_evaluations = p.evaluations;
  out.state = p.best_state;
  out.ranking_value = p.best;
  const ResidualAtState r(setup, out.state);
  out.delta = maximise_abs(r, i, o);
  return out;
}

}  // namespace puma::worst_case
