// The thesis_claims program as a user runs it: the ten reference scenario files of the source
// tree and its stress variants (scenarios/variants/, each demonstrating its finding), its
// output files, its independence from the thread count, and its exit codes on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using namespace puma::testing;  // run_program, Outcome, TempDir, slurp, write_text

const fs::path kScenarios = fs::path(PUMA_SOURCE_DIR) / "scenarios";

Outcome thesis_claims(const std::vector<std::string>& args) {
  return run_program(THESIS_CLAIMS_BINARY, args);
}

const std::set<std::string> kVerdicts = {"holds", "does not hold", "not evaluable (run diverged)"};

// The real folders in one run, the ten reference runs and the variants in one pool: it is
// the test that every variant still demonstrates its finding, and the variants cost only
// their own runs (about 1.6 times the reference set's time in all, on 2 threads).
TEST(ThesisClaimsProgram, RunsTheReferenceRunsAndTheVariantsAndJudgesEveryClaim) {
  const TempDir out;
  const Outcome r = thesis_claims(
      {"--scenarios", kScenarios.string(), "--out", out.path().string(), "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;

  std::set<std::string> expected_names;
  for (const fs::directory_entry& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".json") expected_names.insert(e.path().stem().string());
  ASSERT_EQ(expected_names.size(), 10u);
  const nlohmann::json manifest =
      nlohmann::json::parse(slurp(kScenarios / "variants" / "variants.json"));
  ASSERT_GE(manifest["variants"].size(), 3u);

  const nlohmann::json j = nlohmann::json::parse(slurp(out.path() / "claims.json"));
  EXPECT_EQ(j["format"], "puma560-thesis-claims/2");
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

  // Every variant of the manifest ran, in its order, into variants/<name>/, and demonstrates
  // the finding its entry states.
  ASSERT_EQ(j["variants"].size(), manifest["variants"].size());
  std::set<std::string> variant_names;
  for (std::size_t k = 0; k < j["variants"].size(); ++k) {
    const nlohmann::json& v = j["variants"][k];
    const std::string name = v["name"];
    variant_names.insert(name);
    EXPECT_EQ(v["file"], manifest["variants"][k]["file"]);
    EXPECT_EQ(v["variant_of"], manifest["variants"][k]["variant_of"]);
    EXPECT_EQ(expected_names.count(v["variant_of"].get<std::string>()), 1u) << name;
    EXPECT_FALSE(v["checks"].empty()) << name;
    EXPECT_EQ(v["demonstrates_finding"], true) << name << ": " << v["checks"].dump();
    EXPECT_EQ(j["variant_findings"][name], true) << name;
    const nlohmann::json summary =
        nlohmann::json::parse(slurp(out.path() / "variants" / name / "summary.json"));
    EXPECT_EQ(summary["scenario"], name);
    EXPECT_EQ(summary["simulation"]["status"], v["experiment"]["simulation"]["status"]) << name;
    EXPECT_EQ(slurp(out.path() / "variants" / name / "trace.csv").rfind("t_s,mode,in_contact", 0),
              0u)
        << name;
  }
  EXPECT_EQ(j["variants_demonstrating_finding"], j["variants"].size());

  std::vector<std::string> ids;
  int holding = 0;
  for (const nlohmann::json& c : j["claims"]) {
    ids.push_back(c["id"]);
    const nlohmann::json& ref = c["reference"];
    holding += ref["verdict"] == "holds" ? 1 : 0;
    EXPECT_EQ(kVerdicts.count(ref["verdict"].get<std::string>()), 1u)
        << c["id"] << ": " << ref["verdict"];
    EXPECT_FALSE(ref["evaluations"].empty()) << c["id"];
    for (const nlohmann::json& e : ref["evaluations"])
      EXPECT_EQ(kVerdicts.count(e["verdict"].get<std::string>()), 1u)
          << c["id"] << " " << e["subject"];
    if (ref["verdict"] != "holds") {
      EXPECT_FALSE(ref["explanation"].get<std::string>().empty()) << c["id"];
    }
    // The variant column names only variants of the set, each judged on itself.
    for (const nlohmann::json& v : c["variants"]) {
      EXPECT_EQ(variant_names.count(v["variant"].get<std::string>()), 1u) << c["id"];
      for (const nlohmann::json& e : v["evaluations"]) {
        const std::vector<std::string> runs = e["runs"];
        EXPECT_NE(std::find(runs.begin(), runs.end(), v["variant"].get<std::string>()), runs.end())
            << c["id"] << " " << e["subject"];
      }
    }
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"1a", "1b", "2a", "2b", "3a", "3b", "3c", "4", "5", "6",
                                           "7a", "7b", "8", "9", "10", "11"}));
  EXPECT_EQ(j["reference_verdict_counts"]["holds"], holding);
  // Stability (claim 11) judges every run, and says "does not hold" exactly for the diverged ones.
  const nlohmann::json& stability = j["claims"].back()["reference"];
  ASSERT_EQ(stability["evaluations"].size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    const bool diverged = j["experiments"][k]["simulation"]["status"] == "diverged";
    EXPECT_EQ(stability["evaluations"][k]["verdict"] == "does not hold", diverged) << order[k];
  }
  EXPECT_EQ(j["claims"].back()["variants"].size(), j["variants"].size());

  const std::string md = slurp(out.path() / "claims.md");
  EXPECT_NE(md.find("| claim | thesis value | reference configuration | stress variants |"),
            std::string::npos);
  for (const std::string& n : expected_names)
    EXPECT_NE(md.find("| " + n + " |"), std::string::npos) << n;
  for (const std::string& n : variant_names)
    EXPECT_NE(md.find("| " + n + " |"), std::string::npos) << n;
  // One progress line per experiment on stderr, the table on stdout.
  const std::size_t total = 10 + variant_names.size();
  for (std::size_t k = 1; k <= total; ++k) {
    std::string line = "[";  // (built in steps: GCC 12 warns falsely on "[" + to_string(k))
    line += std::to_string(k);
    line += "/";
    line += std::to_string(total);
    line += "]";
    EXPECT_NE(r.err.find(line), std::string::npos) << r.err;
  }
  EXPECT_EQ(r.out.rfind("id   reference", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("demonstrates its finding: yes"), std::string::npos) << r.out;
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

// A variant folder for the short set: a renamed copy of the short sphere run (the cheapest
// run that reaches the contact), with the manifest entry `entry` (default: a valid one).
const char* const kCopyEntry =
    R"({"file": "sphere_passive_case1_copy.json", "variant_of": "sphere_passive_case1",
        "choice": "none, a copy", "finding": "a copy completes like its reference run",
        "expect": {"status": "completed"}})";

