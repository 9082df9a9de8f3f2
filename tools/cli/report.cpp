// puma report: the main job. Runs every step of report_steps.hpp (the verification, the
// check-dh guard, the analysis programs, the ten experiments and their stress variants with
// the claims table and their figures, the golden comparisons, ...) into one report folder, with a
// progress display on stderr, and writes summary.json, timing.json, report.md and the
// self-contained index.html from the steps' own outputs (report_document.hpp).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "check_dh_report.hpp"
#include "child_process.hpp"
#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/model/model.hpp"
#include "puma560/model_check/check_dh.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/in_progress_marker.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/output/printable.hpp"
#include "puma560/scenario/scenario.hpp"
#include "report_document.hpp"
#include "report_steps.hpp"
#include "verification.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma report --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "the main job: every check and analysis, into one report folder",
    .description = R"(Runs the whole verification and writes the report: the kinematics and dynamics
verification, the check-dh guard, ik_verify, singularity_map, workspace, the ten
thesis experiments and their stress variants with the claims table (reference and
stress-variant columns) and their figures, worst_case, lyapunov_check, gain_margins,
the equation audit (with the generated errata), the comparison of the chapter-2
control structures and the golden comparisons (the analysis programs are found next
to this binary). Each step writes into DIR/<step>/, emptied first (its own JSON,
Markdown, figures, stdout.txt and stderr.txt); then DIR/summary.json (every headline
number and the status of every step), timing.json, report.md and the self-contained
index.html are generated from those files. A
progress line on stderr shows the running step, its elapsed time and its own
progress. --quick uses tiny sample counts (two shortened experiments) for tests.
While it runs, DIR/IN_PROGRESS says so and DIR holds no summary.json, report.md or
index.html (an earlier run's are removed at the start); SIGINT or SIGTERM stops the
running step's program too and leaves IN_PROGRESS saying where it stopped.)",
    .notes = {R"(Exit status: 0 when every step ran and every check passed (a thesis claim that does
not hold is a finding, not a failure), 1 when a check failed or a step could not
run, 2 on bad usage or a write that failed; killed by the signal when interrupted.)"},
};

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kReportDir = "reports/latest";

// The documents that say a report is complete: removed when a run starts, written last.
const std::vector<std::string> kDocuments = {"summary.json", "timing.json", "report.md",
                                             "index.html"};

std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    const std::size_t cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) last = line;
  }
  return last;
}

// The progress display: one line per step; on a terminal the running step's line shows its
// elapsed time and the last progress line the program printed on stderr.
class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(isatty(2)) {}
  void start(std::size_t k, const std::string& name) {
    k_ = k;
    name_ = name;
    t0_ = Clock::now();
    if (!quiet_ && !tty_) std::cerr << "[" << k_ << "/" << total_ << "] " << name_ << " ...\n";
  }
  void tick(const std::string& detail) {
    if (quiet_ || !tty_) return;
    std::string line = "[" + std::to_string(k_) + "/" + std::to_string(total_) + "] " + name_ +
                       "  " + std::to_string(static_cast<int>(elapsed())) + " s  " + detail;
    if (line.size() > 110) line.resize(110);
    std::cerr << "\r\033[K" << line << std::flush;
  }
  void finish(const StepOutcome& o) {
    if (quiet_) return;
    std::ostringstream s;
    s << "[" << k_ << "/" << total_ << "] " << name_ << ": " << o.status << " ("
      << significant(o.seconds, 3) << " s)";
    if (!o.message.empty()) s << " — " << o.message;
    std::cerr << (tty_ ? "\r\033[K" : "") << s.str() << "\n";
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  std::size_t total_, k_ = 0;
  bool quiet_, tty_;
  std::string name_;
  Clock::time_point t0_;
};

// Runs argv with stdout and stderr in `dir`/stdout.txt and stderr.txt, stopped with the
// report (child_process.hpp); returns the exit code (-1 when it could not start, 128 + signal
// when killed).
int run_process(const std::vector<std::string>& argv, const fs::path& dir, Progress& progress) {
  const fs::path err = dir / "stderr.txt";
  return run_child(argv, dir / "stdout.txt", err, [&] { progress.tick(last_line(err)); });
}

fs::path bin_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : self.parent_path();
}

std::string tail_of(const fs::path& p, std::size_t lines) {
  std::ifstream in(p);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string s;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    s += all[i] + " ";
  return s;
}

// Two of the ten scenarios, shortened, for --quick (the claims table then evaluates what
// these runs can show; the others are "not evaluable").
void write_quick_scenarios(const fs::path& source, const fs::path& dir) {
  fs::create_directories(dir);
  for (const char* name : {"planar_dnl_case1", "sphere_passive_case1"}) {
    Scenario s =
        load_scenario_file((source / "scenarios" / (std::string(name) + ".json")).string());
    s.simulation.end_time_s = 4.0;  // both: through the contact onset and some sliding
    write_file_atomically(dir / (std::string(name) + ".json"), scenario_to_json(s));
  }
}

