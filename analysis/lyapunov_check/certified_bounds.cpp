#include "certified_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "centred_forms.hpp"
#include "interval.hpp"
#include "interval_matrix.hpp"
#include "parallel.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "splitmix.hpp"
#include "templated_dynamics.hpp"

namespace puma::lyapunov {

namespace {

using IMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;

double up(const Interval& x) { return x.upper(); }

// Entrywise radius matrix R >= |M - mid| (upward rounded) and the midpoint.
void mid_radius(const IMat& lo, const IMat& hi, IMat& mid, IMat& rad) {
  mid = 0.5 * (lo + hi);
  rad.resize(lo.rows(), lo.cols());
  for (Eigen::Index i = 0; i < lo.rows(); ++i)
    for (Eigen::Index j = 0; j < lo.cols(); ++j)
      rad(i, j) = std::max(up(Interval(hi(i, j)) - Interval(mid(i, j))),
                           up(Interval(mid(i, j)) - Interval(lo(i, j))));
}

double inf_norm_upper(const IMat& R) {  // max row sum, upward
  double best = 0;
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    Interval s(0.0);
    for (Eigen::Index j = 0; j < R.cols(); ++j) s += Interval(R(i, j));
    best = std::max(best, up(s));
  }
  return best;
}

// Every symmetric matrix of [mid - shift I] PD, with mid a point matrix (as intervals).
bool shifted_point_pd(const IMat& M, double shift, double sign) {
  // sign = +1: M - shift I; sign = -1: shift I - M.
  const Eigen::Index n = M.rows();
  IMat lo(n, n), hi(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      Interval v = sign > 0 ? Interval(M(i, j)) : -Interval(M(i, j));
      if (i == j) v = sign > 0 ? v - Interval(shift) : v + Interval(shift);
      lo(i, j) = v.lower();
      hi(i, j) = v.upper();
    }
  return interval_cholesky_succeeds(lo, hi);
}

}  // namespace

bool interval_cholesky_succeeds(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi) {
  const Eigen::Index n = lo.rows();
  std::vector<Interval> L(static_cast<std::size_t>(n * n), Interval(0.0));
  auto at = [&](Eigen::Index i, Eigen::Index j) -> Interval& {
    return L[static_cast<std::size_t>(i * n + j)];
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    // Symmetric members only: use the hull of (j, i) and (i, j) intersected.
    Interval d = Interval(std::max(lo(j, j), lo(j, j)), std::min(hi(j, j), hi(j, j)));
    for (Eigen::Index k = 0; k < j; ++k) d -= boost::numeric::square(at(j, k));
    if (!(d.lower() > 0)) return false;
    const Interval Ljj = boost::numeric::sqrt(d);
    at(j, j) = Ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      Interval s(std::max(lo(i, j), lo(j, i)), std::min(hi(i, j), hi(j, i)));
      for (Eigen::Index k = 0; k < j; ++k) s -= at(i, k) * at(j, k);
      at(i, j) = s / Ljj;
    }
  }
  return true;
}

