// Seeded random joint states for tests and benchmarks (the same states in every run).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "puma560/model/model.hpp"

namespace puma::testing {

// Uniform inside the model's joint limits.
std::vector<JointVector> random_configurations(const Model& model, int count, std::uint64_t seed);

// Uniform in [-limit, limit] per joint (joint rates, accelerations).
std::vector<JointVector> random_vectors(int count, double limit, std::uint64_t seed);

}  // namespace puma::testing
