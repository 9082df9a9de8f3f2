// thesis_claims: runs the thesis' Ch. 3 experiments (every scenario file of a folder) and
// evaluates the claims of §3.3.4, §3.4.4 and §3.5 on them (claims.hpp), writing
//   OUT/claims.json, OUT/claims.md, and OUT/<scenario>/summary.json + trace.csv per run.
// Experiments run in parallel (--threads); results are sorted by scenario name, so the
// output is byte-identical for any thread count. Exit status: 0 when it ran (whatever the
// verdicts), 2 on bad usage or bad input (the message names the file), 3 on internal errors.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "claims.hpp"
#include "claims_report.hpp"
#include "experiment/experiment.hpp"
#include "model/model.hpp"
#include "output.hpp"
#include "program_options.hpp"
#include "scenario/scenario.hpp"
#if __has_include("model/build_info.hpp")
#include "model/build_info.hpp"  // PUMA_VERSION, PUMA_GIT_COMMIT (else: compile definitions of puma560)
#include "model/data_directory.hpp"
#endif

namespace fs = std::filesystem;

namespace {

// Bad usage or bad input: exit 2.
using puma::analysis::InputError;
using puma::analysis::write_file;

struct Options {
  fs::path scenarios = puma::data_directory() / "scenarios";
  fs::path out = "reports/thesis_claims";
  int threads = 2;
};

const char* kHelp =
    "usage: thesis_claims [--scenarios DIR] [--out DIR] [--threads N]\n"
    "\n"
    "Runs every scenario file (*.json) of DIR (default: scenarios/ of the data folder, the\n"
    "installed share/puma560 or the source tree this binary was built from) and evaluates\n"
    "the thesis' Ch. 3 claims on the runs.\n"
    "Writes OUT/claims.json (format puma560-thesis-claims/1), OUT/claims.md and\n"
    "OUT/<scenario>/summary.json + trace.csv (default OUT: reports/thesis_claims, relative to\n"
    "the current folder). --threads N (default 2) experiments run at once; the output does\n"
    "not depend on N. Prints the claims table on stdout and one progress line per finished\n"
    "experiment on stderr.\n"
    "Exit status: 0 when it ran (even when claims do not hold), 2 on bad usage or bad input,\n"
    "3 on an internal error.\n";

Options parse_options(int argc, char** argv) {
  Options o;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--scenarios") {
          o.scenarios = value();
        } else if (a == "--out") {
          o.out = value();
        } else if (a == "--threads") {
          const std::string v = value();
          std::size_t used = 0;
          int n = 0;
          try {
            n = std::stoi(v, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used != v.size() || n < 1)
            throw InputError("--threads expects a positive integer, got '" + v + "'");
          o.threads = n;
        } else {
          return false;
        }
        return true;
      });
  return o;
}

struct Job {
  std::string file;  // file name inside the scenario folder
  puma::Experiment experiment;
  puma::claims::ExperimentFacts facts;
  std::exception_ptr error;
};

// Loads and builds every experiment of the folder, sorted by scenario name.
std::vector<Job> load_jobs(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("scenario folder '" + dir.string() + "' does not exist or is not a folder");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  if (ec)
    throw InputError("cannot list the scenario folder '" + dir.string() + "': " + ec.message());
  if (files.empty()) throw InputError("no scenario file (*.json) in '" + dir.string() + "'");
  std::sort(files.begin(), files.end());
  std::vector<Job> jobs;
  for (const fs::path& p : files) {
    Job j;
    j.file = p.filename().string();
    try {
      const puma::Scenario s = puma::load_scenario_file(p.string());
      j.experiment = puma::make_experiment(s, p.parent_path().string());
    } catch (const puma::ScenarioError& e) {
      throw InputError(e.what());
    } catch (const puma::ModelError& e) {
      throw InputError(p.string() + ": " + e.what());
    }
    jobs.push_back(std::move(j));
  }
  std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
    return a.experiment.scenario.name < b.experiment.scenario.name;
  });
  for (std::size_t i = 1; i < jobs.size(); ++i)
    if (jobs[i].experiment.scenario.name == jobs[i - 1].experiment.scenario.name)
      throw InputError("files " + jobs[i - 1].file + " and " + jobs[i].file +
                       " have the same scenario name '" + jobs[i].experiment.scenario.name + "'");
  return jobs;
}

// Runs one experiment, writes its summary and trace, keeps only its facts (the trace is big).
void run_job(Job& job, const fs::path& out, const puma::claims::Criteria& criteria) {
  puma::ExperimentOptions eo;
  eo.settle_window_s = criteria.settle_window_s;
  const puma::ExperimentResult r = puma::run_experiment(job.experiment, eo);
  const fs::path dir = out / job.experiment.scenario.name;
  fs::create_directories(dir);
  write_file(dir / "summary.json", puma::summary_json(job.experiment, r));
  write_file(dir / "trace.csv", puma::trace_csv(r.rows));
  job.facts =
      puma::claims::extract_facts(job.experiment.scenario, job.experiment.model.torque_limits_N_m(),
                                  r.summary, r.rows, criteria);
  job.facts.file = job.file;
}

void run_all(std::vector<Job>& jobs, const fs::path& out, int threads,
             const puma::claims::Criteria& criteria) {
  std::atomic<std::size_t> next{0};
  std::mutex progress;
  std::size_t done = 0;
  auto worker = [&]() {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        run_job(jobs[i], out, criteria);
      } catch (...) {
        jobs[i].error = std::current_exception();
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::lock_guard<std::mutex> lock(progress);
      ++done;
      const puma::claims::ExperimentFacts& f = jobs[i].facts;
      char buf[512];
      if (jobs[i].error) {
        std::snprintf(buf, sizeof buf, "[%zu/%zu] %s: internal error (%.1f s)\n", done, jobs.size(),
                      jobs[i].experiment.scenario.name.c_str(), s);
      } else {
        std::snprintf(buf, sizeof buf, "[%zu/%zu] %s: %s at t = %.4g s (%.1f s)%s%s\n", done,
                      jobs.size(), f.name.c_str(), f.status.c_str(), f.reached_s, s,
                      f.message.empty() ? "" : ": ", f.message.c_str());
      }
      std::cerr << buf << std::flush;
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  pool.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (Job& j : jobs)
    if (j.error) std::rethrow_exception(j.error);
}

int run(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  std::vector<Job> jobs = load_jobs(o.scenarios);
  puma::analysis::create_output_folder(o.out);
  const puma::claims::Criteria criteria;
  const auto t0 = std::chrono::steady_clock::now();
  run_all(jobs, o.out, o.threads, criteria);
  std::vector<puma::claims::ExperimentFacts> facts;
  facts.reserve(jobs.size());
  for (const Job& j : jobs) facts.push_back(j.facts);
  const std::vector<puma::claims::Claim> claims = puma::claims::evaluate_claims(facts, criteria);
  const puma::claims::Provenance provenance{PUMA_VERSION, PUMA_GIT_COMMIT};
  write_file(o.out / "claims.json", puma::claims::claims_json(facts, claims, criteria, provenance));
  write_file(o.out / "claims.md",
             puma::claims::claims_markdown(facts, claims, criteria, provenance));
  std::cout << puma::claims::claims_terminal_table(claims);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "thesis_claims: %zu experiments in %.1f s (%d threads); wrote %s and %s\n",
               jobs.size(), s, o.threads, (o.out / "claims.json").string().c_str(),
               (o.out / "claims.md").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("thesis_claims", [&] { return run(argc, argv); });
}