EigenEnclosure eigen_enclosure(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi) {
  IMat mid, rad;
  mid_radius(lo, hi, mid, rad);
  const IMat Rs = rad.cwiseMax(rad.transpose());
  const double rho = inf_norm_upper(Rs);
  const IMat ms = 0.5 * (mid + mid.transpose());
  // The symmetric members of [lo, hi] are within Rs of ms as well (ms - mid is itself within
  // the box radius since lo/hi are compared symmetrically); use the symmetric midpoint.
  Eigen::SelfAdjointEigenSolver<IMat> es(ms, Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues().minCoeff(), lmax = es.eigenvalues().maxCoeff();
  const double scale = std::max(std::abs(lmin), std::abs(lmax)) + 1e-300;
  EigenEnclosure e;
  double mu = lmin - 1e-9 * scale;
  for (int tries = 0; !shifted_point_pd(ms, mu, +1); ++tries) {
    mu -= 1e-6 * scale * std::pow(10.0, tries);
    if (tries > 8) throw std::runtime_error("eigen_enclosure: cannot certify lambda_min");
  }
  double nu = lmax + 1e-9 * scale;
  for (int tries = 0; !shifted_point_pd(ms, nu, -1); ++tries) {
    nu += 1e-6 * scale * std::pow(10.0, tries);
    if (tries > 8) throw std::runtime_error("eigen_enclosure: cannot certify lambda_max");
  }
  e.lambda_min_lower = (Interval(mu) - Interval(rho)).lower();
  e.lambda_max_upper = (Interval(nu) + Interval(rho)).upper();
  return e;
}

double spectral_norm_upper(const Eigen::MatrixXd& lo, const Eigen::MatrixXd& hi) {
  IMat mid, rad;
  mid_radius(lo, hi, mid, rad);
  double r1 = 0;  // ||R||_1: max column sum
  for (Eigen::Index j = 0; j < rad.cols(); ++j) {
    Interval s(0.0);
    for (Eigen::Index i = 0; i < rad.rows(); ++i) s += Interval(rad(i, j));
    r1 = std::max(r1, up(s));
  }
  const double rinf = inf_norm_upper(rad);
  const double rnorm = up(boost::numeric::sqrt(Interval(r1) * Interval(rinf)));
  Eigen::JacobiSVD<IMat> svd(mid);
  const double smax = svd.singularValues()(0);
  // M^T M in interval arithmetic (point M), then s^2 I - M^T M PD.
  const Eigen::Index n = mid.cols();
  IMat glo(n, n), ghi(n, n);
  double s = smax * (1 + 1e-9) + 1e-300;
  for (int tries = 0;; ++tries) {
    const Interval s2 = Interval(s) * Interval(s);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        Interval g(0.0);
        for (Eigen::Index k = 0; k < mid.rows(); ++k)
          g += Interval(mid(k, i)) * Interval(mid(k, j));
        Interval v = -g;
        if (i == j) v += s2;
        glo(i, j) = v.lower();
        ghi(i, j) = v.upper();
      }
    if (interval_cholesky_succeeds(glo, ghi)) break;
    s = s * (1 + 1e-6 * std::pow(10.0, tries)) + 1e-300;
    if (tries > 8) throw std::runtime_error("spectral_norm_upper: cannot certify");
  }
  return up(Interval(s) + Interval(rnorm));
}

bool link6_axially_symmetric(const DynamicModel& dm) {
  const LinkInertialParameters& L = dm.links[5];
  const Eigen::Matrix3d& I = L.inertia_origin_kg_m2;
  return L.first_moment_kg_m.x() == 0 && L.first_moment_kg_m.y() == 0 && I(0, 0) == I(1, 1) &&
         I(0, 1) == 0 && I(1, 0) == 0 && I(0, 2) == 0 && I(2, 0) == 0 && I(1, 2) == 0 &&
         I(2, 1) == 0;
}

namespace {

struct Box {
  std::array<double, 6> lo{}, hi{};
  long id = 0;
  double upper = 0;  // certified upper bound of f over the box
  int split = -1;    // joint to bisect next (largest first-order spread), -1: the widest
};

struct BoxValue {
  double upper = 0;        // sup of f over the box (certified)
  double point_lower = 0;  // f at the midpoint, rigorous lower bound
  double point_value = 0;  // f at the midpoint, double
  std::array<double, 6>
      smear{};  // per joint: |df/dq_k|(box) r_k, the spread it causes (split heuristic)
};

// The quantities, each maximised: f = -lambda_min, lambda_max, k_C, k_g.
enum class Quantity { neg_lambda_min, lambda_max, coriolis, gravity };

Vec6<Interval> box_intervals(const Box& b) {
  Vec6<Interval> q;
  for (int k = 0; k < 6; ++k) q[k] = Interval(b.lo[k], b.hi[k]);
  return q;
}

template <class M>
void to_lo_hi(const M& m, int n, IMat& lo, IMat& hi) {
  lo.resize(n, n);
  hi.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      lo(i, j) = m[i][j].lower();
      hi(i, j) = m[i][j].upper();
    }
}

IMat midpoint_matrix(const IMat& lo, const IMat& hi) { return 0.5 * (lo + hi); }

void to_lo_hi_matrix(const IntervalMatrix& m, IMat& lo, IMat& hi) {
  lo.resize(m.rows, m.cols);
  hi.resize(m.rows, m.cols);
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) {
      lo(i, j) = m(i, j).lower();
      hi(i, j) = m(i, j).upper();
    }
}

