// monte_carlo: the Monte Carlo robustness study (issue 19, item 4; draws.hpp, shards.hpp,
// certified_check.hpp, report.hpp). `monte_carlo [options]` runs every draw (or, with
// --shard K/N, the draws i with i mod N == K); `monte_carlo merge DIR... --out DIR` combines
// the shards into the files of a one-machine run, byte for byte. Exit status: 0 when it ran,
// 1 when a draw's residual exceeds worst_case's KKT-verified local maximum, 2 on bad usage or
// bad input
// (also: shards that do not form one study), 3 on an internal error.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "output.hpp"
#include "parallel.hpp"
#include "program_options.hpp"
#include "puma560/model/build_info.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/output/in_progress_marker.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/sim/simulate.hpp"
#include "report.hpp"

namespace fs = std::filesystem;
using namespace puma::analysis;
using namespace puma::monte_carlo;

namespace {

const char* kDescription =
    "The Monte Carlo robustness study: for each reference experiment (every scenario file of\n"
    "the scenario folder) and each model-error level x, N random estimates (each inertial\n"
    "parameter scaled independently by 1 + delta, delta uniform within +-x %, seeded from\n"
    "(--seed, experiment, x, draw index): the per-parameter box of SPEC.md's worst-case\n"
    "studies, not SPEC's uniform 'model error of x %'); the distributions of the settled RMS force "
    "error, the\n"
    "settled tangential and free-phase position errors and the peak torque / limit, and the\n"
    "divergence rate. Writes OUT/monte_carlo.json, OUT/monte_carlo.md,\n"
    "OUT/histograms/<experiment>_x<x>.svg, and the raw results OUT/draws.csv and OUT/shard.json;\n"
    "with --shard K/N only the raw results of the draws i with i mod N == K, which\n"
    "`monte_carlo merge` combines into the files of a one-machine run. No file depends on\n"
    "--threads. OUT/timing.json: the CPU time a draw spends (machine-dependent). A run first\n"
    "removes these files of an earlier study from OUT and marks OUT with IN_PROGRESS until its\n"
    "last file is written.\n";

const char* kMerge = "combine shard folders (of one study) into the files of a one-machine run";

const HelpFooter kFooter{
    .exit_statuses = {
        .check_failed = "when a draw's residual exceeds worst_case's KKT-verified local maximum",
        .bad_input =
            "bad input (also shards of different studies, overlapping or missing shards)"}};

const char* kDefaultWorstCase = "reports/worst_case/worst_case.json";

// The files this program writes in OUT (and every OUT/histograms/*.svg): removed before a run
// writes new ones, so that no file of an earlier study stays next to them.
const std::vector<std::string> kOwnFiles = {"monte_carlo.json", "monte_carlo.md", "draws.csv",
                                            "shard.json", "timing.json"};

struct Options {
  std::string scenarios = (puma::data_directory() / "scenarios").string();
  fs::path out = "reports/monte_carlo";
  std::uint64_t samples = 1000;
  std::uint64_t seed = 1;
  int threads = 2;
  std::vector<int> percents = {50, 100};
  std::vector<std::string> experiments;  // empty: every scenario file
  double end_time_s = 0;
  std::string shard = "0/1";
  // worst_case's output: given, it must be readable; by default it is used when it exists.
  std::string worst_case = kDefaultWorstCase;
  bool worst_case_given = false;
  bool no_worst_case = false;  // --no-worst-case: no check, even if the default file exists
  bool quiet = false;
  std::vector<std::string> shard_folders;  // merge
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scenario name as the files name it: letters, digits, '_', '-', '.' (not first), so that
// it is a plain file name and a CSV field, SVG text and a Markdown cell as it stands.
bool plain_name(const std::string& n) {
  if (n.empty() || n.size() > 100 || n[0] == '.') return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

// The experiments (sorted) and their fingerprints.
std::vector<ExperimentFile> experiment_files(const Options& o) {
  if (!fs::is_directory(o.scenarios))
    throw InputError("--scenarios: no scenario folder '" + puma::printable(o.scenarios) + "'");
  std::vector<std::string> names = o.experiments;
  if (names.empty())
    for (const auto& entry : fs::directory_iterator(o.scenarios))
      if (entry.is_regular_file() && entry.path().extension() == ".json")
        names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  if (names.empty())
    throw InputError("--scenarios: no scenario file in '" + puma::printable(o.scenarios) + "'");
  std::vector<ExperimentFile> files;
  for (const std::string& n : names) {
    if (!plain_name(n))
      throw InputError(
          (o.experiments.empty() ? "--scenarios: scenario file '" : "--experiments: '") +
          puma::printable(n) + (o.experiments.empty() ? ".json'" : "'") +
          ": a name is letters, digits, '_', '-' and '.' (not first), at most 100");
    const fs::path p = fs::path(o.scenarios) / (n + ".json");
    if (!fs::is_regular_file(p))
      throw InputError("--experiments: no scenario '" + puma::printable(n) + "' in '" +
                       puma::printable(o.scenarios) + "'");
    files.push_back({n, fmt::format("{:016x}", fnv1a64(slurp(p)))});
  }
  return files;
}

// The reference experiments (exact model), built once: each draw replaces the estimate.
std::vector<puma::Experiment> load_experiments(const Options& o, const StudySettings& s) {
  std::vector<puma::Experiment> out;
  for (const ExperimentFile& e : s.experiments) {
    try {
      out.push_back(reference_experiment(
          puma::load_scenario_file((fs::path(o.scenarios) / (e.name + ".json")).string()),
          s.end_time_s));
    } catch (const puma::ScenarioError& err) {
      throw InputError(err.what());
    }
    try {  // a run longer than the scenario's step and trace limits: refused before any draw
      puma::validate(out.back().scenario.simulation);
    } catch (const std::invalid_argument& err) {
      throw InputError(std::string(s.end_time_s > 0 ? "--end-time: " : "") + "scenario '" + e.name +
                       "': " + err.what());
    }
  }
  return out;
}

std::string program_id() {
  return fmt::format("monte_carlo {} {}", puma::build_version(), puma::build_commit());
}

// Runs the draws of the shard on the pool; fills `timing`.
std::vector<Draw> run_draws(const Options& o, const StudySettings& s,
                            const std::vector<puma::Experiment>& scenarios, std::string& timing) {
  std::vector<Draw> draws;
  for (std::size_t e = 0; e < scenarios.size(); ++e)
    for (const int x : s.percents)
      for (std::uint64_t i = s.shard.index; i < s.samples; i += s.shard.count)
        draws.push_back({.experiment = s.experiments[e].name,
                         .percent = x,
                         .index = i,
                         .seed = draw_seed(s.seed, s.experiments[e].name, x, i)});
  std::vector<std::size_t> scenario_of(draws.size());
  for (std::size_t k = 0; k < draws.size(); ++k)
    for (std::size_t e = 0; e < scenarios.size(); ++e)
      if (s.experiments[e].name == draws[k].experiment) scenario_of[k] = e;
  std::vector<DrawTiming> times(draws.size());
  const auto start = std::chrono::steady_clock::now();
  std::mutex log;
  parallel_for(
      draws.size(), o.threads,
      [&](std::size_t k) {
        Draw& d = draws[k];
        d.metrics = run_draw(scenarios[scenario_of[k]], d.percent, d.seed, &times[k]);
      },
      1,
      [&](std::size_t done, std::size_t n) {
        if (!o.quiet && (done % 50 == 0 || done == n))
          fmt::print(stderr, "monte_carlo: {}/{} draws\n", done, n);
      });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  DrawTiming sum;
  for (const DrawTiming& t : times) {
    sum.build_s += t.build_s;
    sum.simulate_s += t.simulate_s;
    sum.metrics_s += t.metrics_s;
  }
  const double n = draws.empty() ? 1.0 : double(draws.size());
  timing = fmt::format(
      "{{\n  \"draws\": {},\n  \"threads\": {},\n  \"wall_s\": {},\n  \"per_draw_build_s\": {},\n"
      "  \"per_draw_simulate_s\": {},\n  \"per_draw_metrics_s\": {},\n"
      "  \"per_draw_overhead_s\": {},\n  \"per_draw_times\": \"thread CPU seconds\"\n}}\n",
      draws.size(), o.threads, puma::round_trip(wall), puma::round_trip(sum.build_s / n),
      puma::round_trip(sum.simulate_s / n), puma::round_trip(sum.metrics_s / n),
      puma::round_trip((sum.build_s + sum.metrics_s) / n));
  if (!o.quiet)
    fmt::print(
        stderr,
        "monte_carlo: {} draws in {:.1f} s wall on {} threads; per draw (CPU) {:.5f} s build, "
        "{:.3f} s simulate, {:.4f} s metrics\n",
        draws.size(), wall, o.threads, sum.build_s / n, sum.simulate_s / n, sum.metrics_s / n);
  return draws;
}

// worst_case's bounds: --worst-case FILE must be readable; by default the file is used
// when it exists; --no-worst-case: none.
WorstCaseBounds load_bounds(const Options& o) {
  if (o.no_worst_case) return {};
  if (o.worst_case_given || fs::exists(o.worst_case)) return read_worst_case(o.worst_case);
  return {};
}

// Removes the files of an earlier study from OUT and marks OUT as being written.
void begin_output(const Options& o) {
  create_output_folder(o.out);
  check_output_writable(o.out, ".monte_carlo_probe");
  std::error_code ec;
  if (fs::is_directory(o.out / "histograms", ec))
    for (const auto& entry : fs::directory_iterator(o.out / "histograms"))
      if (entry.is_regular_file() && entry.path().extension() == ".svg") fs::remove(entry.path());
  puma::begin_output_run(o.out, "monte_carlo", kOwnFiles);
}

// Writes the files of a complete study (one run, or merged shards): the raw results first,
// so a failure of the check leaves them for `merge`. Returns the exit status.
int write_study(const Options& o, const StudySettings& s, const std::vector<Draw>& draws,
                const ResidualChecker& checker) {
  const std::string csv = draws_csv(draws);
  write_file(o.out / "draws.csv", csv);
  write_file(o.out / "shard.json", manifest_json(s, csv));
  const std::vector<ResidualCheck> checks = checker.check(draws, s.percents);
  const std::vector<LevelSummary> levels = summarise(s, draws);
  create_output_folder(o.out / "histograms");
  for (const LevelSummary& l : levels) write_file(o.out / histogram_file(l), histogram_svg(l));
  write_file(o.out / "monte_carlo.md", study_markdown(s, levels, checks));
  write_file(o.out / "monte_carlo.json", study_json(s, levels, checks, checker.loaded()));
  int exceeded = 0;
  for (const ResidualCheck& c : checks) {
    if (!c.exceeds()) continue;
    ++exceeded;
    fmt::print(stderr, "monte_carlo: {} at {} %, direction {}, draw {}: sup |f| / bound = {}: {}\n",
               c.experiment, c.percent, c.direction, c.index, puma::significant(c.largest_ratio, 4),
               kExceeds);
  }
  if (!o.quiet) {
    for (const LevelSummary& l : levels)
      fmt::print(
          "{:<24} x = {:>3} %: {} draws, {:.1f} % diverged or failed, settled RMS force "
          "error median {}\n",
          l.experiment, l.percent, l.draws, 100 * l.divergence_rate,
          l.metrics[0].count ? puma::significant(l.metrics[0].quantiles[3], 3) : "n/a");
    fmt::print(
        "residual checks (experiment, x, direction) against worst_case: {}; above its "
        "KKT-verified local maximum: {}\n",
        checks.size(), exceeded);
  }
  puma::finish_output_run(o.out);
  return exceeded > 0 ? 1 : kExitOk;
}

std::vector<std::string> names_of(const StudySettings& s) {
  std::vector<std::string> names;
  for (const ExperimentFile& e : s.experiments) names.push_back(e.name);
  return names;
}

int run_study(const Options& o) {
  StudySettings s{.program = program_id(),
                  .seed = o.seed,
                  .samples = o.samples,
                  .percents = o.percents,
                  .end_time_s = o.end_time_s};
  s.shard = parse_shard(o.shard);
  s.experiments = experiment_files(o);
  const std::vector<puma::Experiment> scenarios = load_experiments(o, s);
  // Everything the check after the run needs, read and built before it.
  const ResidualChecker checker(s.shard.count == 1 ? load_bounds(o) : WorstCaseBounds{},
                                names_of(s), o.scenarios);
  if (s.shard.count > 1 && !o.no_worst_case && (o.worst_case_given || fs::exists(o.worst_case)))
    read_worst_case(o.worst_case);  // a shard does not check, but a bad file is said now
  begin_output(o);
  std::string timing;
  std::vector<Draw> draws = run_draws(o, s, scenarios, timing);
  std::sort(draws.begin(), draws.end(), draw_before);
  write_file(o.out / "timing.json", timing);
  if (s.shard.count == 1) return write_study(o, s, draws, checker);
  const std::string csv = draws_csv(draws);
  write_file(o.out / "draws.csv", csv);
  write_file(o.out / "shard.json", manifest_json(s, csv));
  puma::finish_output_run(o.out);
  if (!o.quiet)
    fmt::print("shard {}/{}: {} draws written to {}; combine with `monte_carlo merge`\n",
               s.shard.index, s.shard.count, draws.size(), puma::printable(o.out.string()));
  return kExitOk;
}

int run_merge(const Options& o) {
  if (o.shard_folders.empty()) throw InputError("merge needs the shard folders (merge DIR...)");
  std::vector<ShardContents> shards;
  std::error_code ec;
  for (const std::string& f : o.shard_folders) {
    if (fs::exists(o.out, ec) && fs::equivalent(o.out, f, ec))
      throw InputError("--out: '" + puma::printable(o.out.string()) + "' is the shard folder '" +
                       puma::printable(f) + "' (merge would overwrite its draws)");
    shards.push_back(read_shard(f));
  }
  auto [settings, draws] = merge_shards(shards);
  if (settings.program != program_id())
    throw InputError("the shards were written by '" + settings.program + "', this is '" +
                     program_id() + "'");
  Options current = o;
  current.experiments.clear();
  for (const ExperimentFile& e : settings.experiments) current.experiments.push_back(e.name);
  const std::vector<ExperimentFile> here = experiment_files(current);
  for (std::size_t i = 0; i < here.size(); ++i)
    if (here[i].fingerprint != settings.experiments[i].fingerprint)
      throw InputError("--scenarios: scenario '" + here[i].name +
                       "' differs from the one the shards ran");
  const ResidualChecker checker(load_bounds(o), names_of(settings), o.scenarios);
  begin_output(o);
  return write_study(o, settings, draws, checker);
}

void add_study_options(CLI::App& app, Options& o) {
  add_scenarios_option(app, o.scenarios);
  add_out_option(app, o.out);
  add_samples_option(app, o.samples, 1, 1'000'000, "random model errors per experiment and x");
  add_seed_option(app, o.seed);
  add_threads_option(app, o.threads, 256);
  add_value_option(app,
                   {.name = "--percents",
                    .placeholder = "X1,X2",
                    .help = "the model-error levels x (each parameter within +-x %)",
                    .range = "integers in [1, 100], at most 8",
                    .default_text = "50,100",
                    .check = list_of(8, integer_in(1, 100))},
                   [&o](const std::string& v) {
                     o.percents.clear();
                     for (const std::string& x : split_list(v)) o.percents.push_back(std::stoi(x));
                     std::sort(o.percents.begin(), o.percents.end());
                     // By value: 50, 050 and +50 are one level.
                     const auto twice = std::adjacent_find(o.percents.begin(), o.percents.end());
                     if (twice != o.percents.end())
                       throw InputError("--percents: " + std::to_string(*twice) + " given twice");
                   });
  add_name_list_option(app, "--experiments", o.experiments, 100, "NAME,...",
                       "only these scenarios of the folder (names without .json)",
                       "every scenario file");
  const NumberRange run_length{
      .lo = 0, .hi = 1000, .lo_open = true, .what = "a run length", .unit = "s"};
  add_number_option(app, "--end-time", o.end_time_s, run_length, "T",
                    "every run ends at T (short studies for the tests); a T beyond a "
                    "scenario's max_steps or max_trace_samples (about 180 s at the "
                    "shipped 1e-4 s step) is refused before any draw",
                    "each scenario's end time");
  add_value_option(app,
                   {.name = "--shard",
                    .placeholder = "K/N",
                    .help = "run only the draws i with i mod N == K (raw results only; see merge)",
                    .range = "0 <= K < N <= 1000000",
                    .default_text = "0/1"},
                   [&o](const std::string& v) {
                     parse_shard(v);
                     o.shard = v;
                   });
}

int run(int argc, char** argv) {
  Options o;
  ProgramApp app("monte_carlo", kDescription, kFooter);
  app.fallthrough();  // merge DIR... --out DIR: the options are accepted after the mode
  add_study_options(app, o);
  CLI::Option* worst_case = add_path_option(
      app, "--worst-case", o.worst_case, "FILE",
      "worst_case.json whose KKT-verified local maxima every draw's residual is checked against "
      "(by default used when it exists; without it the check says 'not checked')");
  CLI::Option* no_worst_case =
      app.add_flag("--no-worst-case", o.no_worst_case,
                   "no residual check (it says 'not checked'), even if the default file exists");
  no_worst_case->excludes(worst_case);
  add_quiet_option(app, o.quiet, "no summary or progress");
  CLI::App* merge = app.add_subcommand("merge", kMerge);
  set_help(*merge, footer_text(kFooter));
  merge->add_option("shards", o.shard_folders, "the shard folders")->type_name("DIR...");
  parse(app, argc, argv);
  o.worst_case_given = worst_case->count() > 0;
  if (merge->parsed()) {
    // The study's settings come from the shards: an option that would change them is refused.
    for (const char* name :
         {"--samples", "--seed", "--percents", "--experiments", "--end-time", "--shard"})
      if (app.get_option(name)->count() > 0)
        throw InputError(std::string(name) + " does not apply to merge (the shards' settings do)");
    return run_merge(o);
  }
  return run_study(o);
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("monte_carlo", [&] { return run(argc, argv); });
}
