// What a reader of the report came for, read from the steps' own JSON outputs (never from
// their text): the thesis claims that hold and do not hold in the reference runs, the runs
// that diverged or failed, what each stress variant shows (thesis_claims/claims.json), and
// the checks that passed. The page's findings panel renders these (report_document.cpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "json_output.hpp"

namespace puma::cli {

struct ClaimFinding {
  std::string id;        // "1a", ...
  std::string text;      // the thesis' statement
  std::string verdict;   // of the reference runs: "holds", "does not hold", "not evaluable (...)"
  std::string measured;  // what was measured, in words and numbers
  std::string thesis_value;
};

// A run (a reference experiment or a stress variant) that did not complete.
struct StoppedRun {
  std::string name;
  bool variant = false;
  std::string status;  // "diverged", "failed"
  double reached_s = 0, planned_end_s = 0;
  std::string message;
  std::vector<std::string> expected_statuses;  // a variant's expected ones (expect.status)
};

struct VariantFinding {
  std::string name, variant_of, choice, finding;
  std::string status;  // of its run
  bool demonstrates_finding = false;
};

struct ClaimsFindings {
  std::vector<ClaimFinding> claims;
  std::vector<StoppedRun> stopped_runs;
  std::vector<VariantFinding> variants;
  int reference_runs = 0;
};

// thesis_claims/claims.json of the report folder `dir`; nullopt when the step did not run or
// its file is missing or unreadable.
std::optional<ClaimsFindings> read_claims_findings(const std::filesystem::path& dir);

// The file's JSON, or a discarded value when it is missing or not JSON.
Json read_json_file(const std::filesystem::path& file);

}  // namespace puma::cli