void write_short_variants(const fs::path& dir, const std::string& entry = kCopyEntry) {
  fs::create_directories(dir);
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(slurp(kScenarios / "sphere_passive_case1.json"));
  s["name"] = "sphere_passive_case1_copy";
  s["simulation"]["end_time_s"] = 2.6;
  write_text(dir / "sphere_passive_case1_copy.json", s.dump(2));
  write_text(dir / "variants.json",
             R"({"format": "puma560-variants/1", "variants": [)" + entry + "]}");
}

TEST(ThesisClaimsProgram, OutputDoesNotDependOnTheThreadCount) {
  const TempDir tmp;
  write_short_scenarios(tmp.path() / "scenarios");
  write_short_variants(tmp.path() / "scenarios" / "variants");  // the default variants folder
  const fs::path out1 = tmp.path() / "out1", out2 = tmp.path() / "out2";
  const Outcome r1 = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--out",
                                    out1.string(), "--threads", "1"});
  const Outcome r2 = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--out",
                                    out2.string(), "--threads", "2"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string j1 = slurp(out1 / "claims.json");
  ASSERT_FALSE(j1.empty());
  const nlohmann::json j = nlohmann::json::parse(j1);
  EXPECT_EQ(j["experiments"].size(), 2u);
  ASSERT_EQ(j["variants"].size(), 1u);
  EXPECT_EQ(j["variants"][0]["demonstrates_finding"], true) << j["variants"][0]["checks"];
  // A copy of its reference run gets the reference verdicts.
  for (const nlohmann::json& c : j["claims"])
    for (const nlohmann::json& v : c["variants"])
      EXPECT_EQ(v["verdict"], v["reference_verdict"]) << c["id"];
  EXPECT_TRUE(j1 == slurp(out2 / "claims.json"));
  EXPECT_TRUE(slurp(out1 / "claims.md") == slurp(out2 / "claims.md"));
  for (const char* name : {"planar_dnl_case1", "sphere_passive_case1"})
    EXPECT_TRUE(slurp(out1 / name / "summary.json") == slurp(out2 / name / "summary.json")) << name;
  const fs::path copy = fs::path("variants") / "sphere_passive_case1_copy" / "summary.json";
  EXPECT_FALSE(slurp(out1 / copy).empty());
  EXPECT_TRUE(slurp(out1 / copy) == slurp(out2 / copy));
}

