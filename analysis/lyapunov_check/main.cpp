// lyapunov_check: does the passivity argument of the Passive/PID law hold numerically?
// (lyapunov_check.hpp runs it; report.hpp renders it.) Writes OUT/lyapunov_check.json
// (puma560-lyapunov-check/1, byte-identical for any --threads), OUT/lyapunov_check.md,
// OUT/lyapunov_bounds_table.md, OUT/timing.json; with --proofs FILE also rewrites the
// generated table of that file (proofs/lyapunov_bounds.md). Exit status 0 when it ran
// (whatever it found), 2 on bad usage or input, 3 on an internal error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "lyapunov_check.hpp"
#include "output.hpp"
#include "program_options.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/model/data_directory.hpp"
#include "report.hpp"

namespace fs = std::filesystem;

namespace {

using puma::analysis::InputError;

const char* kHelp =
    "usage: lyapunov_check [--samples N] [--bound-samples M] [--seed S] [--threads T]\n"
    "                      [--scenarios DIR] [--end-time T_END] [--identity-samples K]\n"
    "                      [--certify-divisions D] [--certify-max-boxes B] [--certify-gap G]\n"
    "                      [--model FILE] [--out DIR] [--proofs FILE] [--quiet]\n"
    "\n"
    "Checks the passivity argument of the Passive/PID law numerically:\n"
    " - skew-symmetry of A_dot - 2C at N random states (default 100000, at most 1e7);\n"
    " - along every *passive*.json run of DIR (default the data folder's scenarios/):\n"
    "   V = 1/2 r^T A r, its numerical derivative against -r^T K_D r + the force-loop,\n"
    "   environment and model-error powers, the closed-loop identity at K perturbed states\n"
    "   (default 200, at most 1e6), the envelope and the ultimate bound of |r| under model\n"
    "   error; every violation with time and state. --end-time T_END (in [0.001, 1000] s)\n"
    "   sets the length of every run (smoke tests);\n"
    " - lambda_min/max of A(q), k_C (||C|| <= k_C ||qd||) and max ||g|| over the joint-limit\n"
    "   box, certified by interval arithmetic (branch and bound from a grid of D divisions a\n"
    "   joint, default 4, in [2, 8]; then at most B more boxes per quantity, default 4000, at\n"
    "   most 1e6;\n"
    "   until the relative gap G, default 0.01), against M random configurations (default\n"
    "   20000, at most 1e7).\n"
    "Writes OUT/lyapunov_check.json, lyapunov_check.md, lyapunov_bounds_table.md, timing.json\n"
    "(default OUT: reports/lyapunov_check); --proofs FILE rewrites the generated table of FILE\n"
    "(proofs/lyapunov_bounds.md). --seed S (default 1), --threads T (default 2, at most 1024):\n"
    "results are byte-identical for any T.\n"
    "Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an\n"
    "internal error.\n";

double parse_number(const std::string& option, const std::string& v, double min_exclusive) {
  const std::optional<double> x = puma::analysis::parse_finite_number(v);
  if (!x || !(*x > min_exclusive))
    throw InputError(option + " expects a number greater than " + std::to_string(min_exclusive) +
                     ", got '" + puma::printable(v) + "'");
  return *x;
}

// A run length for every passive scenario: [1 ms, 1000 s]. 1e300 s was std::terminate in a
// worker thread, 1e-300 s an internal error.
double parse_end_time(const std::string& option, const std::string& v) {
  const std::optional<double> x = puma::analysis::parse_finite_number(v);
  if (!x || !(*x >= 1e-3 && *x <= 1000))
    throw InputError(option + " expects a run length in [0.001, 1000] s, got '" +
                     puma::printable(v) + "'");
  return *x;
}

int run(int argc, char** argv) {
  using puma::analysis::parse_integer_in;
  puma::lyapunov::Settings s;
  s.scenarios_dir = (puma::data_directory() / "scenarios").string();
  fs::path out = "reports/lyapunov_check";
  std::string proofs;
  bool quiet = false;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--samples")
          s.samples = parse_integer_in(a, value(), 1, 10'000'000);
        else if (a == "--bound-samples")
          s.bound_samples = parse_integer_in(a, value(), 0, 10'000'000);
        else if (a == "--seed")
          s.seed = puma::analysis::parse_seed(value());
        else if (a == "--threads")
          s.threads = static_cast<int>(parse_integer_in(a, value(), 1, 1024));
        else if (a == "--scenarios")
          s.scenarios_dir = value();
        else if (a == "--end-time")
          s.end_time_s = parse_end_time(a, value());
        else if (a == "--identity-samples")
          s.identity_samples = static_cast<int>(parse_integer_in(a, value(), 0, 1000000));
        else if (a == "--certify-divisions")
          // Up to D^6 initial boxes, all evaluated whatever B: 8 takes about 20 s, 12 over a
          // minute, 64 took 2 GB. D = 1 (the whole box at once) cannot certify the spectral
          // norm bound.
          s.certification.initial_divisions = static_cast<int>(parse_integer_in(a, value(), 2, 8));
        else if (a == "--certify-max-boxes")
          s.certification.max_boxes = parse_integer_in(a, value(), 1, 1'000'000);
        else if (a == "--certify-gap")
          s.certification.relative_gap = parse_number(a, value(), 0);
        else if (a == "--model")
          s.model_file = value();
        else if (a == "--out")
          out = value();
        else if (a == "--proofs")
          proofs = value();
        else if (a == "--quiet")
          quiet = true;
        else
          return false;
        return true;
      });
  (void)puma::analysis::load_model(s.model_file);  // a bad model file is an InputError
  std::string proofs_text;
  if (!proofs.empty()) {
    proofs_text =
        puma::io::read_data_file<InputError>(proofs, puma::io::kMaxDataFileBytes, "proofs file");
    try {
      (void)puma::lyapunov::replace_generated_section(proofs_text, "");
    } catch (const std::invalid_argument& e) {
      throw InputError(proofs + ": " + e.what());
    }
  }
  puma::analysis::create_output_folder(out);
  puma::analysis::check_output_writable(out, ".lyapunov_check_write_test");

  const auto t0 = std::chrono::steady_clock::now();
  puma::lyapunov::Result r;
  try {
    r = puma::lyapunov::run_lyapunov_check(
        s, quiet ? puma::lyapunov::Progress{}
                 : [](const std::string& m) { fmt::print(stderr, "lyapunov_check: {}\n", m); });
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  puma::analysis::write_file(out / "lyapunov_check.json", puma::lyapunov::result_json(r));
  puma::analysis::write_file(out / "lyapunov_check.md", puma::lyapunov::result_markdown(r));
  const std::string table = puma::lyapunov::bounds_table_markdown(r);
  puma::analysis::write_file(out / "lyapunov_bounds_table.md", table);
  puma::analysis::write_file(
      out / "timing.json",
      fmt::format("{{\n  \"threads\": {},\n  \"seconds_total\": {:.3f},\n  \"seconds_skew\": "
                  "{:.3f},\n  \"seconds_runs\": {:.3f},\n  \"seconds_bounds\": {:.3f}\n}}\n",
                  s.threads, seconds, r.seconds_skew, r.seconds_runs, r.seconds_bounds));
  if (!proofs.empty())
    puma::analysis::write_file(proofs,
                               puma::lyapunov::replace_generated_section(proofs_text, table));
  if (!quiet) {
    std::cout << puma::lyapunov::summary_text(r);
    fmt::print("  time {:.1f} s (skew {:.1f}, runs {:.1f}, bounds {:.1f}) with {} threads\n",
               seconds, r.seconds_skew, r.seconds_runs, r.seconds_bounds, s.threads);
    std::cout << "wrote " << (out / "lyapunov_check.json").string()
              << ", lyapunov_check.md, lyapunov_bounds_table.md, timing.json\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("lyapunov_check", [&] { return run(argc, argv); });
}
