// Renders the claims table (variant_claims.hpp): claims.json (format
// "puma560-thesis-claims/2"), claims.md (tables for the report) and the one-screen terminal
// summary, each with the two columns: the reference configuration and the stress variants.
// Deterministic: no times, no paths beyond the scenario file names; the same inputs give the
// same bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "claims.hpp"
#include "variant_claims.hpp"

namespace puma::claims {

inline constexpr std::string_view kClaimsFormat = "puma560-thesis-claims/2";

// What produced the report: the library version and the git commit it was built from.
struct Provenance {
  std::string version = "unknown", commit = "unknown";
};

// `table` as evaluate_claims_table returns it.
std::string claims_json(const ClaimsTable& table, const Criteria& criteria,
                        const Provenance& provenance = {});
std::string claims_markdown(const ClaimsTable& table, const Criteria& criteria,
                            const Provenance& provenance = {});
// Per claim its id, reference verdict, the verdict under each variant (V1, V2, ... in the
// variants' order) and the reference measured value, each line cut to `width` characters;
// then one line per variant: what V<k> is and whether it demonstrates its finding.
std::string claims_terminal_table(const ClaimsTable& table, std::size_t width = 118);

}  // namespace puma::claims
