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
namespace pa = puma::analysis;

namespace {

using puma::analysis::InputError;

const char* kDescription =
    "Checks the passivity argument of the Passive/PID law numerically:\n"
    " - skew-symmetry of A_dot - 2C at random states (--samples);\n"
    " - along every *passive*.json run of the scenario folder:\n"
    "   V = 1/2 r^T A r, its numerical derivative against -r^T K_D r + the force-loop,\n"
    "   environment and model-error powers, the closed-loop identity at perturbed states\n"
    "   (--identity-samples), the envelope and the ultimate bound of |r| under model error;\n"
    "   every violation with time and state;\n"
    " - lambda_min/max of A(q), k_C (||C|| <= k_C ||qd||) and max ||g|| over the joint-limit\n"
    "   box, certified by interval arithmetic (branch and bound from a grid of\n"
    "   --certify-divisions a joint, then at most --certify-max-boxes more boxes per quantity,\n"
    "   until the relative gap --certify-gap), against random configurations\n"
    "   (--bound-samples).\n"
    "Writes OUT/lyapunov_check.json, lyapunov_check.md, lyapunov_bounds_table.md, timing.json;\n"
    "--proofs FILE rewrites the generated table of FILE (proofs/lyapunov_bounds.md). Results\n"
    "are byte-identical for any --threads.\n";

struct Options {
  puma::lyapunov::Settings settings;
  fs::path out = "reports/lyapunov_check";
  std::string proofs;  // empty: none rewritten
  bool quiet = false;
};

// The options, in --help order.
void declare_options(CLI::App& app, Options& cli) {
  puma::lyapunov::Settings& s = cli.settings;
  pa::add_samples_option(app, s.samples, 1, 10'000'000, "random states of the skew-symmetry check");
  pa::add_integer_option(app, "--bound-samples", s.bound_samples, 0, 10'000'000, "M",
                         "random configurations against the certified bounds");
  pa::add_seed_option(app, s.seed);
  pa::add_threads_option(app, s.threads, 1024);
  pa::add_scenarios_option(app, s.scenarios_dir);
  // 1e300 s was std::terminate in a worker thread, 1e-300 s an internal error.
  const pa::NumberRange run_length{.lo = 1e-3, .hi = 1000, .what = "a run length", .unit = "s"};
  pa::add_number_option(app, "--end-time", s.end_time_s, run_length, "T_END",
                        "the length of every run, for smoke tests", "each scenario's own");
  pa::add_integer_option(app, "--identity-samples", s.identity_samples, 0, 1'000'000, "K",
                         "perturbed states of the closed-loop identity a run");
  // Up to D^6 initial boxes, all evaluated whatever B: 8 takes about 20 s, 12 over a minute,
  // 64 took 2 GB. D = 1 (the whole box at once) cannot certify the spectral norm bound.
  pa::add_integer_option(app, "--certify-divisions", s.certification.initial_divisions, 2, 8, "D",
                         "divisions a joint of the initial grid of boxes");
  pa::add_integer_option(app, "--certify-max-boxes", s.certification.max_boxes, 1, 1'000'000, "B",
                         "more boxes a quantity after the initial grid");
  pa::add_number_option(app, "--certify-gap", s.certification.relative_gap,
                        {.lo = 0, .lo_open = true}, "G",
                        "the relative gap between the bounds that ends the refinement");
  pa::add_model_option(app, s.model_file);
  pa::add_out_option(app, cli.out);
  pa::add_path_option(app, "--proofs", cli.proofs, "FILE",
                      "a file whose generated table to rewrite (proofs/lyapunov_bounds.md)");
  pa::add_quiet_option(app, cli.quiet);
}

int run(int argc, char** argv) {
  Options defaults;
  defaults.settings.scenarios_dir = (puma::data_directory() / "scenarios").string();
  const Options cli = pa::parse_program(argc, argv, "lyapunov_check", kDescription,
                                        {.exit_statuses = {.ran = "(whatever it found)"}},
                                        declare_options, defaults);
  const puma::lyapunov::Settings& s = cli.settings;
  const fs::path& out = cli.out;
  const std::string& proofs = cli.proofs;
  const bool quiet = cli.quiet;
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