TEST(ThesisClaimsProgram, NoVariantsSkipsTheVariantsFolder) {
  const TempDir tmp;
  const fs::path dir = tmp.path() / "scenarios";
  fs::create_directories(dir / "variants");
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(slurp(kScenarios / "planar_dnl_case1.json"));
  s["simulation"]["end_time_s"] = 0.2;  // free motion only: a fraction of a second
  write_text(dir / "planar_dnl_case1.json", s.dump(2));
  write_text(dir / "variants" / "variants.json", "not a manifest");  // never read
  const Outcome r = thesis_claims(
      {"--scenarios", dir.string(), "--out", (tmp.path() / "out").string(), "--no-variants"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(tmp.path() / "out" / "claims.json"));
  EXPECT_TRUE(j["variants"].empty());
  EXPECT_EQ(j["variant_count"], 0);
  EXPECT_NE(r.out.find("no stress variants run"), std::string::npos) << r.out;
  // Without --no-variants the same folder is bad input.
  const Outcome bad =
      thesis_claims({"--scenarios", dir.string(), "--out", (tmp.path() / "out2").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("variants.json: not valid JSON"), std::string::npos) << bad.err;
}

// Runs on the short set with a variants folder made by `prepare`; expects exit 2 with every
// one of `words` in the message. Nothing runs: the manifest is checked before any simulation.
::testing::AssertionResult refuses_variants(const std::function<void(const fs::path&)>& prepare,
                                            const std::vector<std::string>& words) {
  const TempDir tmp;
  write_short_scenarios(tmp.path() / "scenarios");
  const fs::path variants = tmp.path() / "variants";
  prepare(variants);
  const Outcome r = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--variants",
                                   variants.string(), "--out", (tmp.path() / "out").string()});
  if (r.exit_code != 2)
    return ::testing::AssertionFailure() << "exit " << r.exit_code << ", not 2: " << r.err;
  for (const std::string& w : words)
    if (r.err.find(w) == std::string::npos)
      return ::testing::AssertionFailure() << "no '" << w << "' in: " << r.err;
  if (fs::exists(tmp.path() / "out" / "claims.json"))
    return ::testing::AssertionFailure() << "claims.json written";
  return ::testing::AssertionSuccess();
}

// The preparation of a short variants folder from which `file` is then removed.
std::function<void(const fs::path&)> short_variants_without(const std::string& file) {
  return [file](const fs::path& d) {
    write_short_variants(d);
    fs::remove(d / file);
  };
}

