// Ipopt confirmation of a worst case on the lifted problem (ipopt_confirm.hpp). Ipopt is in
// this file alone.
#include "ipopt_confirm.hpp"
#include "search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace puma::worst_case {

OriginalKkt original_kkt(const ResidualAtState& r, int i, double sign, double box_fraction,
                         double min_inertia_ratio, const Eigen::VectorXd& delta) {
  OriginalKkt k;
  Eigen::VectorXd grad_f;
  r.component(i, delta, &grad_f);
  const Eigen::VectorXd a = sign * grad_f;  // gradient of the maximised objective
  const double scale = std::max(a.cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::Index K = delta.size();
  const double x = box_fraction;
  // The constraint A_hat - alpha A >= 0 near its boundary: the eigenvectors of
  // L^-1 A_hat L^-T with eigenvalue <= alpha + 1e-4 (possibly several: lambda_min is not
  // differentiable there), u_p = L^-T z_p. Its multiplier is Z = U Xi U^T, Xi >= 0, and
  // d/d delta_k <Z, A_hat - alpha A> = sum_pq Xi_pq u_p^T B_k u_q (B_k the slope of A_hat).
  const AffineMatrixFamily Af = r.inertia_family();
  const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(Af.base).matrixL();
  const Eigen::MatrixXd Li =
      L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(L.rows(), L.cols()));
  const Eigen::MatrixXd Sm = Li * Af.at(delta) * Li.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Sm + Sm.transpose()));
  std::vector<int> near;
  for (Eigen::Index p = 0; p < es.eigenvalues().size(); ++p)
    if (es.eigenvalues()(p) - min_inertia_ratio <= 1e-4) near.push_back(static_cast<int>(p));
  k.constraint_active = !near.empty();
  k.active_eigenvalues = static_cast<int>(near.size());
  // Weights min(1, d_j / x), d_j the distance to the nearer bound (the components at a
  // bound carry their own multipliers).
  Eigen::VectorXd w(K);
  for (Eigen::Index j = 0; j < K; ++j) {
    const double d = std::min(x - delta(j), delta(j) + x);
    w(j) = std::min(1.0, std::max(0.0, d) / x);
    (d > kActiveDistance * x ? k.free_components : k.at_bounds) += 1;
  }
  // Any valid multiplier certifies: try the P = 0, 1, ... smallest eigenvectors and keep the
  // smallest residual (an eigenvalue 1e-5 above alpha is better left out than given a
  // multiplier of the wrong sign).
  double best = std::numeric_limits<double>::infinity();
  for (int P = 0; P <= static_cast<int>(near.size()); ++P) {
    Eigen::MatrixXd U(Sm.rows(), P);
    for (int p = 0; p < P; ++p)
      U.col(p) = Li.transpose() * es.eigenvectors().col(near[static_cast<std::size_t>(p)]);
    // Features h_k(pq) = (2 - [p == q]) u_p^T B_k u_q over the pairs p <= q.
    const int Q = P * (P + 1) / 2;
    Eigen::MatrixXd H(K, Q);
    for (Eigen::Index j = 0; j < K; ++j) {
      const Eigen::MatrixXd UBU = U.transpose() * Af.slopes[static_cast<std::size_t>(j)] * U;
      int c = 0;
      for (int p = 0; p < P; ++p)
        for (int q = p; q < P; ++q) H(j, c++) = (p == q ? 1.0 : 2.0) * UBU(p, q);
    }
    // Weighted least squares a + H xi = 0.
    Eigen::MatrixXd Xi = Eigen::MatrixXd::Zero(P, P);
    double xi_min_seen = 0;
    if (Q > 0) {
      const Eigen::MatrixXd WH = w.asDiagonal() * H;
      const Eigen::VectorXd xi =
          WH.completeOrthogonalDecomposition().solve(Eigen::VectorXd(-w.cwiseProduct(a)));
      int c = 0;
      for (int p = 0; p < P; ++p)
        for (int q = p; q < P; ++q) Xi(p, q) = Xi(q, p) = xi(c++);
      // Project on the PSD cone (a multiplier of a >= constraint).
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ex(Xi);
      xi_min_seen = ex.eigenvalues()(0);
      Xi = ex.eigenvectors() * ex.eigenvalues().cwiseMax(0.0).asDiagonal() *
           ex.eigenvectors().transpose();
    }
    Eigen::VectorXd xi_psd(Q);
    {
      int c = 0;
      for (int p = 0; p < P; ++p)
        for (int q = p; q < P; ++q) xi_psd(c++) = Xi(p, q);
    }
    // Per component, s = a + H xi must vanish unless a bound in the direction of s blocks it;
    // an interior-point solution stops a distance d ~ mu / s inside such a bound, so the
    // measure is |s| min(1, d / x) (stationarity when free, complementarity s d near the
    // bound), plus the constraint's complementarity <Xi, U^T (A_hat - alpha A) U>.
    double res = 0;
    for (int p = 0; p < P; ++p)
      res = std::max(res, std::abs(Xi(p, p)) *
                              std::max(0.0, es.eigenvalues()(near[static_cast<std::size_t>(p)]) -
                                                min_inertia_ratio));
    for (Eigen::Index j = 0; j < K; ++j) {
      const double s = a(j) + (Q > 0 ? H.row(j).dot(xi_psd) : 0.0);
      const double d = s > 0 ? x - delta(j) : delta(j) + x;
      res = std::max(res, std::abs(s) * std::min(1.0, std::max(0.0, d) / x));
    }
    if (res < best) {
      best = res;
      k.constraint_multiplier = Q > 0 ? Xi.trace() : 0.0;
      k.multiplier_min_eigenvalue = Q > 0 ? xi_min_seen : 0.0;
      k.multiplier_eigenvectors = P;
    }
  }
  k.residual = best / scale;
  return k;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

