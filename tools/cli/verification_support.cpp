#include "verification_support.hpp"

namespace puma::cli {

std::vector<JointVector> random_states(const Model& model, std::uint64_t n, std::uint64_t seed) {
  Uniform u(seed);
  const JointVector lo = model.lower_limits_rad(), hi = model.upper_limits_rad();
  std::vector<JointVector> out(n);
  for (JointVector& q : out)
    for (int j = 0; j < kDof; ++j) q[j] = u(lo[j], hi[j]);
  return out;
}

Json check(const std::string& id, const std::string& title, const std::string& reference,
           const std::string& metric, double value, double threshold, bool pass,
           const std::string& summary, Json details, Comparison comparison) {
  Json c = {{"id", id},
            {"title", title},
            {"reference", reference},
            {"metric", metric},
            {"value", value},
            {"threshold", threshold},
            {"comparison", comparison == Comparison::at_most ? "<=" : ">="},
            {"pass", pass},
            {"summary", summary},
            {"details", std::move(details)}};
  return c;
}

}  // namespace puma::cli