TEST(ThesisClaimsProgram, AListedVariantFileThatDoesNotExistIsBadInput) {
  EXPECT_TRUE(refuses_variants(
      short_variants_without("sphere_passive_case1_copy.json"),
      {"variants.json: key 'variants[0].file': 'sphere_passive_case1_copy.json' is not a file"}));
}

TEST(ThesisClaimsProgram, AVariantFileTheManifestDoesNotListIsBadInput) {
  EXPECT_TRUE(refuses_variants(
      [](const fs::path& d) {
        write_short_variants(d);
        write_text(d / "stray.json", "{}");
      },
      {"variants.json: the variants folder has 'stray.json', which the manifest does not list"}));
}

TEST(ThesisClaimsProgram, AVariantOfNoReferenceScenarioIsBadInput) {
  std::string entry = kCopyEntry;
  entry.replace(entry.find("\"variant_of\": \"sphere_passive_case1\""),
                std::string("\"variant_of\": \"sphere_passive_case1\"").size(),
                "\"variant_of\": \"sphere_dnl_case1\"");
  EXPECT_TRUE(
      refuses_variants([&](const fs::path& d) { write_short_variants(d, entry); },
                       {"key 'variants[0].variant_of': 'sphere_dnl_case1' names no reference "
                        "scenario (they are: planar_dnl_case1, sphere_passive_case1)"}));
}

