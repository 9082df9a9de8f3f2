// End-to-end runs of the built control_comparison binary.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

using puma::testing::run_program;
using puma::testing::same_files_for_any_thread_count;
using puma::testing::slurp;
using puma::testing::TempDir;

namespace {

// Every row names a rule of the file's rule list, with its statement; the thesis rows keep
// the printed gains; the Raibert-Craig K_p is w^2 A(q_c) of the file's own tuning pose and
// target (the numbers, not only the words, come from the rule).
void expect_rows_carry_the_tuning_rule(const nlohmann::json& j) {
  const auto& tuning = j["tuning"];
  const double w = tuning["target"]["omega_n_rad_s"].get<double>();
  EXPECT_NEAR(w, std::sqrt(25000.0), 1e-12);
  EXPECT_NEAR(tuning["target"]["zeta"].get<double>(), 158 / (2 * std::sqrt(25000.0)), 1e-15);
  const auto& A = tuning["poses"]["planar"]["A_kg_m2"];
  ASSERT_EQ(A.size(), 3u);
  for (const auto& row : j["tasks"]["planar"]) {
    const std::string rule = row["tuning"]["rule"];
    ASSERT_TRUE(tuning["rules"].contains(rule)) << row["id"];
    EXPECT_EQ(row["tuning"]["statement"], tuning["rules"][rule]);
    const bool thesis = row["id"] == "dnl_pid" || row["id"] == "passive_pid";
    EXPECT_EQ(rule == "thesis", thesis) << row["id"];
    EXPECT_EQ(row["tuning"]["gains"].empty(), thesis) << row["id"];
    if (row["id"] == "raibert_craig_pinv") {
      EXPECT_EQ(rule, "joint_pd");
      const auto& Kp = row["tuning"]["gains"]["K_p"]["value"];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(Kp[r][c].get<double>(), w * w * A[r][c].get<double>(),
                      1e-12 * w * w * A[0][0].get<double>());
        }
      }
    }
  }
}

}  // namespace

TEST(ControlComparisonProgram, QuickRunWritesBothFilesWithEveryStructure) {
  const TempDir d;
  const auto r = run_program(CONTROL_COMPARISON_BINARY,
                             {"--quick", "--tasks", "planar", "--out", d.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d.path() / "control_comparison.json"));
  EXPECT_EQ(j["format"], "puma560-control-comparison/2");
  ASSERT_EQ(j["tasks"]["planar"].size(), 12u);
  ASSERT_NO_FATAL_FAILURE(expect_rows_carry_the_tuning_rule(j));
  for (const auto& row : j["tasks"]["planar"]) {
    if (row["id"] == "dnl_pid" || row["id"] == "passive_pid") {
      EXPECT_EQ(row["metrics"]["status"], "completed");
      EXPECT_LT(row["metrics"]["free_phase"]["max_position_error_m"].get<double>(), 1e-4);
    }
  }
  const std::string md = slurp(d.path() / "control_comparison.md");
  EXPECT_NE(md.find("| Raibert-Craig (S J)^+ |"), std::string::npos);
  EXPECT_NE(md.find("## Tuning"), std::string::npos);
  EXPECT_NE(md.find("| planar | Raibert-Craig (S J)^+ | `joint_pd`: K_p = w^2 A(q_c)"),
            std::string::npos);
  EXPECT_NE(r.out.find("Adaptive computed torque"), std::string::npos);
}

TEST(ControlComparisonProgram, FilesAreByteIdenticalForOneAndTwoThreads) {
  EXPECT_TRUE(
      same_files_for_any_thread_count(CONTROL_COMPARISON_BINARY, {"--quick", "--tasks", "planar"},
                                      {"control_comparison.json", "control_comparison.md"}));
}

TEST(ControlComparisonProgram, BadUsageExitsTwo) {
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--threads", "0"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--tasks", "cube"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--bogus"}).exit_code, 2);
  EXPECT_EQ(
      run_program(CONTROL_COMPARISON_BINARY, {"--scenarios", "/nonexistent/folder"}).exit_code, 2);
  EXPECT_EQ(run_program(CONTROL_COMPARISON_BINARY, {"--help"}).exit_code, 0);
}
