#include "puma560/dynamics/model_error.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace puma {

DynamicModel scaled_model(const DynamicModel& truth, double e) {
  if (!std::isfinite(e) || e <= -1)
    throw std::invalid_argument("model error fraction must be finite and > -1");
  return with_parameters(truth, parameter_vector(truth) * (1 + e));
}

DynamicModel perturbed_model(const DynamicModel& truth, const ParameterVector& relative_error) {
  if (!relative_error.allFinite())
    throw std::invalid_argument("relative parameter error has a non-finite entry");
  return with_parameters(
      truth, parameter_vector(truth).cwiseProduct(ParameterVector::Ones() + relative_error));
}

ParameterVector random_relative_error(double box, std::uint64_t seed) {
  if (!std::isfinite(box) || box < 0)
    throw std::invalid_argument("box fraction must be finite and >= 0");
  // std::mt19937_64's output is specified by the standard; the distributions are not, so
  // map its 53 high bits to [0, 1) by hand.
  std::mt19937_64 rng(seed);
  ParameterVector delta;
  for (int k = 0; k < kParameterCount; ++k) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    delta[k] = box * (2 * u - 1);
  }
  return delta;
}

}  // namespace puma
