// End-to-end runs of the built monte_carlo binary, on short runs (--end-time 0.05) of one
// experiment so each takes a fraction of a second.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

using puma::testing::run_program;
using puma::testing::same_files_for_any_thread_count;
using puma::testing::slurp;
using puma::testing::TempDir;
using puma::testing::with;

namespace {

const std::vector<std::string> kShort = {
    "--experiments", "planar_dnl_case1", "--end-time", "0.05", "--samples", "6", "--quiet"};
const std::vector<std::string> kStudyFiles = {"monte_carlo.json",
                                              "monte_carlo.md",
                                              "draws.csv",
                                              "shard.json",
                                              "histograms/planar_dnl_case1_x50.svg",
                                              "histograms/planar_dnl_case1_x100.svg"};

std::string folder(const TempDir& d, const std::string& name) { return (d.path() / name).string(); }

// Runs shard K/N of the short study into d/shardK.
void run_shard(const TempDir& d, int k, int n, const std::vector<std::string>& more = {}) {
  const auto r =
      run_program(MONTE_CARLO_BINARY,
                  with(with(kShort, more), {"--shard", std::to_string(k) + "/" + std::to_string(n),
                                            "--out", folder(d, "shard" + std::to_string(k))}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace

TEST(MonteCarloProgram, ThreeShardsMergedAreByteIdenticalToOneRun) {
  const TempDir d;
  const auto one = run_program(MONTE_CARLO_BINARY, with(kShort, {"--out", folder(d, "one")}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (int k = 0; k < 3; ++k) ASSERT_NO_FATAL_FAILURE(run_shard(d, k, 3));
  // A shard holds its own draws only (6 draws: 2 per shard per level).
  const auto j = nlohmann::json::parse(slurp(d.path() / "shard1" / "shard.json"));
  EXPECT_EQ(j["draws"], 4);
  EXPECT_FALSE(std::filesystem::exists(d.path() / "shard1" / "monte_carlo.json"));
  // Given in any order.
  const auto merged = run_program(
      MONTE_CARLO_BINARY, {"merge", folder(d, "shard2"), folder(d, "shard0"), folder(d, "shard1"),
                           "--out", folder(d, "merged"), "--quiet"});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const std::string& f : kStudyFiles) {
    const std::string a = slurp(d.path() / "one" / f), b = slurp(d.path() / "merged" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
  const auto study = nlohmann::json::parse(slurp(d.path() / "one" / "monte_carlo.json"));
  ASSERT_EQ(study["levels"].size(), 2u);
  EXPECT_EQ(study["levels"][0]["draws"], 6);
  EXPECT_EQ(study["levels"][0]["percent"], 50);
  const auto& q = study["levels"][1]["metrics"]["free_max_position_error_m"]["quantiles"];
  EXPECT_LE(q["min"].get<double>(), q["p50"].get<double>());
  EXPECT_LE(q["p50"].get<double>(), q["max"].get<double>());
  EXPECT_GT(q["min"].get<double>(), 0.0);
}

TEST(MonteCarloProgram, FilesAreByteIdenticalForOneAndTwoThreads) {
  EXPECT_TRUE(same_files_for_any_thread_count(MONTE_CARLO_BINARY, kShort, kStudyFiles));
}

TEST(MonteCarloProgram, BadShardOptionsExitTwoNamingTheOption) {
  for (const char* bad : {"3/2", "0/0", "x", "2/2"}) {
    const auto r = run_program(MONTE_CARLO_BINARY, {"--shard", bad, "--out", "/nonexistent/x"});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  const auto e = run_program(MONTE_CARLO_BINARY, {"--experiments", "no_such_run"});
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.err.find("--experiments"), std::string::npos) << e.err;
  EXPECT_EQ(run_program(MONTE_CARLO_BINARY, {"--percents", "0"}).exit_code, 2);
  EXPECT_EQ(run_program(MONTE_CARLO_BINARY, {"merge"}).exit_code, 2);
  const auto m = run_program(MONTE_CARLO_BINARY, {"merge", "a", "--seed", "3"});
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("--seed does not apply to merge"), std::string::npos) << m.err;
}

TEST(MonteCarloProgram, MergeRefusesMismatchedOverlappingMissingAndTamperedShards) {
  const TempDir d;
  ASSERT_NO_FATAL_FAILURE(run_shard(d, 0, 2));
  ASSERT_NO_FATAL_FAILURE(run_shard(d, 1, 2, {"--seed", "2"}));
  const auto merge = [&](const std::vector<std::string>& shards) {
    return run_program(MONTE_CARLO_BINARY,
                       with(with({"merge"}, shards), {"--out", folder(d, "m"), "--quiet"}));
  };
  const auto mismatched = merge({folder(d, "shard0"), folder(d, "shard1")});
  EXPECT_EQ(mismatched.exit_code, 2);
  EXPECT_NE(mismatched.err.find("differ in seed"), std::string::npos) << mismatched.err;
  const auto missing = merge({folder(d, "shard0")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("shard 1/2 is missing"), std::string::npos) << missing.err;
  const auto twice = merge({folder(d, "shard0"), folder(d, "shard0")});
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;
  const auto absent = merge({folder(d, "nothing_here")});
  EXPECT_EQ(absent.exit_code, 2);
  EXPECT_NE(absent.err.find("no shard.json"), std::string::npos) << absent.err;
  // A row edited by hand (its metric changed) still parses, but a changed seed does not match.
  std::string csv = slurp(d.path() / "shard0" / "draws.csv");
  const std::size_t comma = csv.find(",completed,");
  ASSERT_NE(comma, std::string::npos);
  csv.insert(csv.rfind(',', comma - 1) + 1, "1");
  std::ofstream(d.path() / "shard0" / "draws.csv", std::ios::binary) << csv;
  const auto tampered = merge({folder(d, "shard0")});
  EXPECT_EQ(tampered.exit_code, 2);
  EXPECT_NE(tampered.err.find("draws.csv': line 2"), std::string::npos) << tampered.err;
  EXPECT_FALSE(std::filesystem::exists(d.path() / "m" / "monte_carlo.json"));
}

// worst_case.json with certified bounds far below what any 50 % draw injects: the check must
// find the violation and exit 1; with bounds far above, the draw is within and exit is 0.
TEST(MonteCarloProgram, AWorstDrawAboveACertifiedBoundExitsOne) {
  const TempDir d;
  const auto bounds = [&](double residual, const std::string& name) {
    nlohmann::json problems = nlohmann::json::array();
    for (const char* direction : {"x_c", "z_c", "phi"})
      problems.push_back({{"task", "planar"},
                          {"law", "dnl"},
                          {"box_percent", 50.0},
                          {"state_set", "trajectory"},
                          {"direction", direction},
                          {"worst_residual", residual},
                          {"ipopt", {{"certified", true}}}});
    const nlohmann::json j = {{"format", "puma560-worst-case/1"},
                              {"settings", {{"min_inertia_ratio", 0.1}, {"sample_period_s", 0.05}}},
                              {"problems", problems}};
    std::ofstream(d.path() / name) << j.dump();
    return folder(d, name);
  };
  const std::vector<std::string> args = {"--experiments", "planar_dnl_case1",
                                         "--end-time",    "0.05",
                                         "--samples",     "2",
                                         "--percents",    "50",
                                         "--quiet"};
  const auto low = run_program(
      MONTE_CARLO_BINARY,
      with(args, {"--worst-case", bounds(1e-9, "low.json"), "--out", folder(d, "low")}));
  EXPECT_EQ(low.exit_code, 1) << low.err;
  EXPECT_NE(low.err.find("violates a certified bound"), std::string::npos) << low.err;
  const auto low_json = nlohmann::json::parse(slurp(d.path() / "low" / "monte_carlo.json"));
  EXPECT_EQ(low_json["pass"], false);
  const auto high = run_program(
      MONTE_CARLO_BINARY,
      with(args, {"--worst-case", bounds(1e9, "high.json"), "--out", folder(d, "high")}));
  EXPECT_EQ(high.exit_code, 0) << high.err;
  const auto j = nlohmann::json::parse(slurp(d.path() / "high" / "monte_carlo.json"));
  ASSERT_EQ(j["worst_draws"].size(), 1u);  // peak torque only: a 0.05 s run has no contact
  EXPECT_EQ(j["worst_draws"][0]["verdict"], "within the certified bounds");
  EXPECT_GT(j["worst_draws"][0]["directions"][0]["sup_residual"].get<double>(), 1e-9);
  const auto bad =
      run_program(MONTE_CARLO_BINARY, with(args, {"--worst-case", folder(d, "none.json")}));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--worst-case"), std::string::npos) << bad.err;
}