// Rayleigh quotient x^T M x / x^T x over the interval matrix M (rigorous enclosure).
Interval rayleigh(const IMat& lo, const IMat& hi, const Eigen::VectorXd& x) {
  Interval num(0.0), den(0.0);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    den += Interval(x(i)) * Interval(x(i));
    for (Eigen::Index j = 0; j < x.size(); ++j)
      num += Interval(x(i)) * Interval(lo(i, j), hi(i, j)) * Interval(x(j));
  }
  return num / den;
}

double interval_norm_upper(const Vec6<Interval>& v) {
  Interval s(0.0);
  for (const Interval& x : v) s += Interval(magnitude(x)) * Interval(magnitude(x));
  return up(boost::numeric::sqrt(s));
}
double interval_norm_lower(const Vec6<Interval>& v) {
  Interval s(0.0);
  for (const Interval& x : v) {
    const double m = x.lower() > 0 ? x.lower() : (x.upper() < 0 ? -x.upper() : 0.0);
    s += Interval(m) * Interval(m);
  }
  return boost::numeric::sqrt(s).lower();
}

// q - mid over the box, outward.
Vec6<Interval> offsets(const Box& b, const Vec6<double>& mid) {
  Vec6<Interval> d;
  for (int k = 0; k < 6; ++k)
    d[k] = Interval((Interval(b.lo[k]) - Interval(mid[k])).lower(),
                    (Interval(b.hi[k]) - Interval(mid[k])).upper());
  return d;
}

IntervalMatrix to_interval_matrix(const Mat6<Interval>& m) {
  IntervalMatrix out(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) out(i, j) = m[i][j];
  return out;
}

// X += Y * s (entrywise, s an interval).
void add_scaled(IntervalMatrix& X, const IntervalMatrix& Y, const Interval& s) {
  for (std::size_t e = 0; e < X.a.size(); ++e) X.a[e] += Y.a[e] * s;
}

// X := X intersected with Y entrywise (both enclose the same set of matrices, so they overlap;
// rounding aside, keep X where they do not).
void intersect_with(IntervalMatrix& X, const IntervalMatrix& Y) {
  for (std::size_t e = 0; e < X.a.size(); ++e)
    if (boost::numeric::overlap(X.a[e], Y.a[e])) X.a[e] = boost::numeric::intersect(X.a[e], Y.a[e]);
}

IntervalMatrix identity_interval(int n) {
  IntervalMatrix I(n, n);
  for (int i = 0; i < n; ++i) I(i, i) = Interval(1.0);
  return I;
}

Eigen::MatrixXd symmetric_midpoint(const IntervalMatrix& X) {
  const Eigen::MatrixXd m = midpoints(X);
  return 0.5 * (m + m.transpose());
}

// Eigenvalue bounds of A(q) over the box (A's centred form in the eigenbasis V of A(c), then
// the Cholesky certificate of interval_matrix.hpp; Weyl's bound on the centred form in the
// joint basis as a fallback for wide boxes; the better of the two rigorous bounds is kept).
template <int N>
EigenEnclosure inertia_eigen_bounds(const DynamicModel& dm, const Vec6<Interval>& qb,
                                    const Vec6<Interval>& qc, const Vec6<Interval>& delta,
                                    Eigen::MatrixXd& Ac_out, std::array<double, 6>& smear_min,
                                    std::array<double, 6>& smear_max) {
  const MatrixCentredForm f = inertia_centred_form<N>(dm, qb, qc);
  const IntervalMatrix centre = to_interval_matrix(f.centre);
  Ac_out = symmetric_midpoint(centre);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Ac_out);
  const Eigen::MatrixXd& V = es.eigenvectors();
  IntervalMatrix B = congruence(V, centre);
  IntervalMatrix joint = centre;  // centred form in joint coordinates (for Weyl)
  for (int k = 0; k < 6; ++k) {
    if (slot_of<N>(k) < 0) continue;
    const IntervalMatrix dk = to_interval_matrix(f.d[k]);
    const IntervalMatrix Ck = congruence(V, dk);
    add_scaled(B, Ck, delta[k]);
    const double r = boost::numeric::norm(delta[k]);
    for (int j = 0; j < 6; ++j) {
      smear_min[k] += magnitude(Ck(0, j)) * r;
      smear_max[k] += magnitude(Ck(5, j)) * r;
    }
    add_scaled(joint, dk, delta[k]);
  }
  const IntervalMatrix natural = to_interval_matrix(f.natural);
  intersect_with(B, congruence(V, natural));
  intersect_with(joint, natural);
  const IntervalMatrix G = congruence(V, identity_interval(6));
  EigenEnclosure e;
  e.lambda_min_lower = certified_lambda_min_lower(B, G);
  e.lambda_max_upper = certified_lambda_max_upper(B, G);
  IMat lo, hi;
  to_lo_hi_matrix(joint, lo, hi);
  const EigenEnclosure w = eigen_enclosure(lo, hi);
  e.lambda_min_lower = std::max(e.lambda_min_lower, w.lambda_min_lower);
  e.lambda_max_upper = std::min(e.lambda_max_upper, w.lambda_max_upper);
  return e;
}