// The processor time [s] used so far by this process and by the child processes it has waited
// for (user + system): a step's share of it does not depend on what else the machine runs,
// unlike its wall-clock time.
double cpu_seconds_used() {
  double total = 0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (getrusage(who, &u) != 0) continue;
    for (const timeval& tv : {u.ru_utime, u.ru_stime})
      total += static_cast<double>(tv.tv_sec) + 1e-6 * static_cast<double>(tv.tv_usec);
  }
  return total;
}

StepOutcome run_step(const ReportStep& step, const ReportSettings& settings, Progress& progress) {
  const fs::path dir = fs::path(settings.out_dir) / step.name;
  // A step's folder holds this run's files only: what an earlier report left there (a
  // claims.json, a figure) must not stand beside this run's outcome as if it were its own.
  fs::remove_all(dir);
  fs::create_directories(dir);
  StepOutcome o;
  const auto t0 = Clock::now();
  const double cpu0 = cpu_seconds_used();
  try {
    if (step.runner == StepRunner::builtin_verify) {
      VerifySettings vs;
      vs.samples = std::stoull(step.args.at(0));
      const Json summary = run_verification(default_model(), vs);
      write_verification_files(summary, dir.string());
      write_file_atomically(dir / "stdout.txt", summary_table(summary));
      o.exit_code = all_checks_pass(summary) ? 0 : 1;
    } else if (step.runner == StepRunner::builtin_check_dh) {
      const DhCheckReport r =
          check_dh(embedded_model_json(), "<embedded lib/puma560/model/puma560_akb.json>",
                   reference_entries(), reference_description());
      write_file_atomically(dir / "check_dh.json", dump_json(check_dh_json(r)));
      write_file_atomically(dir / "check_dh.md", check_dh_markdown(r));
      o.exit_code = r.pass() ? 0 : 1;
    } else if (step.runner == StepRunner::script) {
      // The figures: the plot script on every experiment folder of thesis_claims, the
      // reference runs and the stress variants (thesis_claims/variants/<run>).
      const fs::path claims = fs::path(settings.out_dir) / "thesis_claims";
      std::vector<fs::path> runs;
      for (const fs::path& folder : {claims, claims / "variants"})
        if (fs::is_directory(folder))
          for (const auto& e : fs::directory_iterator(folder))
            if (fs::exists(e.path() / "trace.csv")) runs.push_back(e.path());
      std::sort(runs.begin(), runs.end());
      int failures = 0;
      for (const fs::path& run : runs) {
        if (InterruptForwarding::received()) break;
        const int rc = run_process({step.program, run.string()}, dir, progress);
        if (rc != 0) ++failures;
      }
      o.exit_code = failures == 0 && !runs.empty() ? 0 : 1;
      if (runs.empty())
        o.message = "no experiment traces to plot";
      else if (failures)
        o.message =
            std::to_string(failures) + " of " + std::to_string(runs.size()) + " plots failed";
    } else {
      const fs::path binary = bin_dir() / step.program;
      if (!fs::exists(binary)) {
        o.status = "error";
        o.exit_code = -1;
        o.message = "program " + binary.string() + " not built";
      } else {
        std::vector<std::string> argv = {binary.string()};
        argv.insert(argv.end(), step.args.begin(), step.args.end());
        argv.emplace_back("--out");
        argv.push_back(dir.string());
        o.exit_code = run_process(argv, dir, progress);
      }
    }
  } catch (const WriteError&) {
    throw;  // the report cannot be written: exit 2, not a failed step
  } catch (const std::exception& e) {
    o.exit_code = -1;
    o.message = e.what();
  }
  o.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  o.cpu_seconds = cpu_seconds_used() - cpu0;
  if (o.status.empty()) {
    if (o.exit_code == 0)
      o.status = step.kind == StepKind::check ? "pass" : "ran";
    else if (o.exit_code == 1 &&
             (step.kind == StepKind::check || step.runner == StepRunner::script))
      o.status = "fail";
    else
      o.status = "error";
  }
  if (o.message.empty() && o.status == "fail") o.message = "the check failed (exit 1)";
  if (o.message.empty() && o.status == "error")
    o.message =
        "exit status " + std::to_string(o.exit_code) + ": " + tail_of(dir / "stderr.txt", 3);
  return o;
}

// The steps --only names, in its order: comma-separated, each a step of `all`, none twice,
// at least one (an empty selection would be a report of nothing that passes).
std::vector<ReportStep> selected_steps(const std::vector<ReportStep>& all,
                                       const std::string& only) {
  std::vector<ReportStep> kept;
  std::set<std::string> seen;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = only.find(',', start);
    const std::string name = only.substr(start, comma == std::string::npos ? comma : comma - start);
    if (name.empty())
      throw UsageError("--only: empty step name in '" + printable(only) +
                       "' (expected comma-separated step names, e.g. verify,check_dh)");
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const ReportStep& x) { return x.name == name; });
    if (it == all.end()) throw UsageError("--only: no step '" + printable(name) + "'");
    if (!seen.insert(name).second) throw UsageError("--only: step '" + name + "' given twice");
    kept.push_back(*it);
    if (comma == std::string::npos) return kept;
    start = comma + 1;
  }
}

