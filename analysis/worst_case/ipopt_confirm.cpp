// Ipopt confirmation of a worst case (ipopt_confirm.hpp). Ipopt is in this file alone.
#include "ipopt_confirm.hpp"

#include <algorithm>
#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace puma::worst_case {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class WorstCaseNlp final : public Ipopt::TNLP {
 public:
  WorstCaseNlp(const ResidualAtState& r, int i, double sign, double x, double alpha, const Eigen::VectorXd& start)
      : r_(r), i_(i), sign_(sign), x_(x), alpha_(alpha), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = r_.dimension();
    m = 1;
    nnz_jac_g = n;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index /*m*/, Number* g_l, Number* g_u) override {
    for (Index k = 0; k < n; ++k) {
      x_l[k] = -x_;
      x_u[k] = x_;
    }
    g_l[0] = alpha_;
    g_u[0] = 2e19;  // no upper bound (Ipopt's default nlp_upper_bound_inf is 1e19)
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index k = 0; k < n; ++k) x[k] = start_(k);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = -sign_ * r_.component(i_, Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
    return std::isfinite(obj);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    Eigen::VectorXd grad;
    r_.component(i_, Eigen::Map<const Eigen::VectorXd>(x, n), &grad);
    Eigen::Map<Eigen::VectorXd>(g, n) = -sign_ * grad;
    return grad.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    g[0] = r_.inertia_ratio(Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < n; ++k) {
        iRow[k] = 0;
        jCol[k] = k;
      }
      return true;
    }
    Eigen::VectorXd grad;
    r_.inertia_ratio(Eigen::Map<const Eigen::VectorXd>(x, n), &grad);
    Eigen::Map<Eigen::VectorXd>(values, n) = grad;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U, Index,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_sol = Eigen::Map<const Eigen::VectorXd>(x, n);
    zl = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    zu = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lam = lambda[0];
  }

  Eigen::VectorXd x_sol, zl, zu;
  double lam = 0;

 private:
  const ResidualAtState& r_;
  int i_;
  double sign_, x_, alpha_;
  Eigen::VectorXd start_;
};

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    default: return "status " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

IpoptConfirmation confirm_with_ipopt(const ResidualAtState& r, int i, double sign, double box_fraction,
                                     double min_inertia_ratio, const Eigen::VectorXd& start, double tol) {
  Ipopt::SmartPtr<WorstCaseNlp> nlp = new WorstCaseNlp(r, i, sign, box_fraction, min_inertia_ratio, start);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", tol);
  app->Options()->SetIntegerValue("max_iter", 1000);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Start where NLopt ended (many bounds active): do not push the start far inside.
  app->Options()->SetNumericValue("bound_push", 1e-8);
  app->Options()->SetNumericValue("bound_frac", 1e-8);
  IpoptConfirmation out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "initialisation failed";
    return out;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.status = status_name(st);
  out.solved = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (nlp->x_sol.size() == 0) return out;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) {
    out.iterations = stats->IterationCount();
    Number dual = 0, constr = 0, compl_ = 0, kkt = 0;
    stats->Infeasibilities(dual, constr, compl_, kkt);
    out.ipopt_kkt_error = kkt;
  }
  out.delta = nlp->x_sol;
  Eigen::VectorXd grad_f, grad_rho;
  out.f = r.component(i, out.delta, &grad_f);
  out.inertia_ratio = r.inertia_ratio(out.delta, &grad_rho);
  out.stationarity = (-sign * grad_f + nlp->lam * grad_rho - nlp->zl + nlp->zu).cwiseAbs().maxCoeff();
  double c = std::abs(nlp->lam) * std::abs(out.inertia_ratio - min_inertia_ratio);
  for (Eigen::Index k = 0; k < out.delta.size(); ++k)
    c = std::max({c, nlp->zl(k) * (out.delta(k) + box_fraction), nlp->zu(k) * (box_fraction - out.delta(k))});
  out.complementarity = c;
  double p = std::max(0.0, min_inertia_ratio - out.inertia_ratio);
  p = std::max(p, (out.delta.cwiseAbs().array() - box_fraction).maxCoeff());
  out.primal_infeasibility = std::max(0.0, p);
  return out;
}

}  // namespace puma::worst_case