// Upper bound of ||g(q)||_2 over the box. With g(q) = g(c) + J d (d = q - c, each row of J the
// gradient of g_i at some point of the box, J in [J](box)):
//   ||g||^2 = ||g(c)||^2 + 2 sum_k (g(c)^T J_k) d_k + ||J d||^2
//          <= ||g(c)||^2 + 2 sum_k |g(c)^T [J_k]| r_k + (sum_k ||[J_k]|| r_k)^2,
// J_k the column k, r_k = max |d_k|: the first-order term keeps its projection on g(c) (tight),
// only the second-order term is bounded crudely. The natural extension bounds it too.
template <int N>
double gravity_norm_upper(const DynamicModel& dm, const Vec6<Interval>& qb,
                          const Vec6<Interval>& qc, const Vec6<Interval>& delta,
                          std::array<double, 6>& smear) {
  const VectorCentredForm f = gravity_centred_form<N>(dm, qb, qc);
  Interval gg(0.0), first(0.0), second(0.0);
  for (int i = 0; i < 6; ++i) gg += boost::numeric::square(f.centre[i]);
  for (int k = 0; k < 6; ++k) {
    if (slot_of<N>(k) < 0) continue;
    const Interval r(boost::numeric::norm(delta[k]));
    Interval proj(0.0), col(0.0);
    for (int i = 0; i < 6; ++i) {
      proj += f.centre[i] * f.d[k][i];
      col += Interval(magnitude(f.d[k][i])) * Interval(magnitude(f.d[k][i]));
    }
    first += Interval(magnitude(proj)) * r;
    smear[k] = up(boost::numeric::sqrt(col) * r);
    second += boost::numeric::sqrt(col) * r;
  }
  const double centred =
      up(boost::numeric::sqrt(gg + first * 2.0 + boost::numeric::square(second)));
  Vec6<Interval> mv = f.centre;  // component-wise centred form
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 6; ++i) mv[i] += f.d[k][i] * delta[k];
  for (int i = 0; i < 6; ++i)
    if (boost::numeric::overlap(mv[i], f.natural[i]))
      mv[i] = boost::numeric::intersect(mv[i], f.natural[i]);
  return std::min(centred, interval_norm_upper(mv));
}

