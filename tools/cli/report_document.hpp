// The report documents of the main job, generated from the steps' own output files and
// nothing else: summary.json (every headline number, the status of every step;
// deterministic: no dates or timings, which go to timing.json), report.md, and the
// self-contained index.html (the findings first, then the steps table, the key figures and
// one section per step: tables, inline SVG, PNG as data URIs).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "json_output.hpp"
#include "report_steps.hpp"

namespace puma::cli {

struct StepOutcome {
  std::string status;  // "pass", "fail" (a check failed), "ran" (analysis ran), "error"
  int exit_code = 0;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // user + system time of the report and its child processes
  std::string message;     // why, for "fail" and "error"
};

bool outcome_ok(const StepOutcome& o);

// A step's status as the report documents print it: "PASS", "FAIL", "ran", "ERROR".
std::string status_word(const std::string& status);

// The bytes of the file `p`; "" when it is missing or unreadable (a step that did not write it).
std::string read_file(const std::filesystem::path& p);

// summary.json of the report folder `dir`, from the steps and their outcomes.
Json report_summary(const std::vector<ReportStep>& steps, const std::vector<StepOutcome>& outcomes,
                    const ReportSettings& settings);

// A headline value as the report shows it: 4 significant digits, yes/no, "n/a" for null, an
// object as "key: value, ...".
std::string headline_value_text(const Json& v);

// The step's figure files in the report folder `dir`, in order: the listed names, and for the
// figures step every PNG under thesis_claims/<run>/figures/, then
// thesis_claims/variants/<run>/figures/.
std::vector<std::filesystem::path> step_figure_files(const ReportStep& step,
                                                     const std::filesystem::path& dir);

// report.md (report_document.cpp) and index.html (report_page.cpp) from the summary and the files
// in `dir`.
std::string report_markdown_document(const Json& summary, const std::vector<ReportStep>& steps,
                                     const std::string& dir);
std::string report_html_document(const Json& summary, const std::vector<ReportStep>& steps,
                                 const std::string& dir);

}  // namespace puma::cli
