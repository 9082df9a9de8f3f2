#include "routh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace puma::gain_margins {

RouthResult routh_hurwitz(const std::vector<double>& coefficients) {
  const std::vector<double>& a = coefficients;  // a[0] s^n + ... + a[n]
  if (a.empty() || a.front() == 0)
    throw std::invalid_argument("routh_hurwitz: leading coefficient is zero");
  const std::size_t d = a.size() - 1;
  const std::size_t width = d / 2 + 1;
  std::vector<std::vector<double>> rows(d + 1, std::vector<double>(width + 1, 0.0));
  for (std::size_t i = 0; i <= d; ++i) rows[i % 2][i / 2] = a[i];
  double scale = 0;
  for (double c : a) scale = std::max(scale, std::abs(c));
  RouthResult r;
  for (std::size_t i = 2; i <= d; ++i) {
    const double p = rows[i - 1][0];
    if (std::abs(p) <= 1e-14 * scale) {
      r.singular = true;
      break;
    }
    for (std::size_t j = 0; j < width; ++j) {
      rows[i][j] = (p * rows[i - 2][j + 1] - rows[i - 2][0] * rows[i - 1][j + 1]) / p;
    }
  }
  for (std::size_t i = 0; i <= d; ++i) r.first_column.push_back(rows[i][0]);
  for (std::size_t i = 0; i + 1 <= d; ++i) {
    const double x = r.first_column[i], y = r.first_column[i + 1];
    if (y == 0 || std::abs(y) <= 1e-14 * scale) r.singular = true;
    if ((x < 0) != (y < 0)) ++r.sign_changes;
  }
  return r;
}

std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coefficients) {
  const std::vector<double>& a = coefficients;
  if (a.empty() || a.front() == 0)
    throw std::invalid_argument("polynomial_roots: leading coefficient is zero");
  const int d = static_cast<int>(a.size()) - 1;
  std::vector<std::complex<double>> out;
  if (d == 0) return out;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(d, d);
  for (int j = 0; j < d; ++j) C(0, j) = -a[static_cast<std::size_t>(j) + 1] / a[0];
  for (int i = 1; i < d; ++i) C(i, i - 1) = 1;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
  for (int i = 0; i < d; ++i) out.push_back(es.eigenvalues()[i]);
  std::sort(out.begin(), out.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
  });
  return out;
}

}  // namespace puma::gain_margins