TEST(ThesisClaimsProgram, AVariantsFolderWithoutManifestOrMissingIsBadInput) {
  EXPECT_TRUE(refuses_variants(short_variants_without("variants.json"),
                               {"variants.json: no variants manifest"}));
  EXPECT_TRUE(refuses_variants([](const fs::path&) {}, {"variants folder", "does not exist"}));
  const Outcome both = thesis_claims({"--variants", "x", "--no-variants"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--variants and --no-variants exclude each other"), std::string::npos)
      << both.err;
}

// thesis_claims on the scenarios folder `scenarios`, writing under tmp/out: exit 2 and a message
// naming `named`.
::testing::AssertionResult refused_naming(const TempDir& tmp, const fs::path& scenarios,
                                          const std::string& named) {
  const Outcome r =
      thesis_claims({"--scenarios", scenarios.string(), "--out", (tmp.path() / "out").string()});
  if (r.exit_code != 2)
    return ::testing::AssertionFailure() << "exit " << r.exit_code << "\n" << r.err;
  if (r.err.find(named) == std::string::npos)
    return ::testing::AssertionFailure() << "the message does not name " << named << ":\n" << r.err;
  return ::testing::AssertionSuccess();
}

TEST(ThesisClaimsProgram, AMissingScenarioFolderIsBadInput) {
  const TempDir tmp;
  EXPECT_TRUE(refused_naming(tmp, tmp.path() / "nowhere", "nowhere"));
}

TEST(ThesisClaimsProgram, AMalformedScenarioIsBadInputNamingTheFile) {
  const TempDir tmp;
  fs::create_directories(tmp.path() / "scenarios");
  write_text(tmp.path() / "scenarios" / "broken_case.json", "{\"format\": \"puma560-scenario/1\",");
  EXPECT_TRUE(refused_naming(tmp, tmp.path() / "scenarios", "broken_case.json"));
}

// A scenario's "name" becomes the folder of its run under OUT: "../../x" or an absolute
// name once wrote summary.json and trace.csv anywhere. Every name that is not one plain
// path component, or that is one of the program's own outputs, is bad input naming the file
// and the key, before anything runs or is written.
TEST(ThesisClaimsProgram, AScenarioNameThatIsNotOnePlainPathComponentIsBadInput) {
  const TempDir tmp;
  std::ifstream in(kScenarios / "planar_dnl_case1.json");
  nlohmann::json scenario = nlohmann::json::parse(in);
  const std::string absolute = (tmp.path() / "absolute_target").string();
  const std::vector<std::string> names = {"../../escape",
                                          absolute,
                                          "a/b",
                                          "..",
                                          ".",
                                          ".hidden",
                                          "tab\tname",
                                          "a\\b",
                                          "claims.json",
                                          "variants",
                                          std::string(300, 'x'),
                                          "CLAIMS.JSON",
                                          "stdout.txt",
                                          "-dash",
                                          "IN_PROGRESS",
                                          "index.html",
                                          "Summary.json",
                                          "a\u202eb",
                                          "c\xc2\x9b"
                                          "2Jd",
                                          "caf\u00e9"};
  for (const std::string& name : names) {
    const fs::path dir = tmp.path() / "scenarios";
    fs::remove_all(dir);
    fs::create_directories(dir);
    scenario["name"] = name;
    write_text(dir / "hostile.json", scenario.dump(2));
    const fs::path out = tmp.path() / "out" / "deep";
    const Outcome r =
        thesis_claims({"--scenarios", dir.string(), "--no-variants", "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("hostile.json: key 'name'"), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(r.err.find('\t'), std::string::npos) << "a control character echoed raw";
    EXPECT_FALSE(fs::exists(tmp.path() / "escape")) << name;
    EXPECT_FALSE(fs::exists(absolute)) << name;
    EXPECT_FALSE(fs::exists(out / "claims.json")) << name;
  }
}

// Names that pass the rule but cannot both be folders there: two that differ only in case
// (one folder on a case-insensitive file system), or a file of that name already in OUT.
// Both are bad input before any run (once exit 3 after all the runs).
TEST(ThesisClaimsProgram, RunFoldersThatWouldCollideAreBadInputBeforeAnyRun) {
  const TempDir tmp;
  std::ifstream in(kScenarios / "planar_dnl_case1.json");
  nlohmann::json scenario = nlohmann::json::parse(in);
  const fs::path dir = tmp.path() / "scenarios";
  fs::create_directories(dir);
  scenario["name"] = "Run_a";
  write_text(dir / "one.json", scenario.dump(2));
  scenario["name"] = "run_A";
  write_text(dir / "two.json", scenario.dump(2));
  const fs::path out = tmp.path() / "out";
  Outcome r = thesis_claims({"--scenarios", dir.string(), "--no-variants", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ignoring case"), std::string::npos) << r.err;

  fs::remove(dir / "two.json");
  fs::create_directories(out);
  write_text(out / "Run_a", "a file where the run folder would go");
  r = thesis_claims({"--scenarios", dir.string(), "--no-variants", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot create the output folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "claims.json"));
}

// Issue 18: a manifest path that is not a regular file was "no variants manifest"; a scenario
// with a key given twice ran with the last value.
TEST(ThesisClaimsProgram, AManifestThatIsNotARegularFileIsBadInputNamingIt) {
  EXPECT_TRUE(refuses_variants(
      [](const fs::path& d) {
        write_short_variants(d);
        fs::remove(d / "variants.json");
        fs::create_directories(d / "variants.json");
      },
      {"variants.json: is a directory, not a regular file"}));
}

TEST(ThesisClaimsProgram, AScenarioWithAKeyGivenTwiceIsBadInputNamingFileAndKey) {
  const TempDir tmp;
  fs::create_directories(tmp.path() / "scenarios");
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(slurp(kScenarios / "planar_dnl_case1.json"));
  s["simulation"]["end_time_s"] = 0.2;
  std::string text = s.dump(2);
  text.insert(text.find("\"end_time_s\""), "\"end_time_s\": 0.1,\n");
  write_text(tmp.path() / "scenarios" / "twice.json", text);
  const Outcome r = thesis_claims({"--scenarios", (tmp.path() / "scenarios").string(), "--out",
                                   (tmp.path() / "out").string(), "--no-variants"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("twice.json: key 'simulation.end_time_s': duplicate key"), std::string::npos)
      << r.err;
}

TEST(ThesisClaimsProgram, ABadThreadCountIsBadUsage) {
  const Outcome r = thesis_claims({"--threads", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
}

}  // namespace
