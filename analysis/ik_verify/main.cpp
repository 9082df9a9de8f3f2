// ik_verify: checks the analytic inverse kinematics (lib/puma560/kinematics/inverse_kinematics.hpp)
// on random and adversarial poses, against the generating configuration, the DH-product
// forward kinematics and, on a subsample, the independent numeric solver
// (lib/puma560/kinematics/numeric_inverse_kinematics.hpp). The sweep itself is ik_sweep.hpp; this
// file parses the options, runs it, prints the summary and writes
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

namespace {

using puma::analysis::InputError;

struct Options {
  puma::ik_verify::SweepSettings sweep;
  fs::path out = "reports/ik_verify";
  int threads = 2;
  std::string model_file;  // empty: the embedded model
  bool quiet = false;
};

const char* kHelp =
    "usage: ik_verify [--samples N] [--seed S] [--threads T] [--numeric-samples M]\n"
    "                 [--numeric-starts K] [--tool L6] [--model FILE] [--out DIR] [--quiet]\n"
    "\n"
    "Verifies the analytic inverse kinematics on N poses (default 1000000, at most 1e8):\n"
    "random configurations inside the joint limits and adversarial sets (near the wrist,\n"
    "elbow and shoulder singular surfaces, at joint-limit edges, at multiples of pi/2), half\n"
    "of them with a tool of length L6 (default 0.1 m, in [0, 5] m). For every pose: all\n"
    "analytic solutions, each one's residual by the DH product, whether the generating q is\n"
    "recovered, the joint-limit filter. On a subsample of M poses (default 2000, at most 1e6;\n"
    "0 to skip) an independent multi-start Levenberg-Marquardt solver searches all solutions\n"
    "(on the torus and in the limit box, K starts each, default 48, at most 1e5; M K at most\n"
    "1e7) to find missing ones; it is far slower.\n"
    "Writes OUT/ik_verify.json (format puma560-ik-verify/1; byte-identical for any --threads),\n"
    "OUT/worst_cases.csv and OUT/timing.json (throughput); default OUT: reports/ik_verify.\n"
    "Prints a summary on stdout and progress on stderr (--quiet: none). --seed S (default 1)\n"
    "fixes every pose; --threads T (default 2, at most 1024).\n"
    "Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an\n"
    "internal error.\n";

// The model file's range of a tool length, [0, 5] m here (a tool of 1e300 m made every
// residual overflow to null with exit 0).
double parse_tool_length(const std::string& option, const std::string& v) {
  const std::optional<double> x = puma::analysis::parse_finite_number(v);
  if (!x || !(*x >= 0 && *x <= 5))
    throw InputError(option + " expects a tool length in [0, 5] m, got '" + puma::printable(v) +
                     "'");
  return *x;
}

Options parse_options(int argc, char** argv) {
  using puma::analysis::parse_integer_in;
  Options o;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--samples") {
          // 1e8: each 4096-pose chunk keeps its worst cases until the merge (about 50 B a pose).
          o.sweep.samples = parse_integer_in(a, value(), 1, 100'000'000);
        } else if (a == "--seed") {
          o.sweep.seed = puma::analysis::parse_seed(value());
        } else if (a == "--threads") {
          o.threads = static_cast<int>(parse_integer_in(a, value(), 1, 1024));
        } else if (a == "--numeric-samples") {
          o.sweep.numeric_samples = parse_integer_in(a, value(), 0, 1'000'000);
        } else if (a == "--numeric-starts") {
          o.sweep.numeric.starts = static_cast<int>(parse_integer_in(a, value(), 1, 100000));
        } else if (a == "--tool") {
          o.sweep.tool_length_m = parse_tool_length(a, value());
        } else if (a == "--model") {
          o.model_file = value();
        } else if (a == "--out") {
          o.out = value();
        } else if (a == "--quiet") {
          o.quiet = true;
        } else {
          return false;
        }
        return true;
      });
  return o;
}

int run(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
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