// Upper bounds of ||Gamma_k(q)||_2^2 over the box, k = 0..5, and the centre matrices. With
// Gamma_k(q) = Gamma_k(c) + E, E = sum_l D_l d_l (D_l in [dGamma_k/dq_l](box)):
//   Gamma_k^T Gamma_k = Gamma_k(c)^T Gamma_k(c) + sum_l (Gamma_k(c)^T D_l + D_l^T Gamma_k(c)) d_l +
//   E^T E,
// enclosed in the eigenbasis W of Gamma_k(c)^T Gamma_k(c) (its right singular vectors) and
// certified by the Cholesky bound of lambda_max; the norm bound of the natural and the centred
// interval matrices (spectral_norm_upper) as a fallback, the smallest kept.
template <int N>
std::array<double, 6> christoffel_norm2_upper(const DynamicModel& dm, const Vec6<Interval>& qb,
                                              const Vec6<Interval>& qc, const Vec6<Interval>& delta,
                                              std::array<IntervalMatrix, 6>& centres,
                                              std::array<double, 6>& smear) {
  const std::array<MatrixCentredForm, 6> cf = christoffel_centred_form<N>(dm, qb, qc);
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k) {
    const IntervalMatrix Gc = to_interval_matrix(cf[k].centre);
    centres[k] = Gc;
    const IntervalMatrix GcT = transpose(Gc);
    const Eigen::MatrixXd Gm = midpoints(Gc);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Gm.transpose() * Gm);
    const Eigen::MatrixXd& W = es.eigenvectors();
    IntervalMatrix B = congruence(W, multiply(GcT, Gc));
    IntervalMatrix E(6, 6);
    for (int l = 0; l < 6; ++l) {
      if (slot_of<N>(l) < 0) continue;
      const IntervalMatrix D = to_interval_matrix(cf[k].d[l]);
      for (const Interval& x : D.a) smear[l] += magnitude(x) * boost::numeric::norm(delta[l]);
      const IntervalMatrix P = multiply(GcT, D);
      IntervalMatrix M = P;
      const IntervalMatrix PT = transpose(P);
      for (std::size_t e = 0; e < M.a.size(); ++e) M.a[e] += PT.a[e];
      add_scaled(B, congruence(W, M), delta[l]);
      add_scaled(E, D, delta[l]);
    }
    IntervalMatrix Wi(6, 6);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) Wi(i, j) = Interval(W(i, j));
    const IntervalMatrix F = multiply(E, Wi);
    const IntervalMatrix FtF = multiply(transpose(F), F);
    for (std::size_t e = 0; e < B.a.size(); ++e) B.a[e] += FtF.a[e];
    const IntervalMatrix nat = to_interval_matrix(cf[k].natural);
    intersect_with(B, congruence(W, multiply(transpose(nat), nat)));
    const double nu = certified_lambda_max_upper(B, congruence(W, identity_interval(6)));
    // Fallbacks: ||.||_2 of the natural and of the centred interval matrices.
    IntervalMatrix cm = Gc;
    for (std::size_t e = 0; e < cm.a.size(); ++e) cm.a[e] += E.a[e];
    intersect_with(cm, nat);
    IMat lo, hi;
    to_lo_hi_matrix(cm, lo, hi);
    const double s = spectral_norm_upper(lo, hi);
    out[k] = std::min(nu, up(Interval(s) * Interval(s)));
  }
  return out;
}

template <int N>
BoxValue evaluate_n(const DynamicModel& dm, Quantity qty, const Box& b) {
  const Vec6<Interval> qb = box_intervals(b);
  Vec6<Interval> qm;
  Vec6<double> qd;
  for (int k = 0; k < 6; ++k) {
    qd[k] = 0.5 * (b.lo[k] + b.hi[k]);
    qm[k] = Interval(qd[k]);
  }
  const Vec6<Interval> delta = offsets(b, qd);
  BoxValue v;
  IMat lo, hi;
  if (qty == Quantity::neg_lambda_min || qty == Quantity::lambda_max) {
    Eigen::MatrixXd Ac;
    std::array<double, 6> smear_min{}, smear_max{};
    const EigenEnclosure e = inertia_eigen_bounds<N>(dm, qb, qm, delta, Ac, smear_min, smear_max);
    v.smear = qty == Quantity::neg_lambda_min ? smear_min : smear_max;
    IMat plo, phi;
    to_lo_hi(inertia_matrix(dm, qm), 6, plo, phi);
    Eigen::SelfAdjointEigenSolver<IMat> es(midpoint_matrix(plo, phi));
    if (qty == Quantity::neg_lambda_min) {
      v.upper = -e.lambda_min_lower;
      v.point_lower = -rayleigh(plo, phi, es.eigenvectors().col(0)).upper();
      v.point_value = -es.eigenvalues()(0);
    } else {
      v.upper = e.lambda_max_upper;
      v.point_lower = rayleigh(plo, phi, es.eigenvectors().col(5)).lower();
      v.point_value = es.eigenvalues()(5);
    }
  } else if (qty == Quantity::coriolis) {
    std::array<IntervalMatrix, 6> centres;
    const std::array<double, 6> n2 =
        christoffel_norm2_upper<N>(dm, qb, qm, delta, centres, v.smear);
    Interval sum(0.0);
    for (double x : n2) sum += Interval(x);
    v.upper = up(boost::numeric::sqrt(sum));
    Interval lsum(0.0);
    double dsum = 0;
    for (int k = 0; k < 6; ++k) {
      to_lo_hi_matrix(centres[k], lo, hi);
      Eigen::JacobiSVD<IMat> svd(midpoint_matrix(lo, hi), Eigen::ComputeFullV);
      const Eigen::VectorXd u = svd.matrixV().col(0);
      dsum += svd.singularValues()(0) * svd.singularValues()(0);
      // ||Gamma_k u|| / ||u|| <= ||Gamma_k||_2 (rigorous lower bound).
      Interval nu2(0.0), uu(0.0);
      for (int i = 0; i < 6; ++i) {
        Interval row(0.0);
        for (int j = 0; j < 6; ++j) row += Interval(lo(i, j), hi(i, j)) * Interval(u(j));
        const double m = row.lower() > 0 ? row.lower() : (row.upper() < 0 ? -row.upper() : 0.0);
        nu2 += Interval(m) * Interval(m);
        uu += Interval(u(i)) * Interval(u(i));
      }
      lsum += Interval((nu2 / uu).lower());
    }
    v.point_lower = boost::numeric::sqrt(Interval(lsum.lower())).lower();
    v.point_value = std::sqrt(dsum);
  } else {
    v.upper = gravity_norm_upper<N>(dm, qb, qm, delta, v.smear);
    const Vec6<Interval> gp = gravity_vector(dm, qm);
    v.point_lower = interval_norm_lower(gp);
    double s = 0;
    for (const Interval& x : gp) s += boost::numeric::median(x) * boost::numeric::median(x);
    v.point_value = std::sqrt(s);
  }
  return v;
}

