// gain_margins: when does the thesis' force loop (3.28) go unstable? Linearises the implemented
// hybrid controllers and the simulator's plant about contact equilibria of the thesis tasks
// (sweep.hpp), under the sensor reading each scenario simulates and, side by side, under all three
// (sensor_reading.hpp), reports margins, Routh regions and the stable k_e per controller sample
// time, and confirms the boundaries by full-robot simulations (confirmation.hpp). Writes
//   OUT/gain_margins.json (puma560-gain-margins/1), OUT/gain_margins.md.
// Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an
// internal error.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <string>

#include <fmt/format.h>

#include "output.hpp"
#include "parallel.hpp"
#include "program_options.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/scenario/scenario.hpp"
#include "report.hpp"

namespace fs = std::filesystem;
namespace pa = puma::analysis;
using namespace puma::gain_margins;
using puma::analysis::InputError;

namespace {

struct Options {
  fs::path out = "reports/gain_margins";
  fs::path scenarios = puma::data_directory() / "scenarios";
  int threads = 2;
  bool quick = false;
  bool simulate = true;
  double confirm_duration_s = 1.5;
};

const char* kDescription =
    "Stability of the thesis' PID force loop (3.28) with the DNL and Passive position loops: the\n"
    "implemented controller and the robot plant linearised about contact equilibria at three\n"
    "points of the planar and 3-D tasks (planar_dnl/passive_case1, sphere_dnl/passive_case1, the\n"
    "DNL at the old sphere placement and its inertia-weighted variant, of the scenario folder),\n"
    "model errors 0/50/100 %, continuous and ZOH-sampled controller (T_s 0.1, 0.5, 1, 2, 5 ms),\n"
    "k_e from 1e2 to 1e6 N/m, under the sensor reading each file's environment sets (rigid\n"
    "surface, moving mass read as k_e delta, or read by (1.85)); the first case of each file\n"
    "also under all three readings side by side. Reports gain and phase margins of the thesis\n"
    "gains, the stable interval of k_e per T_s, the Routh region in (K_f, K_fv, K_fi) of the\n"
    "point-mass and of the full model, the position loop's damping and T_s limit, and confirms\n"
    "boundaries with full-robot simulations.\n"
    "Writes OUT/gain_margins.json and OUT/gain_margins.md, byte-identical for any --threads.\n";

// The options, in --help order.
void declare_options(CLI::App& app, Options& o) {
  pa::add_out_option(app, o.out);
  pa::add_threads_option(app, o.threads, 256);
  pa::add_scenarios_option(app, o.scenarios);
  app.add_flag("--quick", o.quick,
               "one scenario pair, one point, no model error, T_s 1 ms, coarse scan (the smoke "
               "test)");
  app.add_flag_callback(
      "--no-sim", [&o] { o.simulate = false; }, "no confirming simulations");
  pa::add_number_option(app, "--confirm-duration", o.confirm_duration_s,
                        {.lo = 0.3, .hi = 20, .what = "seconds"}, "S",
                        "the length of each confirming simulation (s)");
}

// One simulation a thread at a time: analysis::parallel_for in chunks of 1 (the exception of
// the first failed run, by index, is rethrown once every run has ended).
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& f) {
  puma::analysis::parallel_for(count, threads, f, 1);
}