int tri(int r) { return r * (r + 1) / 2; }

class LiftedNlp final : public Ipopt::TNLP {
 public:
  LiftedNlp(const ResidualAtState& r, int i, double sign, double x, double alpha,
            const Eigen::VectorXd& start)
      : K_(r.dimension()),
        n_(static_cast<int>(r.state().PJ.cols())),
        sign_(sign),
        x_(x),
        alpha_(alpha),
        M_(r.matrix_family()),
        A_hat_(r.inertia_family()),
        W_(r.W()),
        g_(r.state().PJ.row(i).transpose()),
        A_(r.true_inertia()),
        delta0_(start) {
    const Eigen::MatrixXd M0 = M_.at(start);
    v0_ = M0.partialPivLu().solve(W_ * start);
    // The objective divided by ||grad f(start)||_inf: the reduced gradient in delta is O(1), so
    // Ipopt's dual tolerance is relative to it (what original_kkt measures).
    Eigen::VectorXd grad_f;
    r.component(i, start, &grad_f);
    f_scale_ = std::max(grad_f.cwiseAbs().maxCoeff(), 1e-12);
    // |v| over the box with M frozen at the start: x ||row of M^-1 W||_1 (the start may be delta =
    // 0).
    const Eigen::MatrixXd MinvW = M0.partialPivLu().solve(W_);
    v_scale_ =
        std::max({v0_.cwiseAbs().maxCoeff(), x * MinvW.rowwise().lpNorm<1>().maxCoeff(), 1e-12});
    if (r.setup().law == PositionLaw::dnl) {
      // ||v||_A = ||A^1/2 A_hat^-1 W delta|| <= ||A^-1/2 W delta|| / alpha <= x sum_k ||A^-1/2
      // W_k|| / alpha, and |v_j| <= ||v||_A ||A^-1/2 e_j||.
      const Eigen::LLT<Eigen::MatrixXd> llt(A_);
      const Eigen::MatrixXd Lt_inv_W =
          Eigen::MatrixXd(llt.matrixL()).triangularView<Eigen::Lower>().solve(W_);
      const double vA = x * Lt_inv_W.colwise().norm().sum() / alpha;
      const Eigen::MatrixXd Ainv = llt.solve(Eigen::MatrixXd::Identity(n_, n_));
      v_bound_ = (Ainv.diagonal().cwiseSqrt() * vA).cwiseMax(1e-300);
    }
    A_scale_ = A_.cwiseAbs().maxCoeff();
    M_scale_ = std::max(M0.cwiseAbs().maxCoeff(), 1e-12);
    Eigen::MatrixXd S = A_hat_.at(start) - alpha * A_;
    S = 0.5 * (S + S.transpose());
    const double eps =
        std::max(0.0, -Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues()(0)) +
        1e-12 * A_scale_;
    L0_ = Eigen::MatrixXd(
        Eigen::LLT<Eigen::MatrixXd>(S + eps * Eigen::MatrixXd::Identity(n_, n_)).matrixL());
  }

