// The thesis_claims program as a user runs it: the ten scenario files of the source tree, its
// output files, its independence from the thread count, and its exit codes on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace {

namespace fs = std::filesystem;
using namespace puma_analysis_test;  // run_program, Outcome, TempDir, slurp, write_text

const fs::path kScenarios = fs::path(PUMA_SOURCE_DIR) / "scenarios";

Outcome thesis_claims(const std::vector<std::string>& args) {
  return run_program(THESIS_CLAIMS_BINARY, args);
}

const std::set<std::string> kVerdicts = {"holds", "does not hold", "not evaluable (run diverged)"};

TEST(ThesisClaimsProgram, RunsTheTenExperimentsAndJudgesEveryClaim) {
  const TempDir out;
  const Outcome r = thesis_claims(
      {"--scenarios", kScenarios.string(), "--out", out.path().string(), "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  std::set<std::string> expected_names;
  for (const fs::directory_entry& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".json") expected_names.insert(e.path().stem().string());
  ASSERT_EQ(expected_names.size(), 10u);

  const nlohmann::json j = nlohmann::json::parse(slurp(out.path() / "claims.json"));
  EXPECT_EQ(j["format"], "puma560-thesis-claims/1");
  std::set<std::string> names;
  std::vector<std::string> order;
  for (const nlohmann::json& x : j["experiments"]) {
    const std::string name = x["name"];
    names.insert(name);
    order.push_back(name);
    const std::string status = x["simulation"]["status"];
    EXPECT_TRUE(status == "completed" || status == "diverged" || status == "failed") << name;
    if (status != "completed") {
      EXPECT_FALSE(x["simulation"]["message"].get<std::string>().empty()) << name;
    }
    // Every run has its summary and its trace, for the figures.
    const nlohmann::json summary = nlohmann::json::parse(slurp(out.path() / name / "summary.json"));
    EXPECT_EQ(summary["scenario"], name);
    EXPECT_EQ(summary["simulation"]["status"], status) << name;
    EXPECT_EQ(slurp(out.path() / name / "trace.csv").rfind("t_s,mode,in_contact", 0), 0u) << name;
  }
  EXPECT_EQ(names, expected_names);
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));

  std::vector<std::string> ids;
  for (const nlohmann::json& c : j["claims"]) {
    ids.push_back(c["id"]);
    EXPECT_EQ(kVerdicts.count(c["verdict"].get<std::string>()), 1u)
        << c["id"] << ": " << c["verdict"];
    EXPECT_FALSE(c["evaluations"].empty()) << c["id"];
    for (const nlohmann::json& e : c["evaluations"])
      EXPECT_EQ(kVerdicts.count(e["verdict"].get<std::string>()), 1u)
          << c["id"] << " " << e["subject"];
    if (c["verdict"] != "holds") {
      EXPECT_FALSE(c["explanation"].get<std::string>().empty()) << c["id"];
    }
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"1a", "1b", "2a", "2b", "3a", "3b", "3c", "4", "5", "6",
                                           "7a", "7b", "8", "9", "10", "11"}));
  // Stability (claim 11) judges every run, and says "does not hold" exactly for the diverged ones.
  const nlohmann::json& stability = j["claims"].back();
  ASSERT_EQ(stability["evaluations"].size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    const bool diverged = j["experiments"][k]["simulation"]["status"] == "diverged";
    EXPECT_EQ(stability["evaluations"][k]["verdict"] == "does not hold", diverged) << order[k];
  }

  const std::string md = slurp(out.path() / "claims.md");
  EXPECT_NE(md.find("| claim | thesis value | measured | verdict | explanation |"),
            std::string::npos);
  for (const std::string& n : expected_names)
    EXPECT_NE(md.find("| " + n + " |"), std::string::npos) << n;
  // One progress line per experiment on stderr, the table on stdout.
  for (int k = 1; k <= 10; ++k) {
    std::string line = "[";  // (built in steps: GCC 12 warns falsely on "[" + to_string(k))
    line += std::to_string(k);
    line += "/10]";
    EXPECT_NE(r.err.find(line), std::string::npos) << r.err;
  }
  EXPECT_EQ(r.out.rfind("id   verdict", 0), 0u) << r.out;
}

// Two scenario files, shortened to just past the settled part of the contact, in a folder.
void write_short_scenarios(const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& [file, end] :
       {std::pair{"planar_dnl_case1.json", 3.6}, std::pair{"sphere_passive_case1.json", 2.6}}) {
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(slurp(kScenarios / file));
    s["simulation"]["end_time_s"] = end;
    write_text(dir / file, s.dump(2));
  }
}

TEST(ThesisClaimsProgram, OutputDoesNotDependOnTheThreadCount) {
  const TempDir tmp;
  write_short_scenarios(tmp.path() / "scenarios");
  const fs::path out1 = tmp.path() / "out1", out2 = tmp.path() / "out2";
  const Outcome r1 = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--out",
                                    out1.string(), "--threads", "1"});
  const Outcome r2 = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--out",
                                    out2.string(), "--threads", "2"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string j1 = slurp(out1 / "claims.json");
  ASSERT_FALSE(j1.empty());
  EXPECT_EQ(nlohmann::json::parse(j1)["experiments"].size(), 2u);
  EXPECT_TRUE(j1 == slurp(out2 / "claims.json"));
  EXPECT_TRUE(slurp(out1 / "claims.md") == slurp(out2 / "claims.md"));
  for (const char* name : {"planar_dnl_case1", "sphere_passive_case1"})
    EXPECT_TRUE(slurp(out1 / name / "summary.json") == slurp(out2 / name / "summary.json")) << name;
}

TEST(ThesisClaimsProgram, AMissingScenarioFolderIsBadInput) {
  const TempDir tmp;
  const Outcome r = thesis_claims(
      {"--scenarios", (tmp.path() / "nowhere").string(), "--out", (tmp.path() / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
}

TEST(ThesisClaimsProgram, AMalformedScenarioIsBadInputNamingTheFile) {
  const TempDir tmp;
  fs::create_directories(tmp.path() / "scenarios");
  write_text(tmp.path() / "scenarios" / "broken_case.json", "{\"format\": \"puma560-scenario/1\",");
  const Outcome r = thesis_claims(
      {"--scenarios", (tmp.path() / "scenarios").string(), "--out", (tmp.path() / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken_case.json"), std::string::npos) << r.err;
}

TEST(ThesisClaimsProgram, ABadThreadCountIsBadUsage) {
  const Outcome r = thesis_claims({"--threads", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
}

}  // namespace
