// thesis_claims: runs the thesis' Ch. 3 experiments (every scenario file of a folder: the
// reference runs) and the stress variants of a variants folder (its manifest variants.json,
// variants_manifest.hpp), and evaluates the claims of §3.3.4, §3.4.4 and §3.5 on them
// (claims.hpp, variant_claims.hpp), writing
//   OUT/claims.json, OUT/claims.md, OUT/<scenario>/summary.json + trace.csv per reference run
//   and OUT/variants/<variant>/summary.json + trace.csv per variant.
// Reference runs and variants share one thread pool (--threads); results are sorted by
// scenario name (variants: the manifest's order), so the output is byte-identical for any
// thread count. Exit status: 0 when it ran (whatever the verdicts, and whether or not each
// variant demonstrates its finding), 2 on bad usage or bad input (the message names the
// file), 3 on internal errors.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "claims.hpp"
#include "claims_report.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "path_component.hpp"
#include "program_options.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/model/build_info.hpp"  // PUMA_VERSION, PUMA_GIT_COMMIT
#include "puma560/model/data_directory.hpp"
#include "puma560/model/model.hpp"
#include "puma560/scenario/scenario.hpp"
#include "variant_claims.hpp"
#include "variants_manifest.hpp"

namespace fs = std::filesystem;
namespace pa = puma::analysis;