  int variables() const { return K_ + n_ + tri(n_); }
  int constraints() const { return n_ + tri(n_); }
  int iL(int r, int a) const { return K_ + n_ + tri(r) + a; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = variables();
    m = constraints();
    int nj = n_ * (K_ + n_);
    for (int r = 0; r < n_; ++r)
      for (int s = 0; s <= r; ++s) nj += K_ + (r == s ? r + 1 : 2 * (s + 1));
    nnz_jac_g = nj;
    int nh = n_ * K_;
    for (int r = 0; r < n_; ++r)
      for (int s = 0; s <= r; ++s) nh += s + 1;
    nnz_h_lag = nh;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index k = 0; k < n; ++k) {
      x_l[k] = -2e19;
      x_u[k] = 2e19;
    }
    for (int k = 0; k < K_; ++k) {
      x_l[k] = -x_;
      x_u[k] = x_;
    }
    for (int r = 0; r < n_; ++r) x_l[iL(r, r)] = 0.0;
    // DNL: A_hat >= alpha A implies |v_j| <= v_bound_j at every feasible point; twice that as
    // bounds (never active) keeps the infeasible iterates from running away.
    for (int j = 0; j < n_ && v_bound_.size() == n_; ++j) {
      x_l[K_ + j] = -2 * v_bound_(j);
      x_u[K_ + j] = 2 * v_bound_(j);
    }
    for (Index c = 0; c < m; ++c) g_l[c] = g_u[c] = 0.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (int k = 0; k < K_; ++k) x[k] = delta0_(k);
    for (int j = 0; j < n_; ++j) x[K_ + j] = v0_(j);
    for (int r = 0; r < n_; ++r)
      for (int a = 0; a <= r; ++a) x[iL(r, a)] = L0_(r, a);
    return true;
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    obj_scaling = 1.0;  // the objective is already divided by ||grad f(start)||
    use_x_scaling = true;
    for (Index k = 0; k < n; ++k) x_scaling[k] = 1.0 / std::sqrt(A_scale_);
    for (int k = 0; k < K_; ++k) x_scaling[k] = 1.0;
    for (int j = 0; j < n_; ++j) x_scaling[K_ + j] = 1.0 / v_scale_;
    use_g_scaling = true;
    for (Index c = 0; c < m; ++c) g_scaling[c] = 1.0 / A_scale_;
    for (int r = 0; r < n_; ++r) g_scaling[r] = 1.0 / (M_scale_ * v_scale_);
    return true;
  }
  void unpack(const Number* x, Eigen::VectorXd& d, Eigen::VectorXd& v, Eigen::MatrixXd& L) const {
    d = Eigen::Map<const Eigen::VectorXd>(x, K_);
    v = Eigen::Map<const Eigen::VectorXd>(x + K_, n_);
    L = Eigen::MatrixXd::Zero(n_, n_);
    for (int r = 0; r < n_; ++r)
      for (int a = 0; a <= r; ++a) L(r, a) = x[iL(r, a)];
  }
  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = -sign_ * g_.dot(Eigen::Map<const Eigen::VectorXd>(x + K_, n_)) / f_scale_;
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    for (Index k = 0; k < n; ++k) grad[k] = 0;
    for (int j = 0; j < n_; ++j) grad[K_ + j] = -sign_ * g_(j) / f_scale_;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Eigen::VectorXd d, v;
    Eigen::MatrixXd L;
    unpack(x, d, v, L);
    const Eigen::VectorXd c1 = M_.at(d) * v - W_ * d;
    const Eigen::MatrixXd S = L * L.transpose() - A_hat_.at(d) + alpha_ * A_;
    for (int r = 0; r < n_; ++r) g[r] = c1(r);
    for (int r = 0; r < n_; ++r)
      for (int s = 0; s <= r; ++s) g[n_ + tri(r) + s] = S(r, s);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    // Ipopt asks for the structure (values null: iRow and jCol given) or the values.
    if (values == nullptr && (iRow == nullptr || jCol == nullptr)) return false;
    Eigen::VectorXd d, v;
    Eigen::MatrixXd L;
    Eigen::MatrixXd M;
    if (values != nullptr) {
      unpack(x, d, v, L);
      M = M_.at(d);
    }
    Index e = 0;
    auto put = [&](Index row, Index col, double value) {
      if (values == nullptr) {
        iRow[e] = row;
        jCol[e] = col;
      } else {
        values[e] = value;
      }
      ++e;
    };
    for (int r = 0; r < n_; ++r) {
      for (int k = 0; k < K_; ++k)
        put(r, k, values ? M_.slopes[static_cast<std::size_t>(k)].row(r).dot(v) - W_(r, k) : 0.0);
      for (int j = 0; j < n_; ++j) put(r, K_ + j, values ? M(r, j) : 0.0);
    }
    for (int r = 0; r < n_; ++r)
      for (int s = 0; s <= r; ++s) {
        const Index row = n_ + tri(r) + s;
        for (int k = 0; k < K_; ++k)
          put(row, k, values ? -A_hat_.slopes[static_cast<std::size_t>(k)](r, s) : 0.0);
        if (r == s) {
          for (int a = 0; a <= r; ++a) put(row, iL(r, a), values ? 2 * L(r, a) : 0.0);
        } else {
          for (int a = 0; a <= s; ++a) {
            put(row, iL(r, a), values ? L(s, a) : 0.0);
            put(row, iL(s, a), values ? L(r, a) : 0.0);
          }
        }
      }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number* lambda, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    Index e = 0;
    for (int j = 0; j < n_; ++j)
      for (int k = 0; k < K_; ++k) {
        if (values == nullptr) {
          iRow[e] = K_ + j;
          jCol[e] = k;
        } else {  // d^2/dv_j d delta_k of sum_r lambda_r (M(delta) v)_r
          double h = 0;
          for (int r = 0; r < n_; ++r)
            h += lambda[r] * M_.slopes[static_cast<std::size_t>(k)](r, j);
          values[e] = h;
        }
        ++e;
      }
    for (int r = 0; r < n_; ++r)
      for (int s = 0; s <= r; ++s)
        for (int a = 0; a <= s; ++a) {
          if (values == nullptr) {
            iRow[e] = iL(r, a);
            jCol[e] = iL(s, a);
          } else {
            const double mu = lambda[n_ + tri(r) + s];
            values[e] = r == s ? 2 * mu : mu;
          }
          ++e;
        }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_sol = Eigen::Map<const Eigen::VectorXd>(x, n);
    zl = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    zu = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lam = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

  // The lifted KKT residual at the solution, recomputed with this file's derivatives.
  void lifted_kkt(double& stationarity, double& complementarity, double& infeasibility) {
    const int N = variables(), Mc = constraints();
    Eigen::VectorXd grad(N);
    eval_grad_f(N, x_sol.data(), true, grad.data());
    Index nnz = 0, nh = 0;
    IndexStyleEnum st = C_STYLE;
    Index nn = 0, mm = 0;
    get_nlp_info(nn, mm, nnz, nh, st);
    std::vector<Index> ir(static_cast<std::size_t>(nnz)), jc(static_cast<std::size_t>(nnz));
    std::vector<Number> val(static_cast<std::size_t>(nnz));
    eval_jac_g(N, x_sol.data(), true, Mc, nnz, ir.data(), jc.data(), nullptr);
    eval_jac_g(N, x_sol.data(), true, Mc, nnz, nullptr, nullptr, val.data());
    Eigen::VectorXd s = grad - zl + zu;
    for (Index e = 0; e < nnz; ++e)
      s(jc[static_cast<std::size_t>(e)]) +=
          val[static_cast<std::size_t>(e)] * lam(ir[static_cast<std::size_t>(e)]);
    stationarity = s.cwiseAbs().maxCoeff();
    std::vector<Number> xl(static_cast<std::size_t>(N)), xu(static_cast<std::size_t>(N)),
        gl(static_cast<std::size_t>(Mc)), gu(static_cast<std::size_t>(Mc));
    get_bounds_info(N, xl.data(), xu.data(), Mc, gl.data(), gu.data());
    double c = 0, p = 0;
    for (int k = 0; k < N; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (xl[kk] > -1e19) {
        c = std::max(c, std::abs(zl(k) * (x_sol(k) - xl[kk])));
        p = std::max(p, xl[kk] - x_sol(k));
      }
      if (xu[kk] < 1e19) {
        c = std::max(c, std::abs(zu(k) * (xu[kk] - x_sol(k))));
        p = std::max(p, x_sol(k) - xu[kk]);
      }
    }
    Eigen::VectorXd gv(Mc);
    eval_g(N, x_sol.data(), true, Mc, gv.data());
    // The equalities in the units of their scaling (c1 relative to |M| |v|, c2 to |A|).
    for (int r = 0; r < Mc; ++r)
      p = std::max(p, std::abs(gv(r)) / (r < n_ ? M_scale_ * v_scale_ : A_scale_));
    complementarity = c;
    infeasibility = std::max(0.0, p);
  }

  Eigen::VectorXd x_sol, zl, zu, lam;

 private:
  int K_, n_;
  double sign_, x_, alpha_;
  AffineMatrixFamily M_, A_hat_;
  Eigen::MatrixXd W_;
  Eigen::VectorXd g_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd delta0_, v0_, v_bound_;
  Eigen::MatrixXd L0_;
  double f_scale_ = 1, v_scale_ = 1, A_scale_ = 1, M_scale_ = 1;
};

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    default: return "status " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

