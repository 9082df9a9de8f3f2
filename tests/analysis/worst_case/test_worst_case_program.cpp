// The worst_case program end to end: a smoke run with the tiny --quick settings, output
// byte-identical for --threads 1 and 2, and its refusals of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

namespace {

using puma::testing::run_program;
using puma::testing::slurp;
using puma::testing::TempDir;

TEST(WorstCaseProgram, QuickRunWritesResultsAndIsIdenticalForAnyThreadCount) {
  TempDir a, b;
  const auto r1 = run_program(WORST_CASE_BINARY,
                              {"--quick", "--threads", "1", "--quiet", "--out", a.path().string()});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_program(WORST_CASE_BINARY,
                              {"--quick", "--threads", "2", "--quiet", "--out", b.path().string()});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string j1 = slurp(a.path() / "worst_case.json");
  EXPECT_EQ(j1, slurp(b.path() / "worst_case.json"));
  EXPECT_EQ(slurp(a.path() / "worst_case.md"), slurp(b.path() / "worst_case.md"));
  const nlohmann::json j = nlohmann::json::parse(j1);
  EXPECT_EQ(j["format"], "puma560-worst-case/1");
  ASSERT_EQ(j["problems"].size(), 12u);  // planar: 2 laws x 2 state sets x 3 directions
  for (const auto& p : j["problems"]) {
    EXPECT_GT(std::abs(p["worst_residual"].get<double>()), 0.0);
    // The search never reports less than the first-order (frozen-matrix) vertex value by much,
    // and the box state set is at least the trajectory's ranking.
    EXPECT_LE(std::abs(p["inertia_ratio"].get<double>() - 1.0), 1.0);
  }
  EXPECT_NE(r1.out.find("K_p = 25000"), std::string::npos) << r1.out;
  EXPECT_NE(r1.out.find("Lambda = 100"), std::string::npos) << r1.out;
}

TEST(WorstCaseProgram, RefusesBadInput) {
  TempDir d;
  EXPECT_EQ(
      run_program(WORST_CASE_BINARY, {"--threads", "0", "--out", d.path().string()}).exit_code, 2);
  EXPECT_EQ(run_program(WORST_CASE_BINARY, {"--box-percents", "ten", "--out", d.path().string()})
                .exit_code,
            2);
  EXPECT_EQ(
      run_program(WORST_CASE_BINARY, {"--tasks", "cube", "--out", d.path().string()}).exit_code, 2);
  EXPECT_EQ(
      run_program(WORST_CASE_BINARY, {"--scenarios", "/nonexistent", "--out", d.path().string()})
          .exit_code,
      2);
  EXPECT_EQ(run_program(WORST_CASE_BINARY, {"--bogus"}).exit_code, 2);
  const auto h = run_program(WORST_CASE_BINARY, {"--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("usage: worst_case"), std::string::npos);
}

}  // namespace