namespace {

// Bad usage or bad input: exit 2.
using puma::analysis::InputError;
using puma::analysis::write_file;

struct Options {
  fs::path scenarios = puma::data_directory() / "scenarios";
  fs::path variants;  // empty: <scenarios>/variants when that folder exists
  bool no_variants = false;
  fs::path out = "reports/thesis_claims";
  int threads = 2;
};

const char* kDescription =
    "Runs every scenario file (*.json) of the scenario folder: the reference runs; and the\n"
    "stress variants listed by the manifest variants.json of the variants folder (format\n"
    "puma560-variants/1, every *.json of the folder listed, each the variant of one reference\n"
    "run). Evaluates the thesis' Ch. 3 claims on the reference runs, then on the reference set\n"
    "with each variant in place of its reference run, and checks that each variant\n"
    "demonstrates the finding its manifest entry states.\n"
    "Writes OUT/claims.json (format puma560-thesis-claims/2), OUT/claims.md,\n"
    "OUT/<scenario>/summary.json + trace.csv and OUT/variants/<variant>/summary.json +\n"
    "trace.csv (OUT relative to the current folder); the output does not depend on --threads.\n";

const puma::analysis::HelpFooter kFooter{
    .prints =
        "Prints the claims table (reference and stress-variant columns) on stdout and one\n"
        "progress line per finished experiment on stderr.",
    .exit_statuses = {
        .ran = "(even when claims do not hold or a variant does not demonstrate its finding)"}};

// The options, in --help order.
void declare_options(CLI::App& app, Options& o) {
  pa::add_scenarios_option(app, o.scenarios);
  CLI::Option* variants =
      pa::add_path_option(app, "--variants", o.variants, "DIR",
                          "the variants folder (default <scenarios>/variants when it exists)");
  app.add_flag("--no-variants", o.no_variants, "runs no variant")->excludes(variants);
  pa::add_out_option(app, o.out);
  pa::add_threads_option(app, o.threads, 256);
}

struct Job {
  std::string file;  // file name inside its folder
  fs::path dir;      // where its summary.json and trace.csv go, under OUT
  puma::Experiment experiment;
  puma::claims::ExperimentFacts facts;
  std::exception_ptr error;
};

// The *.json files of `dir` (but `except`), sorted; InputError when it is not a folder.
std::vector<fs::path> json_files(const fs::path& dir, const std::string& what,
                                 const std::string& except = "") {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(what + " folder '" + dir.string() + "' does not exist or is not a folder");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename().string() != except)
      files.push_back(e.path());
  if (ec)
    throw InputError("cannot list the " + what + " folder '" + dir.string() + "': " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

Job load_job(const fs::path& p) {
  Job j;
  j.file = p.filename().string();
  try {
    const puma::Scenario s = puma::load_scenario_file(p.string());
    j.experiment = puma::make_experiment(s, p.parent_path().string());
  } catch (const puma::ScenarioError& e) {
    throw InputError(e.what());
  } catch (const puma::ModelError& e) {  // names the scenario file and its key 'model'
    throw InputError(e.what());
  }
  return j;
}

// The outputs in OUT besides the run folders (stdout.txt and stderr.txt: what `puma report`
// keeps of this program's streams in its step folder).
// With `puma report`'s files around them (its step folder and the report's own) and the
// in-progress mark: a run named IN_PROGRESS left a mark on a completed run.
const std::initializer_list<std::string_view> kOwnOutputs = {
    "claims.json", "claims.md",   "variants",     "stdout.txt", "stderr.txt",
    "IN_PROGRESS", "timing.json", "summary.json", "report.md",  "index.html"};

// Loads and builds every experiment of the folder, sorted by scenario name.
std::vector<Job> load_jobs(const fs::path& dir, const fs::path& out) {
  const std::vector<fs::path> files = json_files(dir, "scenario");
  if (files.empty()) throw InputError("no scenario file (*.json) in '" + dir.string() + "'");
  std::vector<Job> jobs;
  for (const fs::path& p : files) jobs.push_back(load_job(p));
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
    return a.experiment.scenario.name < b.experiment.scenario.name;
  });
  // Two names that differ only in case would share a folder on a case-insensitive file system.
  for (std::size_t i = 0; i < jobs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (puma::analysis::same_file_name_ignoring_case(jobs[i].experiment.scenario.name,
                                                       jobs[k].experiment.scenario.name))
        throw InputError("files " + jobs[k].file + " and " + jobs[i].file +
                         " have the same scenario name '" + jobs[i].experiment.scenario.name +
                         "' (names are compared ignoring case)");
  // A name from a file never leaves OUT nor lands on the program's own outputs.
  for (Job& j : jobs)
    j.dir = puma::analysis::output_path_for_name(out, j.experiment.scenario.name,
                                                 (dir / j.file).string(), "name", kOwnOutputs);
  return jobs;
}

std::string read_text(const fs::path& p) {
  return puma::io::read_data_file<InputError>(p.string(), puma::io::kMaxDataFileBytes,
                                              "variants manifest");
}

struct Variants {
  std::vector<puma::claims::VariantEntry> entries;
  std::vector<Job> jobs;  // in the manifest's order
};

// The variants of folder `dir` (its manifest and its scenario files), checked against the
// reference runs `reference`.
Variants load_variants(const fs::path& dir, const std::vector<Job>& reference,
                       const fs::path& out) {
  const std::string manifest_file(puma::claims::kVariantsManifestFile);
  const std::vector<fs::path> files = json_files(dir, "variants", manifest_file);
  const fs::path manifest = dir / manifest_file;
  std::error_code ec;
  if (!fs::exists(manifest, ec))  // one that is not a regular file is refused by read_text
    throw InputError(manifest.string() + ": no variants manifest (every variant folder has one)");
  Variants v;
  std::vector<std::string> names, reference_names;
  for (const fs::path& p : files) names.push_back(p.filename().string());
  for (const Job& j : reference) reference_names.push_back(j.experiment.scenario.name);
  try {
    v.entries = puma::claims::parse_variants_manifest(read_text(manifest), manifest.string(),
                                                      puma::claims::claim_ids());
    puma::claims::check_variants_folder(v.entries, manifest.string(), names, reference_names);
  } catch (const puma::claims::ManifestError& e) {
    throw InputError(e.what());
  }
  for (const puma::claims::VariantEntry& e : v.entries) {
    Job j = load_job(dir / e.file);
    const std::string& name = j.experiment.scenario.name;
    for (const std::string& r : reference_names)
      if (puma::analysis::same_file_name_ignoring_case(name, r))
        throw InputError((dir / e.file).string() + ": its scenario name '" + name +
                         "' is the name of a reference scenario");
    for (const Job& other : v.jobs)
      if (puma::analysis::same_file_name_ignoring_case(other.experiment.scenario.name, name))
        throw InputError("variant files " + other.file + " and " + j.file +
                         " have the same scenario name '" + name + "'");
    j.dir = puma::analysis::output_path_for_name(out / "variants", name, (dir / e.file).string(),
                                                 "name", {"IN_PROGRESS"});
    v.jobs.push_back(std::move(j));
  }
  return v;
}

// Runs one experiment, writes its summary and trace, keeps only its facts (the trace is big).
void run_job(Job& job, const puma::claims::Criteria& criteria) {
  puma::ExperimentOptions eo;
  eo.settle_window_s = criteria.settle_window_s;
  const puma::ExperimentResult r = puma::run_experiment(job.experiment, eo);
  fs::create_directories(job.dir);
  write_file(job.dir / "summary.json", puma::summary_json(job.experiment, r));
  write_file(job.dir / "trace.csv", puma::trace_csv(r.rows));
  job.facts =
      puma::claims::extract_facts(job.experiment.scenario, job.experiment.model.torque_limits_N_m(),
                                  r.summary, r.rows, criteria);
  job.facts.file = job.file;
}

// Runs every job on `threads` threads (a job at a time each, in order of the list); the error of
// the first failed job (in list order) is rethrown once every job has run.
void run_all(std::vector<Job*>& jobs, int threads, const puma::claims::Criteria& criteria) {
  std::mutex progress;
  std::size_t done = 0;
  puma::analysis::parallel_for(
      jobs.size(), threads,
      [&](std::size_t i) {
        Job& job = *jobs[i];
        const auto t0 = std::chrono::steady_clock::now();
        try {
          run_job(job, criteria);
        } catch (...) {
          job.error = std::current_exception();
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::lock_guard<std::mutex> lock(progress);
        ++done;
        const puma::claims::ExperimentFacts& f = job.facts;
        if (job.error)
          std::cerr << fmt::format("[{}/{}] {}: internal error ({:.1f} s)\n", done, jobs.size(),
                                   job.experiment.scenario.name, s);
        else
          std::cerr << fmt::format("[{}/{}] {}: {} at t = {:.4g} s ({:.1f} s){}{}\n", done,
                                   jobs.size(), f.name, f.status, f.reached_s, s,
                                   f.message.empty() ? "" : ": ", f.message);
        std::cerr << std::flush;
        if (job.error) std::rethrow_exception(job.error);
      },
      1);
}

// The variants folder to run: --variants, else <scenarios>/variants when it exists, else none.
std::optional<fs::path> variants_folder(const Options& o) {
  if (o.no_variants) return std::nullopt;
  if (!o.variants.empty()) return o.variants;
  std::error_code ec;
  const fs::path d = o.scenarios / "variants";
  if (fs::is_directory(d, ec)) return d;
  return std::nullopt;
}

int run(int argc, char** argv) {
  const Options o = pa::parse_program<Options>(argc, argv, "thesis_claims", kDescription, kFooter,
                                               declare_options);
  std::vector<Job> reference = load_jobs(o.scenarios, o.out);
  const std::optional<fs::path> variants_dir = variants_folder(o);
  Variants variants;
  if (variants_dir) variants = load_variants(*variants_dir, reference, o.out);
  puma::analysis::create_output_folder(o.out);
  // Every run folder before any run: a name that cannot be a folder there (a file of that
  // name in OUT, a path too long) is bad input now, not an error after minutes of runs.
  for (const std::vector<Job>* jobs : {&reference, &variants.jobs})
    for (const Job& j : *jobs) puma::analysis::create_output_folder(j.dir);
  const puma::claims::Criteria criteria;
  const auto t0 = std::chrono::steady_clock::now();
  // One pool for both: the variants start while the last reference runs finish.
  std::vector<Job*> all;
  for (Job& j : reference) all.push_back(&j);
  for (Job& j : variants.jobs) all.push_back(&j);
  run_all(all, o.threads, criteria);
  std::vector<puma::claims::ExperimentFacts> facts;
  facts.reserve(reference.size());
  for (const Job& j : reference) facts.push_back(j.facts);
  std::vector<puma::claims::VariantRun> runs;
  for (std::size_t k = 0; k < variants.jobs.size(); ++k)
    runs.push_back({.entry = variants.entries[k], .facts = variants.jobs[k].facts});
  const puma::claims::ClaimsTable table =
      puma::claims::evaluate_claims_table(facts, runs, criteria);
  const puma::claims::Provenance provenance{PUMA_VERSION, PUMA_GIT_COMMIT};
  write_file(o.out / "claims.json", puma::claims::claims_json(table, criteria, provenance));
  write_file(o.out / "claims.md", puma::claims::claims_markdown(table, criteria, provenance));
  std::cout << puma::claims::claims_terminal_table(table);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(stderr,
             "thesis_claims: {} reference experiments and {} variants ({}) in {:.1f} s ({} "
             "threads); wrote {} and {}\n",
             reference.size(), variants.jobs.size(), variants_dir ? variants_dir->string() : "none",
             s, o.threads, (o.out / "claims.json").string(), (o.out / "claims.md").string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("thesis_claims", [&] { return run(argc, argv); });
}
