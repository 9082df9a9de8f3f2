// control_comparison: runs every chapter-2 structure of lib/puma560/control on the thesis' planar
// and 3-D contact tasks (case 1) and writes OUT/control_comparison.json and .md (comparison.hpp,
// comparison_report.hpp). Runs go in parallel (--threads); rows are kept in (task, structure)
// order, so the files are byte-identical for any thread count. Exit status: 0 when it ran, 2 on bad
// usage or bad input, 3 on an internal error.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "comparison.hpp"
#include "comparison_report.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "program_options.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace puma::analysis;

namespace {

const char* kDescription =
    "Runs the chapter-2 control structures (thesis DNL/PID and Passive/PID, Raibert-Craig J^-1\n"
    "and (S J)^+, active stiffness, impedance without and with force sensing, external hybrid,\n"
    "computed torque, decentralised PID, adaptive Slotine-Li, adaptive computed torque) on the\n"
    "planar and sphere tasks of the case-1 scenario files of the scenario folder and writes\n"
    "OUT/control_comparison.json (format puma560-control-comparison/2) and\n"
    "OUT/control_comparison.md; the files do not depend on --threads. Gains: one tuning rule,\n"
    "the thesis DNL's omega_n = 158.1 rad/s, zeta = 0.4997 at the contact pose with each\n"
    "structure's own inertia (the files state each row's rule and gains).\n";

}  // namespace

int main(int argc, char** argv) {
  return run_main("control_comparison", [&]() {
    ComparisonSettings s;
    s.scenarios_dir = (puma::data_directory() / "scenarios").string();
    fs::path out = "reports/control_comparison";
    int threads = 2;
    std::vector<std::string> tasks = {"planar", "sphere"};
    ProgramApp app("control_comparison", kDescription, {});
    add_scenarios_option(app, s.scenarios_dir);
    add_out_option(app, out);
    add_threads_option(app, threads, 256);
    app.add_flag(
        "--quick", s.quick,
        "every run ends 0.6 s after the planned contact, RK4 step 0.2 ms (the smoke test)");
    add_word_list_option(app, "--tasks", tasks, {"planar", "sphere"}, "planar,sphere",
                         "the tasks, planar run first");
    parse(app, argc, argv);
    std::sort(tasks.begin(), tasks.end());  // "planar" < "sphere": the planar run first
    if (!fs::is_directory(s.scenarios_dir))
      throw InputError("no scenario folder '" + puma::printable(s.scenarios_dir) + "'");
    create_output_folder(out);
    check_output_writable(out, ".control_comparison_probe");
    std::vector<TaskSetup> setups;
    for (const std::string& t : tasks) {
      try {
        setups.push_back(make_task_setup(s, t));
      } catch (const puma::ScenarioError& e) {
        throw InputError(e.what());
      }
    }
    struct Job {
      std::size_t setup;
      std::string id;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < setups.size(); ++i) {
      for (const std::string& id : structure_ids()) jobs.push_back({i, id});
    }
    std::vector<StructureRow> rows(jobs.size());
    std::mutex log;
    // One structure a thread at a time; a failure is logged, and the one of the first job (in
    // list order) is rethrown with its task and structure once every job has run.
    puma::analysis::parallel_for(
        jobs.size(), threads,
        [&](std::size_t k) {
          const TaskSetup& setup = setups[jobs[k].setup];
          std::string error;
          try {
            rows[k] = run_structure(setup, jobs[k].id, s);
          } catch (const std::exception& e) {
            error = e.what();
          }
          {
            const std::lock_guard<std::mutex> lock(log);
            fmt::print(stderr, "control_comparison: {} {}: {}\n", setup.task, jobs[k].id,
                       error.empty() ? rows[k].metrics.status : error);
          }
          if (!error.empty())
            throw std::runtime_error(setup.task + " " + jobs[k].id + ": " + error);
        },
        1);
    std::vector<std::pair<std::string, puma::analysis::TuningPose>> poses;
    for (const TaskSetup& t : setups) poses.emplace_back(t.task, t.pose);
    write_file(out / "control_comparison.json", comparison_json(s, rows, poses));
    write_file(out / "control_comparison.md", comparison_markdown(s, rows));
    std::cout << comparison_summary(rows);
    return kExitOk;
  });
}