// N = 4 differentiation variables (q2..q5) when q6 is fixed, 5 (q2..q6) otherwise.
BoxValue evaluate(const DynamicModel& dm, Quantity qty, const Box& b, bool q6_fixed) {
  return q6_fixed ? evaluate_n<4>(dm, qty, b) : evaluate_n<5>(dm, qty, b);
}

// The shared loop (analysis/common/parallel.hpp): an exception in a body is rethrown once
// every thread has joined, not std::terminate.
template <class F>
void parallel_for(long n, int threads, F f) {
  puma::analysis::parallel_for(static_cast<std::size_t>(std::max<long>(n, 0)), threads,
                               [&](std::size_t i) { f(static_cast<long>(i)); });
}

struct ByUpper {
  bool operator()(const Box& a, const Box& b) const {
    if (a.upper != b.upper) return a.upper < b.upper;
    return a.id > b.id;
  }
};

CertifiedQuantity branch_and_bound(const DynamicModel& dm, Quantity qty, const Box& root,
                                   const std::vector<int>& dims, const CertificationSettings& s) {
  const bool q6_fixed = std::find(dims.begin(), dims.end(), 5) == dims.end();
  std::vector<Box> boxes;
  {
    // Initial uniform grid over the subdivided joints.
    long count = 1;
    for (std::size_t d = 0; d < dims.size(); ++d) count *= s.initial_divisions;
    boxes.resize(static_cast<std::size_t>(count));
    for (long c = 0; c < count; ++c) {
      Box b = root;
      long rest = c;
      for (int d : dims) {
        const long k = rest % s.initial_divisions;
        rest /= s.initial_divisions;
        const double w = (root.hi[d] - root.lo[d]) / s.initial_divisions;
        b.lo[d] = root.lo[d] + w * static_cast<double>(k);
        b.hi[d] =
            k + 1 == s.initial_divisions ? root.hi[d] : root.lo[d] + w * static_cast<double>(k + 1);
      }
      b.id = c;
      boxes[static_cast<std::size_t>(c)] = b;
    }
  }
  long next_id = static_cast<long>(boxes.size());
  std::priority_queue<Box, std::vector<Box>, ByUpper> queue;
  double best_lower = -INFINITY, best_value = -INFINITY;
  JointVector best_q = JointVector::Zero();
  long evaluated = 0;
  auto evaluate_all = [&](std::vector<Box>& bs) {
    std::vector<BoxValue> vals(bs.size());
    parallel_for(static_cast<long>(bs.size()), s.threads, [&](long i) {
      vals[static_cast<std::size_t>(i)] =
          evaluate(dm, qty, bs[static_cast<std::size_t>(i)], q6_fixed);
    });
    for (std::size_t i = 0; i < bs.size(); ++i) {  // in order: deterministic
      bs[i].upper = vals[i].upper;
      // Split next along the joint with the largest spread, unless the box is much wider along
      // another one (keeps boxes from turning into slivers).
      int split = dims.front(), widest = dims.front();
      for (int d : dims) {
        if (vals[i].smear[d] > vals[i].smear[split]) split = d;
        if (bs[i].hi[d] - bs[i].lo[d] > bs[i].hi[widest] - bs[i].lo[widest]) widest = d;
      }
      bs[i].split = (bs[i].hi[widest] - bs[i].lo[widest] > 8 * (bs[i].hi[split] - bs[i].lo[split]))
                        ? widest
                        : split;
      if (vals[i].point_lower > best_lower) best_lower = vals[i].point_lower;
      if (vals[i].point_value > best_value) {
        best_value = vals[i].point_value;
        for (int k = 0; k < 6; ++k) best_q[k] = 0.5 * (bs[i].lo[k] + bs[i].hi[k]);
      }
      queue.push(bs[i]);
    }
    evaluated += static_cast<long>(bs.size());
  };
  evaluate_all(boxes);
  auto converged = [&](double upper) {
    return upper - best_lower <= s.relative_gap * std::abs(best_lower);
  };
  constexpr int kBatch = 32;
  while (!converged(queue.top().upper) && evaluated < s.max_boxes) {
    std::vector<Box> children;
    for (int b = 0; b < kBatch && !queue.empty() && !converged(queue.top().upper); ++b) {
      const Box top = queue.top();
      queue.pop();
      int widest = top.split >= 0 ? top.split : dims.front();
      if (top.split < 0)
        for (int d : dims)
          if (top.hi[d] - top.lo[d] > top.hi[widest] - top.lo[widest]) widest = d;
      const double m = 0.5 * (top.lo[widest] + top.hi[widest]);
      Box l = top, r = top;
      l.hi[widest] = m;
      r.lo[widest] = m;
      l.id = next_id++;
      r.id = next_id++;
      children.push_back(l);
      children.push_back(r);
    }
    evaluate_all(children);
  }
  CertifiedQuantity out;
  out.certified_upper = queue.top().upper;
  out.certified_lower = best_lower;
  out.best_sampled = best_value;
  out.best_q_rad = best_q;
  out.boxes_evaluated = evaluated;
  out.boxes_open = static_cast<long>(queue.size());
  out.gap_reached = converged(queue.top().upper);
  out.relative_gap = (out.certified_upper - out.certified_lower) / std::abs(out.certified_lower);
  double w = 0;
  for (int d : dims) w = std::max(w, queue.top().hi[d] - queue.top().lo[d]);
  out.smallest_box_width_rad = w;
  return out;
}

}  // namespace

