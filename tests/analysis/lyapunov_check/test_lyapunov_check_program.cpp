// The lyapunov_check program as a user runs it: a small run (the smoke test of the default
// suite), byte-identical JSON for --threads 1 and 2, refusals of bad input with exit status 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

namespace {

using namespace puma::testing;

const std::vector<std::string> kSmall = {
    "--samples",          "300", "--bound-samples",     "200", "--end-time",          "0.05",
    "--identity-samples", "5",   "--certify-divisions", "2",   "--certify-max-boxes", "20"};

Outcome lyapunov_check(const std::vector<std::string>& args) {
  return run_program(LYAPUNOV_CHECK_BINARY, args);
}

TEST(LyapunovCheckProgram, SmokeRunWritesItsFilesAndFindsNoViolation) {
  const TempDir dir;
  std::vector<std::string> a = kSmall;
  a.insert(a.end(), {"--out", dir.path().string()});
  const Outcome r = lyapunov_check(a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("skew-symmetry"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir.path() / "lyapunov_check.json"));
  EXPECT_EQ(j["format"], "puma560-lyapunov-check/1");
  EXPECT_EQ(j["passive_runs"].size(), 5u);
  EXPECT_EQ(j["skew_symmetry"]["violations"], 0);
  EXPECT_EQ(j["certified_bounds"]["samples_outside"], 0);
  EXPECT_EQ(j["violations_total"], 0);
  EXPECT_FALSE(slurp(dir.path() / "lyapunov_bounds_table.md").empty());
}

TEST(LyapunovCheckProgram, JsonIsByteIdenticalForOneAndTwoThreads) {
  EXPECT_TRUE(same_files_for_any_thread_count(LYAPUNOV_CHECK_BINARY, with(kSmall, {"--quiet"}),
                                              {"lyapunov_check.json"}));
}

TEST(LyapunovCheckProgram, RefusesBadInputWithStatus2) {
  const TempDir dir;
  EXPECT_EQ(lyapunov_check({"--samples", "0"}).exit_code, 2);
  EXPECT_EQ(lyapunov_check({"--certify-gap", "-1"}).exit_code, 2);
  EXPECT_EQ(lyapunov_check({"--bogus"}).exit_code, 2);
  const Outcome r = lyapunov_check(
      {"--scenarios", (dir.path() / "missing").string(), "--out", dir.path().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

}  // namespace
