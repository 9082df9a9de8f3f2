// End-to-end runs of the built control_comparison binary.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

using puma_analysis_test::run_program;
using puma_analysis_test::slurp;
using puma_analysis_test::TempDir;

TEST(ControlComparisonProgram, QuickRunWritesBothFilesWithEveryStructure) {
  const TempDir d;
  const auto r = run_program(CONTROL_COMPARISON_BINARY,
                             {"--quick", "--tasks", "planar", "--out", d.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d.path() / "control_comparison.json"));
  EXPECT_EQ(j["format"], "puma560-control-comparison/1");
  ASSERT_EQ(j["tasks"]["planar"].size(), 12u);
  for (const auto& row : j["tasks"]["planar"]) {
    if (row["id"] == "dnl_pid" || row["id"] == "passive_pid") {
      EXPECT_EQ(row["metrics"]["status"], "completed");
      EXPECT_LT(row["metrics"]["free_phase"]["max_position_error_m"].get<double>(), 1e-4);
    }
  }
  const std::string md = slurp(d.path() / "control_comparison.md");
  EXPECT_NE(md.find("| Raibert-Craig (S J)^+ |"), std::string::npos);
  EXPECT_NE(r.out.find("Adaptive computed torque"), std::string::npos);
}

TEST(ControlComparisonProgram, FilesAreByteIdenticalForOneAndTwoThreads) {
  const TempDir a, b;
  ASSERT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--quick", "--tasks", "planar", "--threads",
                                                    "1", "--out", a.path().string()})
                .exit_code,
            0);
  ASSERT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--quick", "--tasks", "planar", "--threads",
                                                    "2", "--out", b.path().string()})
                .exit_code,
            0);
  EXPECT_EQ(slurp(a.path() / "control_comparison.json"),
            slurp(b.path() / "control_comparison.json"));
  EXPECT_EQ(slurp(a.path() / "control_comparison.md"), slurp(b.path() / "control_comparison.md"));
}

TEST(ControlComparisonProgram, BadUsageExitsTwo) {
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--threads", "0"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--tasks", "cube"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--bogus"}).exit_code, 2);
  EXPECT_EQ(
      run_program(CONTROL_COMPARISON_BINARY, {"--scenarios", "/nonexistent/folder"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--help"}).exit_code, 0);
}
