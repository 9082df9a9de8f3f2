#include "interval_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace puma::lyapunov {

IntervalMatrix congruence(const Eigen::MatrixXd& V, const IntervalMatrix& X) {
  const int n = X.rows, m = static_cast<int>(V.cols());
  IntervalMatrix XV(n, m), out(m, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      Interval s(0.0);
      for (int k = 0; k < n; ++k) s += X(i, k) * V(k, j);
      XV(i, j) = s;
    }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      Interval s(0.0);
      for (int k = 0; k < n; ++k) s += XV(k, j) * V(k, i);
      out(i, j) = s;
    }
  return out;
}

IntervalMatrix multiply(const IntervalMatrix& X, const IntervalMatrix& Y) {
  IntervalMatrix out(X.rows, Y.cols);
  for (int i = 0; i < X.rows; ++i)
    for (int j = 0; j < Y.cols; ++j) {
      Interval s(0.0);
      for (int k = 0; k < X.cols; ++k) s += X(i, k) * Y(k, j);
      out(i, j) = s;
    }
  return out;
}

IntervalMatrix transpose(const IntervalMatrix& X) {
  IntervalMatrix out(X.cols, X.rows);
  for (int i = 0; i < X.rows; ++i)
    for (int j = 0; j < X.cols; ++j) out(j, i) = X(i, j);
  return out;
}

Eigen::MatrixXd midpoints(const IntervalMatrix& X) {
  Eigen::MatrixXd m(X.rows, X.cols);
  for (int i = 0; i < X.rows; ++i)
    for (int j = 0; j < X.cols; ++j) m(i, j) = 0.5 * (X(i, j).lower() + X(i, j).upper());
  return m;
}

bool interval_cholesky_pd(const IntervalMatrix& X) {
  const int n = X.rows;
  IntervalMatrix L(n, n);
  for (int j = 0; j < n; ++j) {
    Interval d = X(j, j);
    for (int k = 0; k < j; ++k) d -= boost::numeric::square(L(j, k));
    if (!(d.lower() > 0)) return false;
    const Interval Ljj = boost::numeric::sqrt(d);
    L(j, j) = Ljj;
    for (int i = j + 1; i < n; ++i) {
      Interval s = X(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / Ljj;
    }
  }
  return true;
}

namespace {

// B - t G (sign +1) or t G - B (sign -1) PD?
bool shifted_pd(const IntervalMatrix& B, const IntervalMatrix& G, double t, int sign) {
  IntervalMatrix X(B.rows, B.cols);
  for (int i = 0; i < B.rows; ++i)
    for (int j = 0; j <= i; ++j) X(i, j) = sign > 0 ? B(i, j) - G(i, j) * t : G(i, j) * t - B(i, j);
  return interval_cholesky_pd(X);
}

// Largest t with B - t G PD (sign +1), or with -(B) - t' G PD for t' = -t (sign -1 handled by
// the callers through negation of the bracket).
double bisect(const IntervalMatrix& B, const IntervalMatrix& G, int sign, int iterations) {
  // Work on lambda_min of sign * B: f(t) = "sign B - t G PD", monotone in t (G ~ I PD).
  const int n = B.rows;
  IntervalMatrix S(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) S(i, j) = sign > 0 ? B(i, j) : -B(i, j);
  // Bracket: hi from the midpoint's smallest eigenvalue, lo from Gershgorin (G ~ I).
  Eigen::MatrixXd mid = midpoints(S);
  mid = (0.5 * (mid + mid.transpose())).eval();
  const Eigen::VectorXd ev =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(mid, Eigen::EigenvaluesOnly).eigenvalues();
  double hi = ev.minCoeff();
  double lo = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    Interval r(0.0);
    for (int j = 0; j < n; ++j)
      if (j != i) r += Interval(boost::numeric::norm(S(i, j)));
    lo = std::min(lo, (S(i, i) - r).lower());
  }
  const double scale = std::max(1e-300, std::abs(ev.maxCoeff()) + std::abs(ev.minCoeff()));
  lo = std::min(lo, hi) - 1e-12 * scale;
  auto ok = [&](double t) { return shifted_pd(S, G, t, +1); };
  bool found = false;
  for (int tries = 0; tries < 6; ++tries) {
    if (ok(lo)) {
      found = true;
      break;
    }
    lo -= (hi - lo) + 1e-9 * scale;
  }
  if (!found) return -std::numeric_limits<double>::infinity();
  if (ok(hi)) return hi;  // hi certified: no need to bisect (hi is an estimate of the true min)
  for (int it = 0; it < iterations; ++it) {
    const double m = 0.5 * (lo + hi);
    if (ok(m))
      lo = m;
    else
      hi = m;
  }
  return lo;
}

}  // namespace

double certified_lambda_min_lower(const IntervalMatrix& B, const IntervalMatrix& G,
                                  int iterations) {
  return bisect(B, G, +1, iterations);
}

double certified_lambda_max_upper(const IntervalMatrix& B, const IntervalMatrix& G,
                                  int iterations) {
  // lambda_max(X) < t  <=>  lambda_min(-X) > -t.
  return -bisect(B, G, -1, iterations);
}

}  // namespace puma::lyapunov
