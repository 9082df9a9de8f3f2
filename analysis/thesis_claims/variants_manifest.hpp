// The manifest of the stress variants, scenarios/variants/variants.json (format
// "puma560-variants/1"). The reference runs (scenarios/*.json) make the open choices that give
// the thesis' laws a fair chance (SPEC.md, "Reference runs and variants"); each variant file
// makes one other choice, and the manifest says which reference run it replaces, which choice
// it changes, the finding it demonstrates and that finding in checkable form:
//
//   {"format": "puma560-variants/1",
//    "variants": [{"file": "planar_dnl_case1_unilateral.json",
//                  "variant_of": "planar_dnl_case1",
//                  "choice": "contact model",
//                  "finding": "one sentence",
//                  "expect": {"status": "diverged",
//                             "claims": {"11": "does not hold"}}}]}
//
// Every key is required except inside "expect", which needs at least one of "status" (one
// status or a list of accepted ones: "completed", "diverged", "failed") and "claims" (claim id
// -> the verdict of that claim under the variant: "holds", "does not hold", "not evaluable
// (run diverged)"). Unknown and duplicate keys are rejected; every error names the file and
// the key. No I/O here: the caller reads the file and lists the folder.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "claims.hpp"

namespace puma::claims {

inline constexpr std::string_view kVariantsFormat = "puma560-variants/1";
inline constexpr std::string_view kVariantsManifestFile = "variants.json";

// Bad manifest or a manifest that does not match its folder: "<file>: key '<key>': <what>" or
// "<file>: <what>".
struct ManifestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The finding of a variant, machine-checkably: the run's status is one of `status` (empty:
// not checked), and each listed claim has the given verdict under the variant.
struct VariantExpectation {
  std::vector<std::string> status;
  std::vector<std::pair<std::string, Verdict>> claims;  // in the manifest's order
};

struct VariantEntry {
  std::string file;        // scenario file name inside the variants folder
  std::string variant_of;  // the scenario name of the reference run it replaces
  std::string choice;      // the open choice it changes, e.g. "contact model"
  std::string finding;     // what it demonstrates, one sentence
  VariantExpectation expect;
};

// Parses the manifest text; `origin` (the file's path) starts every message. `claim_ids` are
// the ids an expectation may name (those of evaluate_claims). Throws ManifestError.
std::vector<VariantEntry> parse_variants_manifest(const std::string& text,
                                                  const std::string& origin,
                                                  const std::vector<std::string>& claim_ids);

// Checks the manifest against its folder: every listed file exists (`files`: the *.json names
// of the folder, the manifest excluded), is listed once, every file of the folder is listed,
// and every variant_of names one of `reference_names`. Throws ManifestError.
void check_variants_folder(const std::vector<VariantEntry>& entries, const std::string& origin,
                           const std::vector<std::string>& files,
                           const std::vector<std::string>& reference_names);

// The ids of every claim, in the table's order.
std::vector<std::string> claim_ids();

}  // namespace puma::claims