namespace {

IpoptConfirmation attempt(const ResidualAtState& r, int i, double sign, double box_fraction,
                          double min_inertia_ratio, const Eigen::VectorXd& start, double tol,
                          int max_iterations) {
  Ipopt::SmartPtr<LiftedNlp> nlp =
      new LiftedNlp(r, i, sign, box_fraction, min_inertia_ratio, start);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tol);
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("nlp_scaling_method", "user-scaling");
  // Ipopt's unscaled termination tests too (defaults 1, 1e-4, 1e-4), so that its point is a
  // KKT point to the precision original_kkt certifies.
  app->Options()->SetNumericValue("dual_inf_tol", 1e-2 * kKktCertified);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  app->Options()->SetNumericValue("compl_inf_tol", 1e-2 * kKktCertified);
  // Start where NLopt ended (many bounds active): do not push the start far inside.
  app->Options()->SetNumericValue("bound_push", 1e-8);
  app->Options()->SetNumericValue("bound_frac", 1e-8);
  IpoptConfirmation out;
  out.ran = true;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "initialisation failed";
    out.failure_reason = out.status;
    return out;
  }
  const Ipopt::ApplicationReturnStatus st =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.status = status_name(st);
  const bool converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  if (nlp->x_sol.size() == 0) {
    out.failure_reason = "no solution returned (" + out.status + ")";
    return out;
  }
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) {
    out.iterations = stats->IterationCount();
    Number dual = 0, constr = 0, compl_ = 0, kkt = 0;
    stats->Infeasibilities(dual, constr, compl_, kkt);
    out.ipopt_kkt_error = kkt;
  }
  out.delta = nlp->x_sol.head(r.dimension());
  out.f = r.component(i, out.delta, nullptr);
  out.inertia_ratio = r.inertia_ratio(out.delta, nullptr);
  nlp->lifted_kkt(out.stationarity, out.complementarity, out.primal_infeasibility);
  out.original_infeasibility = std::max({0.0, min_inertia_ratio - out.inertia_ratio,
                                         (out.delta.cwiseAbs().array() - box_fraction).maxCoeff()});
  out.original = original_kkt(r, i, sign, box_fraction, min_inertia_ratio, out.delta);
  if (!converged)
    out.failure_reason = "Ipopt: " + out.status;
  else if (out.original_infeasibility > kFeasibleTolerance)
    out.failure_reason = "infeasible in the original problem";
  else if (out.original.residual > kKktCertified)
    out.failure_reason = "original-space KKT residual above 1e-6";
  out.solved = out.failure_reason.empty();
  return out;
}

}  // namespace

IpoptConfirmation confirm_with_ipopt(const ResidualAtState& r, int i, double sign,
                                     double box_fraction, double min_inertia_ratio,
                                     const Eigen::VectorXd& start, double tol, int max_iterations) {
  IpoptConfirmation first =
      attempt(r, i, sign, box_fraction, min_inertia_ratio, start, tol, max_iterations);
  first.attempts = 1;
  if (first.solved) return first;
  // A lifted KKT point with a zero pivot of L_c need not be a KKT point of the original
  // problem (the multiplier of L_c L_c^T = A_hat - alpha A has no sign there), and a start on
  // the constraint can stall: once more from the start pulled inside, rho = alpha + 0.1 (1 -
  // alpha).
  const double t =
      pull_back_to_constraint(r, start, min_inertia_ratio + 0.1 * (1 - min_inertia_ratio));
  IpoptConfirmation second =
      attempt(r, i, sign, box_fraction, min_inertia_ratio, t * start, tol, max_iterations);
  second.attempts = 2;
  if (second.solved) return second;
  first.attempts = 2;
  first.failure_reason += " (retry from inside: " + second.failure_reason + ")";
  return first;
}

}  // namespace puma::worst_case
