#include "support/random_states.hpp"

namespace puma::testing {

std::vector<JointVector> random_configurations(const Model& model, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<JointVector> out(count);
  for (auto& q : out)
    for (int i = 0; i < kDof; ++i) {
      std::uniform_real_distribution<double> d(model.joints[i].lower_limit_rad,
                                               model.joints[i].upper_limit_rad);
      q[i] = d(rng);
    }
  return out;
}

std::vector<JointVector> random_vectors(int count, double limit, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-limit, limit);
  std::vector<JointVector> out(count);
  for (auto& v : out)
    for (int i = 0; i < kDof; ++i) v[i] = d(rng);
  return out;
}

}  // namespace puma::testing
