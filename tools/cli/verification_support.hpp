// What the kinematics and the dynamics checks of `puma verify` share: the portable random
// generator behind the seeded states, the short number format of the one-line summaries,
// and the JSON shape of one check. Internal to the verification (verification*.cpp).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "json_output.hpp"
#include "puma560/model/model.hpp"
#include "verification.hpp"

namespace puma::cli {

// Uniform doubles from mt19937_64 (fully specified by the standard, unlike the
// distributions), so a seed gives the same states with every standard library.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 engine_;
};

// n joint configurations uniform inside the model's joint limits, from Uniform(seed).
std::vector<JointVector> random_states(const Model& model, std::uint64_t n, std::uint64_t seed);

// How a check's value is compared with its threshold: a deviation must stay at most the
// threshold, a margin (e.g. the smallest eigenvalue of A) at least.
enum class Comparison { at_most, at_least };

// One entry of "checks": id, title, reference, metric, value, threshold, comparison
// ("<=" or ">="), pass, summary, details.
Json check(const std::string& id, const std::string& title, const std::string& reference,
           const std::string& metric, double value, double threshold, bool pass,
           const std::string& summary, Json details, Comparison comparison = Comparison::at_most);

// The dynamics checks of run_verification(), in order (verification_dynamics.cpp).
std::vector<Json> dynamics_checks(const Model& model, const VerifySettings& settings);

// The settings of the dynamics checks, for "settings" in the summary.
Json dynamics_settings(const VerifySettings& settings);

}  // namespace puma::cli
