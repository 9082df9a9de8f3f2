// The steps of the main job (`puma report`): what each runs, with which settings (the
// defaults, sized for a few minutes on 2 cores, or --quick, tiny sample counts for the test
// suite), where it writes, which of its files the report embeds, and which numbers are
// its headline. The steps are data; report.cpp runs them and report_document.cpp renders
// their outputs.
#pragma once

#include <string>
#include <vector>

namespace puma::cli {

enum class StepKind {
  check,     // a pass/fail check: exit 0 pass, 1 fail (verify, check-dh, golden comparisons)
  analysis,  // an analysis program: exit 0 when it ran, whatever it found
};

enum class StepRunner { builtin_verify, builtin_check_dh, program, script };

struct Headline {
  std::string label;
  std::string pointer;  // JSON pointer into the step's JSON file
  std::string unit;
};

struct ReportStep {
  std::string name;  // folder under the report directory, and the HTML section id
  std::string title;
  StepKind kind = StepKind::analysis;
  StepRunner runner = StepRunner::program;
  std::string program;                // binary next to `puma` (program) or script path (script)
  std::vector<std::string> args;      // --out DIR is added by the runner (program steps)
  std::string json;                   // main JSON output, relative to the step folder
  std::vector<std::string> markdown;  // Markdown files embedded in the report
  std::vector<std::string> figures;   // SVG/PNG files (relative, may use <run>/ folders)
  std::vector<Headline> headlines;
};

struct ReportSettings {
  bool quick = false;
  int threads = 2;
  std::string source_dir;  // the source tree (scenarios/, tools/, tests/golden/traces)
  std::string out_dir;     // the report directory
};

std::vector<ReportStep> report_steps(const ReportSettings& s);

// After --only: a step reads another step's output only when that step runs before it in this
// report (else a file of an earlier report would be taken for this one's). Today: monte_carlo
// without worst_case before it runs with --no-worst-case (its check says "not checked").
void check_only_this_reports_inputs(std::vector<ReportStep>& steps);

}  // namespace puma::cli
