// The Routh-Hurwitz test of a real polynomial a0 s^d + a1 s^(d-1) + ... + ad (a0 > 0): the first
// column of the Routh array; the number of its sign changes is the number of roots with a positive
// real part (when no first-column entry vanishes, else the polynomial is reported as marginal).
#pragma once

#include <complex>
#include <vector>

namespace puma::gain_margins {

struct RouthResult {
  std::vector<double> first_column;
  int sign_changes = 0;   // roots in the open right half-plane
  bool singular = false;  // a zero in the first column (a root on or symmetric about the jw axis)
  bool stable() const noexcept { return !singular && sign_changes == 0; }
};

// coefficients: highest power first. Throws std::invalid_argument when empty or a0 == 0.
RouthResult routh_hurwitz(const std::vector<double>& coefficients);

// The roots of the polynomial (companion-matrix eigenvalues), highest power first.
std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coefficients);

}  // namespace puma::gain_margins
