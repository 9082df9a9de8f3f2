// The normal_mobility binary end to end, with small sample counts: files, format, the same
// output for any thread count, bad input refused with exit status 2.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

namespace {

using namespace puma::testing;  // run_program, with, TempDir, slurp

const std::vector<std::string> kSmall = {"--samples", "500", "--grid", "16"};

TEST(NormalMobilityProgram, WritesItsFilesAndSummary) {
  const TempDir dir;
  const auto r = run_program(NORMAL_MOBILITY_BINARY, with(kSmall, {"--out", dir.path().string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"normal_mobility.json", "normal_mobility.md", "mobility_map.svg"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "normal_mobility.json"));
  EXPECT_EQ(j["format"], "puma560-normal-mobility/1");
  const auto& p = j["random_poses"];
  EXPECT_EQ(p["drawn"], 500);
  const double f = p["mu_nonpositive"]["fraction"];
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 0.5);
  EXPECT_LE(p["mu_nonpositive"]["wilson_95_lower"].get<double>(), f);
  EXPECT_GE(p["mu_nonpositive"]["wilson_95_upper"].get<double>(), f);
  EXPECT_GT(p["min_mu_inertia_weighted_per_kg"].get<double>(), 0);
  EXPECT_EQ(j["slice"]["cells"].size(), 256u);
  EXPECT_EQ(slurp(dir.path() / "mobility_map.svg").rfind("<svg", 0), 0u);
  EXPECT_NE(r.out.find("mu <= 0"), std::string::npos) << r.out;
}

TEST(NormalMobilityProgram, OutputDoesNotDependOnTheThreadCount) {
  EXPECT_TRUE(same_files_for_any_thread_count(
      NORMAL_MOBILITY_BINARY, kSmall,
      {"normal_mobility.json", "normal_mobility.md", "mobility_map.svg"}, {"1", "3"}));
}

TEST(NormalMobilityProgram, RefusesBadInputWithStatusTwo) {
  const TempDir dir;
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--samples", "0"},
                                               {"--slice", "1,2,3"},
                                               {"--slice", "a,b,c,d"},
                                               {"--tool", "-1"},
                                               {"--grid", "1"},
                                               {"--bogus"}}) {
    const auto r = run_program(NORMAL_MOBILITY_BINARY, with(args, {"--out", dir.path().string()}));
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("normal_mobility: "), std::string::npos) << r.err;
  }
}

}  // namespace