int run(int argc, char** argv) {
  const Options o = pa::parse_program<Options>(argc, argv, "gain_margins", kDescription,
                                               {.prints = "Summary on stdout, progress on stderr."},
                                               declare_options);
  SweepSettings s;
  // The old sphere placement (issue 17) is where the thesis' 3-D DNL loop is unstable; the
  // reference placement keeps its mobility positive.
  std::vector<std::string> names = {"planar_dnl_case1.json",
                                    "planar_passive_case1.json",
                                    "sphere_dnl_case1.json",
                                    "sphere_passive_case1.json",
                                    "variants/sphere_dnl_case1_old_placement.json",
                                    "variants/sphere_dnl_case1_inertia_weighted.json"};
  if (o.quick) {
    names = {"planar_dnl_case1.json", "variants/sphere_dnl_case1_old_placement.json"};
    s.points_per_task = {0};
    s.model_error_percent = {0};
    s.sample_periods_s = {1e-3};
    s.k_e_points_per_decade = 1;
    s.bisection_steps = 8;
  }
  for (const auto& n : names) {
    const fs::path p = o.scenarios / n;
    if (!fs::exists(p))
      throw InputError("scenario file " + p.string() + " not found (see --scenarios)");
    s.scenario_files.push_back(p.string());
  }
  puma::analysis::create_output_folder(o.out);
  puma::analysis::check_output_writable(o.out, ".gain_margins_write_test");

  Report r;
  try {
    r.sweep = run_sweep(s, o.threads, [](int d, int t) {
      fmt::print(stderr, "\rgain_margins: linearised cases {}/{}{}", d, t, d == t ? "\n" : "");
      std::fflush(stderr);
    });
  } catch (const puma::ScenarioError& e) {
    throw InputError(e.what());
  }
  {
    const puma::Scenario sc = puma::load_scenario_file(s.scenario_files.front());
    r.dnl_zoh_limit_closed_form_s = 2 * sc.controller.gains.Kv[0] / sc.controller.gains.Kp[0];
  }

  if (o.simulate) {
    // Which boundaries to confirm: for each scenario at point 0 without model error, the upper
    // k_e end of the first T_s >= 1 ms that has one, and any bounded end of the continuous loop.
    struct Job {
      std::size_t scenario;
      const CaseResult* c;
      std::size_t timing;
      bool upper;
    };
    std::vector<Job> jobs;
    std::vector<std::shared_ptr<const puma::Experiment>> exps;
    for (const auto& f : s.scenario_files)
      exps.push_back(std::make_shared<const puma::Experiment>(
          puma::make_experiment(puma::load_scenario_file(f))));
    for (std::size_t i = 0; i < exps.size(); ++i) {
      for (const CaseResult& c : r.sweep.cases) {
        if (c.scenario != exps[i]->scenario.name || c.point != 0 || c.model_error_percent != 0 ||
            !c.equilibrium_found)
          continue;
        if (c.k_e[0].thesis_stable && c.k_e[0].lower_bounded) jobs.push_back({i, &c, 0, false});
        if (c.k_e[0].thesis_stable && c.k_e[0].upper_bounded) jobs.push_back({i, &c, 0, true});
        for (std::size_t t = 1; t < c.k_e.size(); ++t) {
          if (c.k_e[t].sample_period_s >= 1e-3 - 1e-12 && c.k_e[t].thesis_stable &&
              c.k_e[t].upper_bounded) {
            jobs.push_back({i, &c, t, true});
            break;
          }
        }
      }
    }
    ConfirmationOptions co;
    co.duration_s = o.confirm_duration_s;
    r.confirmations.resize(jobs.size());
    std::atomic<int> done{0};
    std::mutex m;
    const std::size_t runs = 2 * jobs.size() + exps.size();
    r.model_checks.resize(exps.size());
    parallel_for(runs, o.threads, [&](std::size_t k) {
      if (k < 2 * jobs.size()) {
        const Job& j = jobs[k / 2];
        const CaseResult& c = *j.c;
        const KeInterval& ki = c.k_e[j.timing];
        const double boundary = j.upper ? ki.upper_N_m : ki.lower_N_m;
        const bool inside = k % 2 == 0;
        const double factor = (j.upper == inside) ? 0.8 : 1.25;
        const puma::Experiment& e = *exps[j.scenario];
        const ConfirmationRun run = confirm(e, c.t0_s, boundary * factor, ki.sample_period_s,
                                            estimate_with_error(e, 0), co);
        BoundaryConfirmation& b = r.confirmations[k / 2];
        (inside ? b.inside : b.outside) = run;
        if (inside) {
          b.scenario = c.scenario;
          b.point = c.point;
          b.t0_s = c.t0_s;
          b.sample_period_s = ki.sample_period_s;
          b.end = j.upper ? "upper" : "lower";
          b.boundary_k_e_N_m = boundary;
        }
      } else {
        const std::size_t i = k - 2 * jobs.size();
        const puma::Experiment& e = *exps[i];
        ModelCheck& mc = r.model_checks[i];
        mc.scenario = e.scenario.name;
        mc.point = 0;
        mc.t0_s = task_point_time_s(e, 0);
        mc.run = confirm(e, mc.t0_s, e.scenario.environment.stiffness.initial_N_m, 0,
                         estimate_with_error(e, 0), co);
      }
      std::lock_guard<std::mutex> lock(m);
      const int d = ++done;
      fmt::print(stderr, "\rgain_margins: simulations {}/{}{}", d, runs,
                 static_cast<std::size_t>(d) == runs ? "\n" : "");
      std::fflush(stderr);
    });
    for (auto& b : r.confirmations)
      b.confirmed = b.inside.simulated_stable && !b.outside.simulated_stable;
  }
  puma::analysis::write_file(o.out / "gain_margins.json", report_json(r));
  puma::analysis::write_file(o.out / "gain_margins.md", report_markdown(r));
  std::cout << summary_text(r) << "wrote " << (o.out / "gain_margins.json").string()
            << ", gain_margins.md\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("gain_margins", [&] { return run(argc, argv); });
}
