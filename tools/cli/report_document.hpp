// The report documents of the main job, generated from the steps' own output files and
// nothing else: summary.json (every headline number, the status of every step;
// deterministic: no dates or timings, which go to timing.json), report.md, and the
// self-contained index.html (tables, inline SVG, PNG as data URIs, the claims table, the
// equation audit, pass/fail at the top).
#pragma once

#include <string>
#include <vector>

#include "json_output.hpp"
#include "report_steps.hpp"

namespace puma::cli {

struct StepOutcome {
  std::string status;  // "pass", "fail" (a check failed), "ran" (analysis ran), "error"
  int exit_code = 0;
  double seconds = 0;
  std::string message;  // why, for "fail" and "error"
};

bool outcome_ok(const StepOutcome& o);

// summary.json of the report folder `dir`, from the steps and their outcomes.
Json report_summary(const std::vector<ReportStep>& steps, const std::vector<StepOutcome>& outcomes,
                    const ReportSettings& settings);

// report.md and index.html from the summary and the files in `dir`.
std::string report_markdown_document(const Json& summary, const std::vector<ReportStep>& steps,
                                     const std::string& dir);
std::string report_html_document(const Json& summary, const std::vector<ReportStep>& steps,
                                 const std::string& dir);

}  // namespace puma::cli