CertificationResult certify_bounds(const DynamicModel& dm, const JointVector& lower,
                                   const JointVector& upper, const CertificationSettings& settings,
                                   long samples, std::uint64_t seed) {
  CertificationResult res;
  res.lower_rad = lower;
  res.upper_rad = upper;
  res.settings = settings;
  res.q6_fixed = link6_axially_symmetric(dm);
  res.q6_reason = res.q6_fixed ? "link 6: h_x = h_y = 0, I_xx = I_yy, no products of inertia "
                                 "(exact): A, g, C do not depend on q6; q6 = 0"
                               : "link 6 not axially symmetric: q6 subdivided";
  res.subdivided_joints = {1, 2, 3, 4};
  if (!res.q6_fixed) res.subdivided_joints.push_back(5);
  Box root;
  for (int k = 0; k < 6; ++k) {
    root.lo[k] = lower[k];
    root.hi[k] = upper[k];
  }
  root.lo[0] = root.hi[0] = 0.0;  // q1 does not enter (frame-1 formulation)
  if (res.q6_fixed) root.lo[5] = root.hi[5] = 0.0;

  CertifiedQuantity lmin =
      branch_and_bound(dm, Quantity::neg_lambda_min, root, res.subdivided_joints, settings);
  // f = -lambda_min: flip back.
  res.lambda_min = lmin;
  res.lambda_min.certified_lower = -lmin.certified_upper;
  res.lambda_min.certified_upper = -lmin.certified_lower;
  res.lambda_min.best_sampled = -lmin.best_sampled;
  res.lambda_min.name = "lambda_min_A";
  res.lambda_min.unit = "kg m^2";
  res.lambda_min.definition =
      "min over the joint-limit box of the smallest eigenvalue of A(q) (rotor inertias included)";
  res.lambda_max =
      branch_and_bound(dm, Quantity::lambda_max, root, res.subdivided_joints, settings);
  res.lambda_max.name = "lambda_max_A";
  res.lambda_max.unit = "kg m^2";
  res.lambda_max.definition = "max over the joint-limit box of the largest eigenvalue of A(q)";
  res.coriolis = branch_and_bound(dm, Quantity::coriolis, root, res.subdivided_joints, settings);
  res.coriolis.name = "k_C";
  res.coriolis.unit = "kg m^2";
  res.coriolis.definition =
      "max over the box of sqrt(sum_k ||Gamma_k(q)||_2^2); ||C(q, qd)||_2 <= k_C ||qd||_2 for "
      "every qd";
  res.gravity = branch_and_bound(dm, Quantity::gravity, root, res.subdivided_joints, settings);
  res.gravity.name = "k_g";
  res.gravity.unit = "N m";
  res.gravity.definition = "max over the box of ||g(q)||_2";

  // Sampled values with lib/puma560/dynamics (an independent algorithm) against the enclosures.
  res.samples = samples;
  res.sampled_lambda_min = INFINITY;
  res.sampled_lambda_max = -INFINITY;
  struct Partial {
    double lmin = INFINITY, lmax = -INFINITY, kc = 0, kg = 0, ratio = 0;
    long outside = 0;
  };
  const int chunks = 64;
  std::vector<Partial> parts(chunks);
  parallel_for(chunks, settings.threads, [&](long c) {
    Partial& p = parts[static_cast<std::size_t>(c)];
    for (long i = c; i < samples; i += chunks) {
      SplitMix64 stream = stream_generator(seed, 7, static_cast<std::uint64_t>(i));
      JointVector q;
      for (int k = 0; k < 6; ++k) q[k] = lower[k] + (upper[k] - lower[k]) * stream.uniform();
      const Matrix6 A = joint_space_inertia(dm, q);
      Eigen::SelfAdjointEigenSolver<Matrix6> es(A, Eigen::EigenvaluesOnly);
      const auto gam = christoffel_symbols(dm, q);
      double kc2 = 0;
      for (const Matrix6& G : gam) {
        const double s = Eigen::JacobiSVD<Matrix6>(G).singularValues()(0);
        kc2 += s * s;
      }
      const double kc = std::sqrt(kc2);
      const double kg = gravity_torque(dm, q).norm();
      JointVector qd;
      for (int k = 0; k < 6; ++k) qd[k] = 2 * stream.uniform() - 1;
      const double ratio =
          Eigen::JacobiSVD<Matrix6>(coriolis_matrix(dm, q, qd)).singularValues()(0) / qd.norm();
      p.lmin = std::min(p.lmin, es.eigenvalues()(0));
      p.lmax = std::max(p.lmax, es.eigenvalues()(5));
      p.kc = std::max(p.kc, kc);
      p.kg = std::max(p.kg, kg);
      p.ratio = std::max(p.ratio, ratio);
      // lib/puma560/dynamics rounds too: allow 1e-12 relative.
      const double t = 1e-12;
      if (es.eigenvalues()(0) < res.lambda_min.certified_lower * (1 - t) ||
          es.eigenvalues()(5) > res.lambda_max.certified_upper * (1 + t) ||
          kc > res.coriolis.certified_upper * (1 + t) ||
          ratio > res.coriolis.certified_upper * (1 + t) ||
          kg > res.gravity.certified_upper * (1 + t))
        ++p.outside;
    }
  });
  for (const Partial& p : parts) {
    res.sampled_lambda_min = std::min(res.sampled_lambda_min, p.lmin);
    res.sampled_lambda_max = std::max(res.sampled_lambda_max, p.lmax);
    res.sampled_k_C = std::max(res.sampled_k_C, p.kc);
    res.sampled_k_g = std::max(res.sampled_k_g, p.kg);
    res.sampled_coriolis_ratio = std::max(res.sampled_coriolis_ratio, p.ratio);
    res.samples_outside += p.outside;
  }
  return res;
}

}  // namespace puma::lyapunov
