// The claims table with its two columns: the reference configuration (the claims evaluated on
// the reference runs, claims.hpp) and the stress variants. For a variant V of the reference
// experiment E the claims are evaluated again on the reference set with V in place of E, so
// a comparison claim pairs V with E's partner; each claim that judges E (in the reference
// set) or V (in the substituted set) records V's verdict, the reference verdict on E and the
// claim's verdict over the whole substituted set. Then V's expectation (its finding, from the
// manifest) is checked. Pure: no I/O, identical inputs give identical results.
#pragma once

#include <string>
#include <vector>

#include "claims.hpp"
#include "variants_manifest.hpp"

namespace puma::claims {

// A variant's run: its manifest entry and the facts of its run (facts.name: V's scenario
// name, distinct from every reference name).
struct VariantRun {
  VariantEntry entry;
  ExperimentFacts facts;
};

// One line of a variant's expectation against what its run gave.
struct ExpectationCheck {
  std::string what;      // "status" or "claim 11"
  std::string expected;  // "diverged", "completed or failed", "does not hold"
  std::string measured;  // "diverged at t = 3.07 s", "holds"
  bool met = false;
};

struct VariantResult {
  VariantEntry entry;
  ExperimentFacts facts;
  std::vector<ExpectationCheck> checks;
  bool demonstrates_finding = false;  // every check met
};

struct ClaimsTable {
  std::vector<ExperimentFacts> experiments;  // the reference runs, sorted by name
  std::vector<Claim> claims;                 // reference verdicts, and `variants` filled
  std::vector<VariantResult> variants;       // in the manifest's order
};

// The claims of `reference` and, for each variant, its column. Throws std::invalid_argument
// when a variant's variant_of names no reference experiment or its name is a reference name.
ClaimsTable evaluate_claims_table(std::vector<ExperimentFacts> reference,
                                  const std::vector<VariantRun>& variants,
                                  const Criteria& criteria = {});

// The claims with V's facts substituted for those of V.entry.variant_of (the others kept).
std::vector<ExperimentFacts> substitute(const std::vector<ExperimentFacts>& reference,
                                        const VariantRun& variant);

// True when `e` judges the experiment `name` (alone or in a pair).
bool judges(const Evaluation& e, const std::string& name);

}  // namespace puma::claims
