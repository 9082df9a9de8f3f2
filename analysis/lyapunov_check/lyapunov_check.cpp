#include "lyapunov_check.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "parallel.hpp"
#include "puma560/model/model.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::lyapunov {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Result run_lyapunov_check(const Settings& s, const Progress& progress) {
  namespace fs = std::filesystem;
  if (s.samples < 1 || s.bound_samples < 0 || s.threads < 1 ||
      s.certification.initial_divisions < 1 || s.certification.max_boxes < 1 ||
      !(s.certification.relative_gap > 0))
    throw std::invalid_argument("lyapunov_check: invalid settings");
  std::vector<std::string> files;
  if (!fs::is_directory(s.scenarios_dir))
    throw std::invalid_argument("scenario folder '" + s.scenarios_dir + "' does not exist");
  for (const auto& entry : fs::directory_iterator(s.scenarios_dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".json" &&
        name.find("passive") != std::string::npos)
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw std::invalid_argument("no *passive*.json scenario in '" + s.scenarios_dir + "'");
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };

  Result res;
  res.settings = s;
  Model model = s.model_file.empty() ? default_model() : load_model_file(s.model_file);
  const DynamicModel dm = dynamic_model(model);
  const JointVector lower = model.lower_limits_rad(), upper = model.upper_limits_rad();

  auto t0 = std::chrono::steady_clock::now();
  say("skew-symmetry of A_dot - 2C at " + std::to_string(s.samples) + " states");
  res.skew = skew_check(dm, lower, upper, s.max_rate_rad_s, s.samples, s.seed, s.threads);
  res.seconds_skew = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<Experiment> experiments;
  for (const std::string& f : files) {
    try {
      experiments.push_back(
          make_experiment(load_scenario_file(f), fs::path(f).parent_path().string()));
    } catch (const std::exception& e) {
      throw std::invalid_argument(f + ": " + e.what());
    }
  }
  res.runs.resize(experiments.size());
  std::mutex m;  // the progress messages
  // One run a work item, on the shared loop: a run that throws (a bad --end-time, say) is an
  // exception of run_lyapunov_check, not std::terminate in a worker thread.
  puma::analysis::parallel_for(
      experiments.size(), s.threads,
      [&](std::size_t i) {
        RunCheckSettings rs;
        rs.end_time_s = s.end_time_s;
        rs.identity_samples = s.identity_samples;
        rs.seed = s.seed;
        res.runs[i] = check_passive_run(experiments[i], rs);
        std::lock_guard<std::mutex> lock(m);
        say("run " + res.runs[i].name + " checked (" + res.runs[i].status + ")");
      },
      1);
  res.seconds_runs = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  say("certifying the bounds by interval arithmetic");
  CertificationSettings cs = s.certification;
  cs.threads = s.threads;
  res.bounds = certify_bounds(dm, lower, upper, cs, s.bound_samples, s.seed);
  res.seconds_bounds = seconds_since(t0);
  return res;
}

}  // namespace puma::lyapunov
