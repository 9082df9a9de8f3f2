// The gain_margins program end to end: the smoke run (--quick --no-sim, under a second), its
// files and summary, byte-identical JSON for --threads 1 and 2, and the refusals of bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

using puma::testing::run_program;
using puma::testing::same_files_for_any_thread_count;
using puma::testing::slurp;
using puma::testing::TempDir;

TEST(GainMarginsProgram, QuickRunWritesTheReportAndTheSummary) {
  TempDir d;
  const auto r =
      run_program(GAIN_MARGINS_BINARY, {"--quick", "--no-sim", "--out", d.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("largest stable k_e"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(d.path() / "gain_margins.json"));
  EXPECT_EQ(j["format"], "puma560-gain-margins/1");
  ASSERT_EQ(j["cases"].size(), 2u);
  // planar DNL stable at the thesis gains, the thesis' 3-D DNL at the old sphere placement not
  // (proofs/hybrid_control.md section 7).
  EXPECT_TRUE(j["cases"][0]["force_loop"][0]["stable"].get<bool>());
  EXPECT_FALSE(j["cases"][1]["force_loop"][0]["stable"].get<bool>());
  EXPECT_NE(slurp(d.path() / "gain_margins.md").find("| planar_dnl_case1 |"), std::string::npos);
}

TEST(GainMarginsProgram, OutputIsIdenticalForAnyThreadCount) {
  EXPECT_TRUE(same_files_for_any_thread_count(GAIN_MARGINS_BINARY, {"--quick", "--no-sim"},
                                              {"gain_margins.json", "gain_margins.md"}));
}

TEST(GainMarginsProgram, RefusesBadInput) {
  TempDir d;
  EXPECT_EQ(run_program(GAIN_MARGINS_BINARY, {"--threads", "0"}).exit_code, 2);
  EXPECT_EQ(run_program(GAIN_MARGINS_BINARY, {"--bogus"}).exit_code, 2);
  EXPECT_EQ(
      run_program(GAIN_MARGINS_BINARY, {"--quick", "--scenarios", (d.path() / "none").string()})
          .exit_code,
      2);
  EXPECT_EQ(run_program(GAIN_MARGINS_BINARY, {"--confirm-duration", "x"}).exit_code, 2);
  EXPECT_EQ(run_program(GAIN_MARGINS_BINARY, {"--help"}).exit_code, 0);
}