// Stops the report after a signal was forwarded to its running step: the folder keeps its
// IN_PROGRESS mark (saying so) and no summary, and the report dies of the signal.
[[noreturn]] void stop_interrupted(int signal, const fs::path& out, const std::string& step) {
  const std::string note = "puma report was interrupted by signal " + std::to_string(signal) +
                           " (" + strsignal(signal) + ") during the step '" + step +
                           "': the files here are not a complete result.";
  try {
    note_output_run_interrupted(out, note);
  } catch (const WriteError&) {
    // The mark written at the start stays, which says the same.
  }
  std::cerr << "puma report: " << note << "\n";
  die_of(signal);
}

// The options of `puma report` as given.
struct ReportOptions {
  std::optional<std::string> out;
  bool quick = false;
  std::uint64_t threads = 0;  // 0: not given
  std::optional<std::string> only;
  std::optional<std::string> source;
  bool quiet = false;
};

void declare_report_options(CommandOptions& o, ReportOptions& s) {
  add_out_option(o, "the report folder (created); default reports/latest", s.out);
  o.flag("--quick", "tiny sample counts: seconds, for the test suite", s.quick);
  add_integer_option(o, "--threads", "N", "threads of each analysis program; default 2", 1, 64,
                     s.threads);
  add_text_option(o, "--only", "STEPS",
                  "comma-separated step names to run, each once (the report covers only\n"
                  "them)",
                  s.only);
  add_text_option(o, "--source", "DIR",
                  "the data tree (scenarios/, tools/, tests/golden/traces); default the\n"
                  "installed share/puma560 or the source tree this binary was built from",
                  s.source);
  o.flag("--quiet", "no progress display", s.quiet);
}

int run_report(const ReportOptions& given) {
  ReportSettings s;
  s.quick = given.quick;
  if (given.threads != 0) s.threads = static_cast<int>(given.threads);
  s.out_dir = given.out.value_or(kReportDir);
  s.source_dir = given.source.value_or(puma::data_directory().string());
  if (!fs::exists(fs::path(s.source_dir) / "scenarios"))
    throw UsageError("--source: '" + printable(s.source_dir) + "' has no scenarios/ folder");
  std::vector<ReportStep> steps = report_steps(s);
  if (given.only) steps = selected_steps(steps, *given.only);
  check_only_this_reports_inputs(steps);

  std::error_code ec;
  fs::create_directories(s.out_dir, ec);
  if (ec || !fs::is_directory(s.out_dir))
    throw UsageError("--out: cannot create '" + printable(s.out_dir) + "'");
  const fs::path out(s.out_dir);
  // Until the documents are written, the folder says the report is in progress and holds no
  // summary of an earlier run beside the new step folders.
  begin_output_run(out, "puma report", kDocuments);
  const InterruptForwarding forwarding;
  if (s.quick) write_quick_scenarios(s.source_dir, out / "quick_scenarios");

  Progress progress(steps.size(), given.quiet);
  std::vector<StepOutcome> outcomes;
  Json timing = Json::array();
  const auto t0 = Clock::now();
  const double cpu_start = cpu_seconds_used();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    progress.start(i + 1, steps[i].name);
    outcomes.push_back(run_step(steps[i], s, progress));
    if (const int signal = InterruptForwarding::received())
      stop_interrupted(signal, out, steps[i].name);
    progress.finish(outcomes.back());
    timing.push_back({{"step", steps[i].name},
                      {"seconds", outcomes.back().seconds},
                      {"cpu_seconds", outcomes.back().cpu_seconds}});
  }
  const Json summary = report_summary(steps, outcomes, s);
  write_file_atomically(
      out / "timing.json",
      dump_json(Json{{"total_seconds", std::chrono::duration<double>(Clock::now() - t0).count()},
                     {"total_cpu_seconds", cpu_seconds_used() - cpu_start},
                     {"steps", timing}}));
  write_file_atomically(out / "report.md", report_markdown_document(summary, steps, s.out_dir));
  write_file_atomically(out / "index.html", report_html_document(summary, steps, s.out_dir));
  write_file_atomically(out / "summary.json", dump_json(summary));  // the last: the verdict
  finish_output_run(out);
  const bool pass = summary.at("pass").get<bool>();
  std::cout << "report: " << (pass ? "PASS" : "FAIL") << " (" << steps.size() << " steps) -> "
            << printable(s.out_dir) << "/index.html, report.md, summary.json\n";
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (!outcome_ok(outcomes[i]))
      std::cout << "  " << steps[i].name << ": " << outcomes[i].status << " — "
                << printable_message(outcomes[i].message) << "\n";
  return pass ? 0 : 1;
}

}  // namespace

Command report_command() {
  return make_command("report", kHelp, declare_report_options, run_report);
}

}  // namespace puma::cli
