// Certified eigenvalue bounds of a set of symmetric matrices given as an interval matrix in a
// near-eigenbasis (Rump-style verification by an interval Cholesky factorisation).
//
// Let S be any set of symmetric n x n matrices and V a nonsingular-or-not double matrix (in
// practice the eigenvectors of a member, computed in double). If an interval matrix B encloses
// V^T X V for every X in S and G encloses V^T V, then for a double t:
//   the interval Cholesky of B - t G succeeds (every pivot's lower end > 0)
//   => every symmetric member of B - t G is positive definite, in particular V^T (X - t I) V
//   => V is nonsingular (a PD matrix is) and, by Sylvester's law of inertia, X - t I is PD
//   => lambda_min(X) > t for every X in S.
// Likewise t G - B PD => lambda_max(X) < t. In the eigenbasis of the box's centre matrix B is
// nearly diagonal, so the Cholesky pivots lose only second-order terms (off-diagonal^2 /
// eigenvalue gap): unlike Weyl's ||radius||_2, the first-order change of the extreme
// eigenvalue, v^T dX v, is counted with its sign structure and no more.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "interval.hpp"

namespace puma::lyapunov {

// A small dense interval matrix (row major).
struct IntervalMatrix {
  int rows = 0, cols = 0;
  std::vector<Interval> a;
  IntervalMatrix() = default;
  IntervalMatrix(int r, int c)
      : rows(r),
        cols(c),
        a(static_cast<std::size_t>(r) * static_cast<std::size_t>(c), Interval(0.0)) {}
  Interval& operator()(int i, int j) {
    return a[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
             static_cast<std::size_t>(j)];
  }
  const Interval& operator()(int i, int j) const {
    return a[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
             static_cast<std::size_t>(j)];
  }
};

// V^T X V (V a point matrix, X n x n), each entry an enclosure.
IntervalMatrix congruence(const Eigen::MatrixXd& V, const IntervalMatrix& X);
// X Y (interval products), X^T.
IntervalMatrix multiply(const IntervalMatrix& X, const IntervalMatrix& Y);
IntervalMatrix transpose(const IntervalMatrix& X);
// The point matrix of the midpoints.
Eigen::MatrixXd midpoints(const IntervalMatrix& X);

// Interval Cholesky on the lower triangle: true => every symmetric matrix whose lower-triangle
// entries lie in X is positive definite.
bool interval_cholesky_pd(const IntervalMatrix& X);

// The largest t found (bisection, `iterations` steps inside a bracket from Gershgorin's
// discs and the midpoint's eigenvalues) with B - t G certified PD: a rigorous lower bound of
// lambda_min over the set B encloses (see above). -infinity if no t could be certified.
double certified_lambda_min_lower(const IntervalMatrix& B, const IntervalMatrix& G,
                                  int iterations = 14);
// The smallest t found with t G - B certified PD: a rigorous upper bound of lambda_max.
// +infinity if none.
double certified_lambda_max_upper(const IntervalMatrix& B, const IntervalMatrix& G,
                                  int iterations = 14);

}  // namespace puma::lyapunov
