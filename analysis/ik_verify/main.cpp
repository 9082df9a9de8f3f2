// ik_verify: checks the analytic inverse kinematics (lib/puma560/kinematics/inverse_kinematics.hpp)
// on random and adversarial poses, against the generating configuration, the DH-product
// forward kinematics and, on a subsample, the independent numeric solver
// (lib/puma560/kinematics/numeric_inverse_kinematics.hpp). The sweep itself is ik_sweep.hpp; this
// file declares the options, runs it, prints the summary and writes
//   OUT/ik_verify.json (puma560-ik-verify/1), OUT/worst_cases.csv, OUT/timing.json.
// Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an
// internal error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "ik_report.hpp"
#include "ik_sweep.hpp"
#include "output.hpp"
#include "program_options.hpp"
#include "puma560/model/model.hpp"

namespace fs = std::filesystem;
namespace pa = puma::analysis;

namespace {

using puma::analysis::InputError;

struct Options {
  puma::ik_verify::SweepSettings sweep;
  fs::path out = "reports/ik_verify";
  int threads = 2;
  std::string model_file;  // empty: the embedded model
  bool quiet = false;
};

const char* kDescription =
    "Verifies the analytic inverse kinematics on random and adversarial poses: random\n"
    "configurations inside the joint limits and adversarial sets (near the wrist, elbow and\n"
    "shoulder singular surfaces, at joint-limit edges, at multiples of pi/2), half of them with\n"
    "the tool of --tool. For every pose: all analytic solutions, each one's residual by the DH\n"
    "product, whether the generating q is recovered, the joint-limit filter. On a subsample an\n"
    "independent multi-start Levenberg-Marquardt solver searches all solutions (on the torus\n"
    "and in the limit box, --numeric-starts each; M K at most 1e7) to find missing ones; it is\n"
    "far slower.\n"
    "Writes OUT/ik_verify.json (format puma560-ik-verify/1; byte-identical for any --threads),\n"
    "OUT/worst_cases.csv and OUT/timing.json (throughput).\n";

// The options, in --help order.
void declare_options(CLI::App& app, Options& o) {
  // 1e8: each 4096-pose chunk keeps its worst cases until the merge (about 50 B a pose).
  pa::add_samples_option(app, o.sweep.samples, 1, 100'000'000, "poses to verify");
  pa::add_seed_option(app, o.sweep.seed);
  pa::add_threads_option(app, o.threads, 1024);
  pa::add_integer_option(app, "--numeric-samples", o.sweep.numeric_samples, 0, 1'000'000, "M",
                         "poses the numeric solver also solves, 0 for none");
  pa::add_integer_option(app, "--numeric-starts", o.sweep.numeric.starts, 1, 100000, "K",
                         "starts of the numeric solver a pose");
  // The model file's range of a tool length (a tool of 1e300 m made every residual overflow
  // to null with exit 0).
  pa::add_number_option(app, "--tool", o.sweep.tool_length_m,
                        {.lo = 0, .hi = 5, .what = "a tool length", .unit = "m"}, "L6",
                        "the tool length l6 of half the poses");
  pa::add_model_option(app, o.model_file);
  pa::add_out_option(app, o.out);
  pa::add_quiet_option(app, o.quiet);
}

int run(int argc, char** argv) {
  const Options o = pa::parse_program<Options>(
      argc, argv, "ik_verify", kDescription,
      {.prints = "Prints a summary on stdout and progress on stderr (--quiet: none).",
       .exit_statuses = {.ran = "(whatever it found)"}},
      declare_options);
  const puma::Model model = puma::analysis::load_model(o.model_file);
  try {
    puma::ik_verify::validate_settings(o.sweep, o.threads);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  // Creates the output folder and proves it writable before the (long) run.
  puma::analysis::create_output_folder(o.out);
  puma::analysis::check_output_writable(o.out, ".ik_verify_write_test");

  // Progress on stderr, at most twice a second.
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const puma::ik_verify::ProgressFn progress = [&](const char* phase, std::int64_t done,
                                                   std::int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last < std::chrono::milliseconds(500)) return;
    last = now;
    fmt::print(stderr, "\rik_verify: {} {}/{} poses{}", phase, done, total,
               done == total ? "\n" : "");
    std::fflush(stderr);
  };
  const puma::ik_verify::SweepResult r = puma::ik_verify::run_sweep(
      model, o.sweep, o.threads, o.quiet ? puma::ik_verify::ProgressFn{} : progress);
  puma::analysis::write_file(o.out / "ik_verify.json", puma::ik_verify::sweep_json(r));
  puma::analysis::write_file(o.out / "worst_cases.csv", puma::ik_verify::worst_cases_csv(r));
  puma::analysis::write_file(o.out / "timing.json", puma::ik_verify::timing_json(r, o.threads));
  if (!o.quiet) {
    std::cout << puma::ik_verify::summary_text(r, o.threads);
    std::cout << "wrote " << (o.out / "ik_verify.json").string()
              << ", worst_cases.csv, timing.json\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("ik_verify", [&] { return run(argc, argv); });
}
