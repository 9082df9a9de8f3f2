// Renders the evaluated claims (claims.hpp): claims.json (format "puma560-thesis-claims/1"),
// claims.md (tables for the report) and the one-screen terminal summary. Deterministic: no
// times, no paths beyond the scenario file names; the same inputs give the same bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "claims.hpp"

namespace puma::claims {

inline constexpr std::string_view kClaimsFormat = "puma560-thesis-claims/1";

// What produced the report: the library version and the git commit it was built from.
struct Provenance {
  std::string version = "unknown", commit = "unknown";
};

// `experiments` and `claims` as evaluate_claims returns them (experiments sorted by name).
std::string claims_json(const std::vector<ExperimentFacts>& experiments,
                        const std::vector<Claim>& claims, const Criteria& criteria,
                        const Provenance& provenance = {});
std::string claims_markdown(const std::vector<ExperimentFacts>& experiments,
                            const std::vector<Claim>& claims, const Criteria& criteria,
                            const Provenance& provenance = {});
// id, verdict and measured value per claim, each line cut to `width` characters.
std::string claims_terminal_table(const std::vector<Claim>& claims, std::size_t width = 118);

}  // namespace puma::claims
