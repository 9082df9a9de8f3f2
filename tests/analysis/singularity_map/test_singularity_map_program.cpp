// The singularity_map binary end to end, with tiny sample counts: files, format, exit
// statuses, and the same output for any thread count.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

namespace {

using namespace puma::testing;  // run_program, Outcome, TempDir, slurp, write_text

const std::vector<std::string> kSmall = {"--samples", "300",         "--grid",
                                         "200",       "--tolerance", "1e-5"};

TEST(SingularityMapProgram, WritesItsFilesAndSummary) {
  const TempDir dir;
  const auto r = run_program(SINGULARITY_MAP_BINARY, with(kSmall, {"--out", dir.path().string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"singularity_map.json", "curves.csv", "aspect_map.svg", "cartesian_section.svg",
        "shoulder_cylinder.off", "elbow_sphere_stretched.off", "elbow_sphere_folded.off"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "singularity_map.json"));
  EXPECT_EQ(j["format"], "puma560-singularity-map/1");
  EXPECT_EQ(j["arrangement"]["faces"], 6);
  EXPECT_EQ(j["grid_check"]["regions"], 6);
  EXPECT_EQ(j["aspects_in_joint_space"], 12);
  EXPECT_EQ(j["aspects"].size(), 6u);
  for (const char* v : {"determinant_matches", "refinement_stable", "grid_agrees",
                        "labels_constant", "non_cuspidal"})
    EXPECT_TRUE(j["verdicts"][v].get<bool>()) << v;
  EXPECT_NE(r.out.find("6 faces"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("non-cuspidality"), std::string::npos);  // progress on stderr
  EXPECT_EQ(slurp(dir.path() / "shoulder_cylinder.off").rfind("OFF\n", 0), 0u);
}

TEST(SingularityMapProgram, OutputDoesNotDependOnTheThreadCount) {
  EXPECT_TRUE(same_files_for_any_thread_count(
      SINGULARITY_MAP_BINARY, kSmall,
      {"singularity_map.json", "aspect_map.svg", "shoulder_cylinder.off"}, {"1", "2"},
      /*same_stdout=*/true));
}

TEST(SingularityMapProgram, BadInputExitsWithStatus2) {
  const TempDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--samples", "0"},
        {"--threads", "two"},
        {"--grid", "3"},
        {"--tolerance", "-1"},
        {"--bogus"},
        {"--seed"},
        {"--model", (dir.path() / "missing.json").string()}}) {
    const auto r = run_program(SINGULARITY_MAP_BINARY, with(args, {"--out", dir.path().string()}));
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("singularity_map: "), std::string::npos);
  }
}

}  // namespace
