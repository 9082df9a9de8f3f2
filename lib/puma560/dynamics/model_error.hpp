// The controller's estimate of the model (SPEC.md): the true parameters scaled by
// (1 + epsilon) ("x % model error", epsilon = x / 100), or perturbed parameter by parameter,
// from a vector or a seeded random draw inside a box. Friction, kinematics and options are
// copied from the true model.
#pragma once

#include <cstdint>

#include "puma560/dynamics/regressor.hpp"

namespace puma {

// Every inertial parameter (masses, first moments, inertias, rotor inertias) times (1 + e).
// Throws std::invalid_argument unless e is finite and > -1.
DynamicModel scaled_model(const DynamicModel& truth, double error_fraction);

// chi_k (1 + delta_k). Throws std::invalid_argument on a non-finite delta.
DynamicModel perturbed_model(const DynamicModel& truth, const ParameterVector& relative_error);

// delta_k uniform in [-box_fraction, box_fraction], from a seeded generator (the same seed
// gives the same model on every platform: the draw uses its own portable generator).
ParameterVector random_relative_error(double box_fraction, std::uint64_t seed);

}  // namespace puma
