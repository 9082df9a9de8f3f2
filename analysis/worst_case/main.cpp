// worst_case: how wrong can the controller's model be before the thesis' gains stop being
// enough? The worst model-error residual of (3.25) (DNL) and of its passive analogue
// (3.48)-(3.49) over parameter boxes and states, the gains (3.27) then requires, Ipopt's
// confirmation and a simulation cross-check (study.hpp). This file parses the options, runs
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

namespace {

using puma::analysis::InputError;

const char* kHelp =
    "usage: worst_case [--out DIR] [--threads T] [--seed S] [--quick] [--scenarios DIR]\n"
    "                  [--box-percents P1,P2,...] [--min-inertia-ratio A] [--sample-period DT]\n"
    "                  [--rate-factor F] [--box-evaluations N] [--isres-evaluations N]\n"
    "                  [--polish-evaluations N] [--refine K] [--tasks planar,sphere]\n"
    "                  [--simulation-log-interval DT] [--no-simulation] [--no-ipopt] [--quiet]\n"
    "\n"
    "Worst case of the model-error residual f of (3.25) (DNL) and of its passive analogue\n"
    "over relative errors |delta_k| <= x of every nonzero inertial parameter (default x = 10,\n"
    "50, 100 %; at most 20 values, none twice), subject to the estimate's inertia keeping at\n"
    "least A (default 0.1) of the true one in its weakest direction, on the thesis\n"
    "trajectories (scenarios/*_case1.json, sampled every DT s, default 0.01) and in the\n"
    "joint-limit box with |qd|, |qdd| <= F x the trajectories' maxima (default F = 1; N\n"
    "DIRECT-L evaluations, default 150; 0 skips the box). Global stage NLopt ISRES, local\n"
    "SLSQP, confirmation Ipopt with its KKT residual; the gain (3.27) needs for 1 mm / 0.1 deg;\n"
    "a simulation of each worst case (free phase) against the predicted bound, its sups taken\n"
    "every --simulation-log-interval DT s (default 0.001, in [1e-4, 0.1]).\n"
    "--tasks: planar and/or sphere, each at most once.\n"
    "--quick: 50 % only, the planar task, tiny budgets (the smoke test).\n"
    "Writes OUT/worst_case.json (format puma560-worst-case/1; byte-identical for any\n"
    "--threads) and OUT/worst_case.md; default OUT reports/worst_case. Summary on stdout,\n"
    "progress on stderr.\n"
    "Exit status: 0 when it ran, 2 on bad usage or bad input, 3 on an internal error.\n";

double parse_number(const std::string& option, const std::string& v, double lo, double hi) {
  const std::optional<double> x = puma::analysis::parse_finite_number(v);
  if (!x || *x < lo || *x > hi)
    throw InputError(option + " expects a number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + puma::printable(v) + "'");
  return *x;
}

int run(int argc, char** argv) {
  puma::worst_case::StudyOptions o;
  o.scenario_dir = (puma::data_directory() / "scenarios").string();
  fs::path out = "reports/worst_case";
  bool quiet = false, quick = false;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--out")
          out = value();
        else if (a == "--threads")
          o.threads = static_cast<int>(puma::analysis::parse_integer_in(a, value(), 1, 1024));
        else if (a == "--seed")
          o.seed = puma::analysis::parse_seed(value());
        else if (a == "--quick")
          quick = true;
        else if (a == "--scenarios")
          o.scenario_dir = value();
        else if (a == "--box-percents") {
          o.box_percents.clear();
          for (const std::string& p : puma::analysis::parse_list(a, value(), 20)) {
            const double x = parse_number(a, p, 1e-6, 1000);
            for (const double seen : o.box_percents)
              if (seen == x) throw InputError("--box-percents: " + p + " given twice");
            o.box_percents.push_back(x);
          }
        } else if (a == "--min-inertia-ratio")
          o.min_inertia_ratio = parse_number(a, value(), 1e-6, 0.999);
        else if (a == "--sample-period")
          o.sample_period_s = parse_number(a, value(), 1e-4, 10);
        else if (a == "--rate-factor")
          o.rate_factor = parse_number(a, value(), 0, 100);
        else if (a == "--box-evaluations")
          o.box_evaluations =
              static_cast<int>(puma::analysis::parse_integer_in(a, value(), 0, 10000000));
        else if (a == "--isres-evaluations")
          o.isres_evaluations =
              static_cast<int>(puma::analysis::parse_integer_in(a, value(), 0, 10000000));
        else if (a == "--polish-evaluations")
          o.polish_evaluations =
              static_cast<int>(puma::analysis::parse_integer_in(a, value(), 0, 10000000));
        else if (a == "--refine")
          o.refine = static_cast<int>(puma::analysis::parse_integer_in(a, value(), 1, 100000));
        else if (a == "--tasks") {
          o.tasks = puma::analysis::parse_list(a, value(), 2);
          for (const std::string& t : o.tasks)
            if (t != "planar" && t != "sphere")
              throw InputError("--tasks expects planar and/or sphere, got '" + puma::printable(t) +
                               "'");
        } else if (a == "--simulation-log-interval")
          o.simulation_log_interval_s = parse_number(a, value(), 1e-4, 0.1);
        else if (a == "--no-simulation")
          o.simulate = false;
        else if (a == "--no-ipopt")
          o.ipopt = false;
        else if (a == "--quiet")
          quiet = true;
        else
          return false;
        return true;
      });
  if (quick) {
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
