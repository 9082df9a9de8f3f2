// The workspace program as a user runs it: a smoke run with tiny sample counts (every file
// written, the JSON format), byte-identical output for --threads 1 and 2, and the exit codes
// of bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using namespace puma::testing;  // run_program, Outcome, TempDir, slurp, write_text

Outcome workspace(const std::vector<std::string>& args) {
  return run_program(WORKSPACE_BINARY, args);
}

// Small enough for a few seconds on a loaded machine.
std::vector<std::string> tiny(const fs::path& out, const std::string& threads,
                              const std::string& seed = "5") {
  return {"--samples",
          "400",
          "--levels",
          "2",
          "--seed",
          seed,
          "--threads",
          threads,
          "--out",
          out.string(),
          "--orientations",
          "8",
          "--dexterity-positions",
          "60",
          "--map-cell",
          "0.08",
          "--reference-intervals",
          "400",
          "--heights",
          "0,0.3"};
}

TEST(WorkspaceProgram, SmokeRunWritesTheReportFiles) {
  const TempDir out;
  const Outcome r = workspace(tiny(out.path(), "2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrist_centre"), std::string::npos);
  EXPECT_NE(r.err.find("workspace: done"), std::string::npos);  // progress goes to stderr
  const nlohmann::json j = nlohmann::json::parse(slurp(out.path() / "workspace.json"));
  EXPECT_EQ(j["format"], "puma560-workspace/1");
  ASSERT_EQ(j["solids"].size(), 3u);
  ASSERT_EQ(j["sections"].size(), 4u);  // arm plane free and limited, two heights
  for (const auto& s : j["solids"]) {
    ASSERT_EQ(s["levels"].size(), 2u) << s["name"];
    EXPECT_EQ(s["levels"][1]["samples"], 1600);
    EXPECT_GT(s["levels"][1]["alpha_shape_volume_m3"].get<double>(), 0) << s["name"];
  }
  EXPECT_EQ(j["sections"][0]["name"], "arm_plane_free");
  EXPECT_NEAR(j["sections"][0]["reference_area_m2"].get<double>(),
              j["planar_wrist_annulus"]["area_m2"].get<double>(), 1e-12);
  for (const auto& f : j["files"]) EXPECT_TRUE(fs::exists(out.path() / f.get<std::string>())) << f;
  for (const char* f : {"wrist_centre_alpha.off", "wrist_centre_alpha.ply", "tool_hull.off",
                        "sigma_min_arm_plane.png", "dexterity_arm_plane.svg",
                        "section_arm_plane_free.svg", "convergence.svg", "convergence.csv"})
    EXPECT_TRUE(fs::exists(out.path() / f)) << f;
  EXPECT_EQ(slurp(out.path() / "wrist_centre_alpha.off").rfind("OFF\n", 0), 0u);
  EXPECT_EQ(slurp(out.path() / "sigma_min_arm_plane.png").rfind("\x89PNG", 0), 0u);
}

TEST(WorkspaceProgram, OutputIsByteIdenticalForOneAndTwoThreads) {
  const TempDir one, two, other_seed;
  ASSERT_EQ(workspace(tiny(one.path(), "1")).exit_code, 0);
  ASSERT_EQ(workspace(tiny(two.path(), "2")).exit_code, 0);
  for (const char* f :
       {"workspace.json", "convergence.csv", "wrist_centre_alpha.off", "tool_hull.ply",
        "sigma_min_arm_plane.png", "dexterity_arm_plane.svg", "section_horizontal_z0.3.svg"})
    EXPECT_EQ(slurp(one.path() / f), slurp(two.path() / f)) << f;
  // And the seed matters.
  ASSERT_EQ(workspace(tiny(other_seed.path(), "2", "6")).exit_code, 0);
  EXPECT_NE(slurp(one.path() / "workspace.json"), slurp(other_seed.path() / "workspace.json"));
}

TEST(WorkspaceProgram, BadInputExitsWithTwo) {
  const TempDir out;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--samples", "abc"},
                                             {"--samples", "-5"},
                                             {"--threads", "0"},
                                             {"--levels", "9"},
                                             {"--alpha3", "-1"},
                                             {"--heights", "0,x"},
                                             {"--frobnicate"},
                                             {"--samples"},
                                             {"--model", "/nonexistent/model.json"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", out.path().string()});
    const Outcome r = workspace(a);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_NE(r.err.find("workspace: "), std::string::npos) << args[0];
  }
  EXPECT_EQ(workspace({"--help"}).exit_code, 0);
}

}  // namespace
