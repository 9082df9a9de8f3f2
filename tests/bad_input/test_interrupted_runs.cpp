// README.md, "Bad input", row "an interrupted run": what a killed `puma sim` or an
// interrupted `puma report` leaves cannot be taken for a complete run. The folder keeps its
// IN_PROGRESS mark and no summary (not the previous run's "completed" or PASS either), no
// file is half-written (each is written to a temporary file and renamed), and the report's
// running step is stopped with it.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "programs_under_test.hpp"
#include "run_hostile.hpp"

namespace puma_bad_input_test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// planar_dnl_case1 ending at `end_s`.
std::string scenario(const TempDir& dir, const std::string& name, double end_s) {
  std::ifstream f(std::string(PUMA_SCENARIO_DIR) + "/planar_dnl_case1.json");
  nlohmann::json j = nlohmann::json::parse(f);
  j["simulation"]["end_time_s"] = end_s;
  const std::string path = (dir.path() / name).string();
  write_text(path, j.dump(2));
  return path;
}

TEST(BadInput, AKilledSimulationLeavesNoSummaryThatSaysCompleted) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  // A completed run first: its summary says so.
  const Outcome first =
      run_program(puma_path(), {"sim", scenario(dir, "short.json", 0.05), "--out", out.string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_NE(slurp(out / "summary.json").find("\"completed\""), std::string::npos);
  // Then a 60 s run into the same folder, killed once it has started.
  Background sim(puma_path(), {"sim", scenario(dir, "long.json", 60), "--out", out.string()});
  wait_for_file(out / "IN_PROGRESS", 3s);
  kill(sim.pid(), SIGKILL);
  const std::optional<int> status = sim.wait_for(5s);
  ASSERT_TRUE(status && WIFSIGNALED(*status)) << "the run ended before it was killed";
  EXPECT_TRUE(fs::exists(out / "IN_PROGRESS"));
  EXPECT_FALSE(fs::exists(out / "summary.json")) << slurp(out / "summary.json");
  EXPECT_FALSE(fs::exists(out / "trace.csv")) << "a trace of another run";
}

TEST(BadInput, AnInterruptedReportStopsItsStepAndLeavesNoSummaryThatSaysPass) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const Outcome first =
      run_program(puma_path(), {"report", "--only", "check_dh", "--quiet", "--out", out.string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(out / "index.html"));
  // ik_verify at its default size (a million poses) runs far longer than this test: SIGTERM
  // reaches the report while its child runs.
  Background report(puma_path(),
                    {"report", "--only", "ik_verify", "--quiet", "--out", out.string()});
  ASSERT_TRUE(wait_for_file(out / "ik_verify" / "stderr.txt", 5s)) << "the step did not start";
  const std::vector<pid_t> children = children_of(report.pid());
  EXPECT_FALSE(children.empty());
  kill(report.pid(), SIGTERM);
  const std::optional<int> status = report.wait_for(10s);
  ASSERT_TRUE(status) << "the report did not stop";
  EXPECT_FALSE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  for (const pid_t child : children) {
    EXPECT_FALSE(is_running(child)) << "the step's program " << child << " survived the report";
    kill(child, SIGKILL);  // (were it still running)
  }
  EXPECT_TRUE(fs::exists(out / "IN_PROGRESS"));
  EXPECT_NE(slurp(out / "IN_PROGRESS").find("ik_verify"), std::string::npos)
      << "the mark does not say where the report stopped: " << slurp(out / "IN_PROGRESS");
  for (const char* document : {"summary.json", "index.html", "report.md", "timing.json"})
    EXPECT_FALSE(fs::exists(out / document)) << document << " of the previous run";
}

}  // namespace
}  // namespace puma_bad_input_test
