// The ik_verify program as a user runs it: a tiny sweep (the smoke test of the default
// suite), its files, byte-identical results across thread counts, and clear refusals of bad
// input with exit status 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using namespace puma::testing;  // run_program, Outcome, TempDir, slurp, write_text

// Runs the binary without a shell, stdout and stderr captured.
Outcome ik_verify(const std::vector<std::string>& args) {
  return run_program(IK_VERIFY_BINARY, args);
}

TEST(IkVerifyProgram, SmokeRunWritesItsFilesAndFindsNoGenericDefect) {
  const TempDir dir;
  const Outcome r = ik_verify(
      {"--samples", "400", "--numeric-samples", "12", "--seed", "3", "--out", dir.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("numeric cross-check on a subsample of 12 poses"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("throughput"), std::string::npos);

  const nlohmann::json j = nlohmann::json::parse(slurp(dir.path() / "ik_verify.json"));
  EXPECT_EQ(j["format"], "puma560-ik-verify/1");
  EXPECT_EQ(j["settings"]["samples"], 400);
  EXPECT_EQ(j["settings"]["numeric_samples"], 12);
  const nlohmann::json& a = j["analytic"];
  EXPECT_EQ(a["poses"], 400);
  int total = 0;
  for (const auto& [name, n] : a["solution_counts"].items()) total += n.get<int>();
  EXPECT_EQ(total, 400);
  EXPECT_EQ(a["solution_counts"]["other"], 0);
  EXPECT_EQ(a["wrong_solutions"]["generic"], 0);
  EXPECT_EQ(a["generating_q_not_recovered"]["generic"], 0);
  EXPECT_EQ(a["numeric"]["poses"], 12);
  EXPECT_EQ(a["numeric"]["missing_solutions"]["generic"], 0);
  EXPECT_LE(a["worst_residual"]["generic_pose"].get<double>(), 1e-12);
  ASSERT_EQ(j["pose_sets"].size(), 8u);
  int per_set = 0;
  for (const auto& s : j["pose_sets"]) per_set += s["poses"].get<int>();
  EXPECT_EQ(per_set, 400);

  const std::string csv = slurp(dir.path() / "worst_cases.csv");
  EXPECT_EQ(csv.rfind("group,index,set,", 0), 0u);
  const nlohmann::json t = nlohmann::json::parse(slurp(dir.path() / "timing.json"));
  EXPECT_EQ(t["format"], "puma560-ik-verify-timing/1");
  EXPECT_GT(t["analytic_poses_per_second"].get<double>(), 0.0);
}

TEST(IkVerifyProgram, ResultsAreByteIdenticalForAnyThreadCount) {
  EXPECT_TRUE(same_files_for_any_thread_count(
      IK_VERIFY_BINARY, {"--samples", "5000", "--numeric-samples", "8", "--seed", "11", "--quiet"},
      {"ik_verify.json", "worst_cases.csv"}));
}

TEST(IkVerifyProgram, RefusesBadInputWithExitStatusTwo) {
  const TempDir dir;
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const fs::path file = dir.path() / "a_file";
  std::ofstream(file) << "x";
  const std::vector<Bad> cases = {
      {{"--samples", "many"}, "--samples expects an integer"},
      {{"--samples", "0"}, "--samples expects an integer in [1, 100000000]"},
      {{"--samples", "100000001"}, "--samples expects an integer in [1, 100000000]"},
      {{"--samples", "12x"}, "--samples expects an integer"},
      {{"--threads", "0"}, "--threads expects an integer in [1, 1024]"},
      {{"--seed", "-4"}, "--seed expects a non-negative integer"},
      {{"--numeric-samples", "-1"}, "--numeric-samples expects an integer in [0, 1000000]"},
      {{"--tool", "nan"}, "--tool expects a tool length in [0, 5] m"},
      {{"--tool", "-0.1"}, "--tool expects a tool length in [0, 5] m"},
      {{"--samples"}, "option --samples needs a value"},
      {{"--frobnicate"}, "unknown argument '--frobnicate'"},
      {{"--out", (file / "sub").string()}, "cannot create the output folder"},
      {{"--model", (dir.path() / "missing.json").string()}, "missing.json"},
  };
  for (const Bad& c : cases) {
    std::vector<std::string> args = c.args;
    if (c.args[0] != "--out") args.insert(args.begin(), {"--out", (dir.path() / "out").string()});
    const Outcome r = ik_verify(args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
    EXPECT_EQ(r.err.rfind("ik_verify: ", 0), 0u) << r.err;
  }
}

TEST(IkVerifyProgram, HelpDescribesTheOptionsAndExitsZero) {
  const Outcome r = ik_verify({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option :
       {"--samples", "--seed", "--threads", "--numeric-samples", "--out", "puma560-ik-verify/1"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

}  // namespace
