// worst_case: how wrong can the controller's model be before the thesis' gains stop being
// enough? The worst model-error residual of (3.25) (DNL) and of its passive analogue
// (3.48)-(3.49) over parameter boxes and states, the gains (3.27) then requires, Ipopt's
// confirmation and a simulation cross-check (study.hpp). This file declares the options, runs
// the study, prints the summary and writes OUT/worst_case.json and OUT/worst_case.md.
// Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an
// internal error.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "output.hpp"
#include "program_options.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/scenario/scenario.hpp"
#include "report.hpp"
#include "study.hpp"

namespace fs = std::filesystem;
namespace pa = puma::analysis;

namespace {

using puma::analysis::InputError;

const char* kDescription =
    "Worst case of the model-error residual f of (3.25) (DNL) and of its passive analogue\n"
    "over relative errors |delta_k| <= x of every nonzero inertial parameter (x: each of\n"
    "--box-percents), subject to the estimate's inertia keeping at least --min-inertia-ratio of\n"
    "the true one in its weakest direction, on the thesis trajectories\n"
    "(scenarios/*_case1.json, sampled every --sample-period) and in the joint-limit box with\n"
    "|qd|, |qdd| <= --rate-factor x the trajectories' maxima (--box-evaluations DIRECT-L\n"
    "evaluations; 0 skips the box). Global stage NLopt ISRES, local SLSQP, confirmation Ipopt\n"
    "with its KKT residual; the gain (3.27) needs for 1 mm / 0.1 deg; a simulation of each\n"
    "worst case (free phase) against the predicted bound.\n"
    "Writes OUT/worst_case.json (format puma560-worst-case/1; byte-identical for any\n"
    "--threads) and OUT/worst_case.md.\n";

// 50 and 5e1 are one box: a list of percents whose numbers differ ("--box-percents: 5e1
// given twice").
CLI::Validator distinct_numbers() {
  return {[](std::string& v) -> std::string {
            const std::vector<std::string> items = puma::analysis::split_list(v);
            for (std::size_t i = 0; i < items.size(); ++i)
              for (std::size_t j = 0; j < i; ++j)
                if (puma::analysis::to_number(items[j]) == puma::analysis::to_number(items[i]))
                  return ": " + puma::printable(items[i]) + " given twice";
            return "";
          },
          ""};
}

struct Options {
  puma::worst_case::StudyOptions study;
  fs::path out = "reports/worst_case";
  bool quiet = false;
  bool quick = false;
};

// The options, in --help order.
void declare_options(CLI::App& app, Options& cli) {
  puma::worst_case::StudyOptions& o = cli.study;
  pa::add_out_option(app, cli.out);
  pa::add_threads_option(app, o.threads, 1024);
  pa::add_seed_option(app, o.seed);
  app.add_flag("--quick", cli.quick, "50 % only, the planar task, tiny budgets (the smoke test)");
  pa::add_scenarios_option(app, o.scenario_dir);
  pa::add_number_list_option(app, "--box-percents", o.box_percents, 20, {.lo = 1e-6, .hi = 1000},
                             "P1,P2,...", "the error bounds x (%)")
      ->check(distinct_numbers());
  pa::add_number_option(app, "--min-inertia-ratio", o.min_inertia_ratio, {.lo = 1e-6, .hi = 0.999},
                        "A", "the least fraction of the true inertia the estimate keeps");
  pa::add_number_option(app, "--sample-period", o.sample_period_s,
                        {.lo = 1e-4, .hi = 10, .unit = "s"}, "DT",
                        "the sampling period of the trajectories");
  pa::add_number_option(app, "--rate-factor", o.rate_factor, {.lo = 0, .hi = 100}, "F",
                        "the box's rate bounds over the trajectories' maxima");
  pa::add_integer_option(app, "--box-evaluations", o.box_evaluations, 0, 10'000'000, "N",
                         "DIRECT-L evaluations a box problem, 0 for no box");
  pa::add_integer_option(app, "--isres-evaluations", o.isres_evaluations, 0, 10'000'000, "N",
                         "ISRES evaluations a problem");
  pa::add_integer_option(app, "--polish-evaluations", o.polish_evaluations, 0, 10'000'000, "N",
                         "SLSQP evaluations a problem");
  pa::add_integer_option(app, "--refine", o.refine, 1, 100000, "K",
                         "trajectory samples given the full search");
  pa::add_word_list_option(app, "--tasks", o.tasks, {"planar", "sphere"}, "planar,sphere",
                           "the tasks");
  pa::add_number_option(app, "--simulation-log-interval", o.simulation_log_interval_s,
                        {.lo = 1e-4, .hi = 0.1, .unit = "s"}, "DT",
                        "the samples the cross-check's sups are taken at");
  app.add_flag_callback(
      "--no-simulation", [&o] { o.simulate = false; }, "no simulation cross-check");
  app.add_flag_callback(
      "--no-ipopt", [&o] { o.ipopt = false; }, "no Ipopt confirmation");
  pa::add_quiet_option(app, cli.quiet);
}

int run(int argc, char** argv) {
  Options defaults;
  defaults.study.scenario_dir = (puma::data_directory() / "scenarios").string();
  Options cli = pa::parse_program(argc, argv, "worst_case", kDescription,
                                  {.prints = "Summary on stdout, progress on stderr."},
                                  declare_options, defaults);
  puma::worst_case::StudyOptions& o = cli.study;
  const fs::path& out = cli.out;
  const bool quiet = cli.quiet;
  if (cli.quick) {
    o.box_percents = {50};
    o.tasks = {"planar"};
    o.sample_period_s = 0.1;
    o.box_evaluations = 40;
    o.isres_evaluations = 60;
    o.polish_evaluations = 60;
    o.refine = 1;
  }
  for (const std::string& t : o.tasks)
    for (const char* law : {"dnl", "passive"}) {
      const fs::path f = fs::path(o.scenario_dir) / (t + "_" + law + "_case1.json");
      if (!fs::is_regular_file(f))
        throw InputError("missing scenario file '" + puma::printable(f.string()) + "'");
    }
  puma::analysis::create_output_folder(out);
  puma::analysis::check_output_writable(out, ".worst_case_write_test");
  puma::worst_case::StudyResult r;
  try {
    r = puma::worst_case::run_study(o, !quiet);
  } catch (const puma::ScenarioError& e) {
    throw InputError(e.what());
  }
  puma::analysis::write_file(out / "worst_case.json", puma::worst_case::study_json(r));
  puma::analysis::write_file(out / "worst_case.md", puma::worst_case::study_markdown(r));
  std::cout << puma::worst_case::study_summary(r);
  return puma::analysis::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("worst_case", [&] { return run(argc, argv); });
}
