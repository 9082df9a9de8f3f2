// control_comparison: runs every chapter-2 structure of lib/puma560/control on the thesis' planar
// and 3-D contact tasks (case 1) and writes OUT/control_comparison.json and .md (comparison.hpp,
// comparison_report.hpp). Runs go in parallel (--threads); rows are kept in (task, structure)
// order, so the files are byte-identical for any thread count. Exit status: 0 when it ran, 2 on bad
// usage or bad input, 3 on an internal error.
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

const char* kHelp =
    "usage: control_comparison [--scenarios DIR] [--out DIR] [--threads N] [--quick] [--tasks "
    "planar,sphere]\n"
    "\n"
    "Runs the chapter-2 control structures (thesis DNL/PID and Passive/PID, Raibert-Craig J^-1\n"
    "and (S J)^+, active stiffness, impedance without and with force sensing, external hybrid,\n"
    "computed torque, decentralised PID, adaptive Slotine-Li, adaptive computed torque) on the\n"
    "planar and sphere tasks of the case-1 scenario files of DIR (default: scenarios/ of the data\n"
    "folder: the installed share/puma560 or the source tree) and writes "
    "OUT/control_comparison.json (format\n"
    "puma560-control-comparison/2) and OUT/control_comparison.md (default OUT:\n"
    "reports/control_comparison). --threads N (default 2) runs at once, the files do not depend\n"
    "on N. Gains: one tuning rule, the thesis DNL's omega_n = 158.1 rad/s, zeta = 0.4997 at the\n"
    "contact pose with each structure's own inertia (the files state each row's rule and gains).\n"
    "--quick: every run ends 0.6 s after the planned contact (RK4 step 0.2 ms) (smoke "
    "test).\n"
    "Exit status: 0 when it ran, 2 on bad usage or bad input, 3 on an internal error.\n";

}  // namespace

int main(int argc, char** argv) {
  return run_main("control_comparison", [&]() {
    ComparisonSettings s;
    s.scenarios_dir = (puma::data_directory() / "scenarios").string();
    fs::path out = "reports/control_comparison";
    int threads = 2;
    std::vector<std::string> tasks = {"planar", "sphere"};
    parse_arguments(argc, argv, kHelp, [&](const std::string& a, const OptionValue& value) {
      if (a == "--scenarios") {
        s.scenarios_dir = value();
      } else if (a == "--out") {
        out = value();
      } else if (a == "--threads") {
        threads = static_cast<int>(parse_integer_in("--threads", value(), 1, 256));
      } else if (a == "--quick") {
        s.quick = true;
      } else if (a == "--tasks") {
        const std::string v = value();
        tasks.clear();
        for (const std::string t : {"planar", "sphere"}) {
          if (v.find(t) != std::string::npos) tasks.push_back(t);
        }
        if (tasks.empty() ||
            (v != "planar" && v != "sphere" && v != "planar,sphere" && v != "sphere,planar")) {
          throw InputError("--tasks expects planar, sphere or planar,sphere, got '" +
                           puma::printable(v) + "'");
        }
      } else {
        return false;
      }
      return true;
    });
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
