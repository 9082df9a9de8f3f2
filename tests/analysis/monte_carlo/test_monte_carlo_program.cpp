// End-to-end runs of the built monte_carlo binary, on short runs (--end-time 0.05) of one
// experiment so each takes a fraction of a second.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

using puma::testing::run_program;
using puma::testing::same_files_for_any_thread_count;
using puma::testing::slurp;
using puma::testing::TempDir;
using puma::testing::with;
using puma::testing::write_text;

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
  // The shards given to merge, and what its refusal says.
  struct Refusal {
    std::vector<std::string> shards;
    std::string message;
  };
  const std::vector<Refusal> refusals = {
      {.shards = {folder(d, "shard0"), folder(d, "shard1")}, .message = "differ in seed"},
      {.shards = {folder(d, "shard0")}, .message = "shard 1/2 is missing"},
      {.shards = {folder(d, "shard0"), folder(d, "shard0")}, .message = "given twice"},
      {.shards = {folder(d, "nothing_here")}, .message = "no shard.json"},
  };
  for (const Refusal& refusal : refusals) {
    const auto r = merge(refusal.shards);
    EXPECT_EQ(r.exit_code, 2) << refusal.message;
    EXPECT_NE(r.err.find(refusal.message), std::string::npos) << r.err;
  }
  // A row edited by hand (its metric changed) still parses, but a changed seed does not match.
  std::string csv = slurp(d.path() / "shard0" / "draws.csv");
  const std::size_t comma = csv.find(",completed,");
  ASSERT_NE(comma, std::string::npos);
  csv.insert(csv.rfind(',', comma - 1) + 1, "1");
  std::ofstream(d.path() / "shard0" / "draws.csv", std::ios::binary) << csv;
  const auto tampered = merge({folder(d, "shard0")});
  EXPECT_EQ(tampered.exit_code, 2);
  EXPECT_NE(tampered.err.find("draws.csv': not the file the shard wrote"), std::string::npos)
      << tampered.err;
  EXPECT_FALSE(std::filesystem::exists(d.path() / "m" / "monte_carlo.json"));
}

namespace {

// A worst_case.json of planar/dnl trajectory problems at 50 %, one bound per direction.
std::string bounds_file(const TempDir& d, const std::string& name,
                        const std::map<std::string, double>& bound_of,
                        double sample_period_s = 0.05) {
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& [direction, residual] : bound_of)
    problems.push_back({{"task", "planar"},
                        {"law", "dnl"},
                        {"box_percent", 50.0},
                        {"state_set", "trajectory"},
                        {"direction", direction},
                        {"worst_residual", residual},
                        {"ipopt", {{"certified", true}}}});
  const nlohmann::json j = {
      {"format", "puma560-worst-case/1"},
      {"settings", {{"min_inertia_ratio", 0.1}, {"sample_period_s", sample_period_s}}},
      {"problems", problems}};
  return d.write(name, j.dump());
}

const std::vector<std::string> kCheckArgs = {
    "--experiments", "planar_dnl_case1", "--end-time", "0.05", "--samples", "3", "--percents", "50",
    "--quiet"};

// The residual checks of one run, by direction.
std::map<std::string, nlohmann::json> checks_by_direction(const std::filesystem::path& out) {
  std::map<std::string, nlohmann::json> by;
  const auto j = nlohmann::json::parse(slurp(out / "monte_carlo.json"));
  for (const auto& c : j["residual_checks"]) by[c["direction"]] = c;
  return by;
}

}  // namespace

// Bounds far below what any 50 % draw injects: the check must find them and exit 1; far
// above, every direction is within and the exit status is 0.
TEST(MonteCarloProgram, ADrawAboveWorstCasesLocalMaximumExitsOne) {
  const TempDir d;
  const auto low = run_program(
      MONTE_CARLO_BINARY,
      with(kCheckArgs, {"--worst-case",
                        bounds_file(d, "low.json", {{"x_c", 1e-9}, {"z_c", 1e-9}, {"phi", 1e-9}}),
                        "--out", folder(d, "low")}));
  EXPECT_EQ(low.exit_code, 1) << low.err;
  EXPECT_NE(low.err.find("exceeds worst_case's KKT-verified local maximum"), std::string::npos)
      << low.err;
  const auto low_json = nlohmann::json::parse(slurp(d.path() / "low" / "monte_carlo.json"));
  EXPECT_EQ(low_json["pass"], false);
  EXPECT_EQ(low_json["cross_check"]["violations"], 3);
  const auto high = run_program(
      MONTE_CARLO_BINARY,
      with(kCheckArgs,
           {"--worst-case", bounds_file(d, "high.json", {{"x_c", 1e9}, {"z_c", 1e9}, {"phi", 1e9}}),
            "--out", folder(d, "high")}));
  EXPECT_EQ(high.exit_code, 0) << high.err;
  const auto by = checks_by_direction(d.path() / "high");
  ASSERT_EQ(by.size(), 3u);
  for (const auto& [direction, c] : by) {
    EXPECT_EQ(c["verdict"], "within worst_case's local maximum") << direction;
    EXPECT_EQ(c["draws_checked"], 3) << direction;  // every draw, not only the worst ones
    EXPECT_GT(c["largest_sup_residual"].get<double>(), 1e-9) << direction;
  }
  const auto bad =
      run_program(MONTE_CARLO_BINARY, with(kCheckArgs, {"--worst-case", folder(d, "none.json")}));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--worst-case"), std::string::npos) << bad.err;
}

// Each direction against its own bound: only z_c's is exceeded (x_c's and phi's are far
// above anything a draw injects, and different), so exactly z_c is reported and exit is 1.
TEST(MonteCarloProgram, EachDirectionIsCheckedAgainstItsOwnBound) {
  const TempDir d;
  const auto r = run_program(
      MONTE_CARLO_BINARY,
      with(kCheckArgs,
           {"--worst-case", bounds_file(d, "zc.json", {{"x_c", 1e6}, {"z_c", 1e-9}, {"phi", 2e6}}),
            "--out", folder(d, "zc")}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto by = checks_by_direction(d.path() / "zc");
  ASSERT_EQ(by.size(), 3u);
  EXPECT_EQ(by.at("x_c")["worst_case_local_max"], 1e6);
  EXPECT_EQ(by.at("phi")["worst_case_local_max"], 2e6);
  EXPECT_EQ(by.at("z_c")["worst_case_local_max"], 1e-9);
  EXPECT_EQ(by.at("x_c")["verdict"], "within worst_case's local maximum");
  EXPECT_EQ(by.at("phi")["verdict"], "within worst_case's local maximum");
  EXPECT_EQ(by.at("z_c")["verdict"], "exceeds worst_case's KKT-verified local maximum");
  // The ratio is the draw's sup over its own direction's bound.
  EXPECT_DOUBLE_EQ(by.at("z_c")["largest_ratio"].get<double>(),
                   by.at("z_c")["largest_sup_residual"].get<double>() / 1e-9);
  EXPECT_NE(r.err.find("direction z_c"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("direction x_c"), std::string::npos) << r.err;
}

// A worst_case.json whose settings give no state (or no constraint) is refused, not a pass.
TEST(MonteCarloProgram, AWorstCaseFileWithoutStatesIsRefusedBeforeAnyDraw) {
  const TempDir d;
  for (const double period : {0.0, -0.01}) {
    const auto r = run_program(
        MONTE_CARLO_BINARY,
        with(kCheckArgs, {"--worst-case", bounds_file(d, "p.json", {{"x_c", 1e9}}, period), "--out",
                          folder(d, "p")}));
    EXPECT_EQ(r.exit_code, 2) << period;
    EXPECT_NE(r.err.find("settings.sample_period_s"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(d.path() / "p" / "timing.json")) << "draws ran";
  }
}

// What the check after the run needs (the case-1 twin of the experiment) is looked for before
// the draws: a scenario folder without it costs no draw.
TEST(MonteCarloProgram, AMissingCaseOneTwinIsRefusedBeforeAnyDraw) {
  const TempDir d;
  const std::filesystem::path sc = d.path() / "sc";
  std::filesystem::create_directories(sc);
  std::filesystem::copy_file(
      std::filesystem::path(PUMA_SOURCE_DIR) / "scenarios" / "planar_dnl_case1.json",
      sc / "my_run.json");
  const auto r = run_program(
      MONTE_CARLO_BINARY, {"--scenarios", sc.string(), "--experiments", "my_run", "--end-time",
                           "0.05", "--samples", "1", "--percents", "50", "--quiet", "--worst-case",
                           bounds_file(d, "b.json", {{"x_c", 1e9}}), "--out", folder(d, "o")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("planar_dnl_case1.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--worst-case"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d.path() / "o" / "timing.json")) << "draws ran";
}

// Levels compared by value: 50 written twice in another form is refused, not run twice.
TEST(MonteCarloProgram, APercentGivenTwiceInAnyFormIsRefused) {
  for (const char* bad : {"50,050", "50, 50", "50,+50"}) {
    const auto r = run_program(
        MONTE_CARLO_BINARY, {"--experiments", "planar_dnl_case1", "--end-time", "0.05", "--samples",
                             "1", "--quiet", "--percents", bad, "--out", "/nonexistent/x"});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--percents: 50 given twice"), std::string::npos) << r.err;
  }
}

// A run longer than a scenario's step limit: exit 2 naming --end-time before any draw, never
// the run's internal error (exit 3).
TEST(MonteCarloProgram, AnEndTimeBeyondTheStepLimitIsRefused) {
  const TempDir d;
  const auto r = run_program(MONTE_CARLO_BINARY,
                             {"--experiments", "planar_dnl_case1", "--samples", "1", "--percents",
                              "50", "--quiet", "--end-time", "200", "--out", folder(d, "o")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--end-time"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("max_steps"), std::string::npos) << r.err;
}

// Experiment names are plain file names of the scenario folder: no path, no CSV/markup
// characters, whether given or found in the folder.
TEST(MonteCarloProgram, ExperimentNamesThatAreNotPlainFileNamesAreRefused) {
  for (const char* bad : {"../scenarios/planar_dnl_case1", "variants/planar_dnl_case1_clock_entry",
                          "a&b", ".hidden"}) {
    const auto r =
        run_program(MONTE_CARLO_BINARY, {"--experiments", bad, "--end-time", "0.05", "--samples",
                                         "1", "--quiet", "--out", "/nonexistent/x"});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--experiments: '"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a name is letters"), std::string::npos) << r.err;
  }
  const TempDir d;
  std::filesystem::copy_file(
      std::filesystem::path(PUMA_SOURCE_DIR) / "scenarios" / "planar_dnl_case1.json",
      d.path() / "a,b.json");
  const auto r =
      run_program(MONTE_CARLO_BINARY, {"--scenarios", d.path().string(), "--samples", "1",
                                       "--end-time", "0.05", "--out", folder(d, "o")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--scenarios: scenario file 'a,b.json'"), std::string::npos) << r.err;
}

namespace {

// The number of cells of a GFM table row: its '|' that are not escaped, less the outer two.
int cells(const std::string& row) {
  int bars = 0;
  for (std::size_t i = 0; i < row.size(); ++i)
    if (row[i] == '|' && (i == 0 || row[i - 1] != '\\')) ++bars;
  return bars - 1;
}

}  // namespace

// Every table of monte_carlo.md has as many header cells as delimiter cells (else GFM draws
// no table), and every row as many.
TEST(MonteCarloProgram, EveryMarkdownTableRowHasTheHeadersCellCount) {
  const TempDir d;
  const auto r = run_program(
      MONTE_CARLO_BINARY,
      with(kCheckArgs,
           {"--worst-case", bounds_file(d, "b.json", {{"x_c", 1e9}}), "--out", folder(d, "o")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream md(slurp(d.path() / "o" / "monte_carlo.md"));
  std::string line;
  int tables = 0, header = -1;
  while (std::getline(md, line)) {
    if (line.rfind("|", 0) != 0) {
      header = -1;
      continue;
    }
    if (header < 0) {
      header = cells(line);
      ++tables;
    } else {
      EXPECT_EQ(cells(line), header) << line;
    }
  }
  EXPECT_EQ(tables, 2);
}

// The output folder holds this study's files only: an earlier study's files go, a killed run
// leaves IN_PROGRESS (a completed one removes it), and merge never writes into a shard.
TEST(MonteCarloProgram, AnOutputFolderHoldsOneStudyAndMergeKeepsItsShards) {
  const TempDir d;
  const auto one = run_program(MONTE_CARLO_BINARY, with(kShort, {"--out", folder(d, "st")}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  write_text(d.path() / "st" / "histograms" / "old_x7.svg", "<svg/>");
  const auto shard =
      run_program(MONTE_CARLO_BINARY, with(kShort, {"--shard", "0/2", "--out", folder(d, "st")}));
  ASSERT_EQ(shard.exit_code, 0) << shard.err;
  for (const char* gone : {"monte_carlo.json", "monte_carlo.md", "histograms/old_x7.svg",
                           "histograms/planar_dnl_case1_x50.svg", "IN_PROGRESS"})
    EXPECT_FALSE(std::filesystem::exists(d.path() / "st" / gone)) << gone;
  EXPECT_TRUE(std::filesystem::exists(d.path() / "st" / "draws.csv"));
  ASSERT_NO_FATAL_FAILURE(run_shard(d, 0, 2));
  ASSERT_NO_FATAL_FAILURE(run_shard(d, 1, 2));
  const std::string before = slurp(d.path() / "shard0" / "draws.csv");
  const auto m = run_program(MONTE_CARLO_BINARY, {"merge", folder(d, "shard0"), folder(d, "shard1"),
                                                  "--out", folder(d, "shard0"), "--quiet"});
  EXPECT_EQ(m.exit_code, 2) << m.err;
  EXPECT_NE(m.err.find("--out"), std::string::npos) << m.err;
  EXPECT_EQ(slurp(d.path() / "shard0" / "draws.csv"), before);
}

// shard.json: unknown keys refused; draws.csv must be the file the shard wrote (its hash).
TEST(MonteCarloProgram, MergeRefusesAnEditedDrawsCsvAndUnknownShardKeys) {
  const TempDir d;
  ASSERT_NO_FATAL_FAILURE(run_shard(d, 0, 1));
  const auto merge = [&] {
    return run_program(MONTE_CARLO_BINARY,
                       {"merge", folder(d, "shard0"), "--out", folder(d, "m"), "--quiet"});
  };
  ASSERT_EQ(merge().exit_code, 0);
  const std::filesystem::path csv = d.path() / "shard0" / "draws.csv";
  const std::string original = slurp(csv);
  std::string edited = original;
  const std::size_t digit = edited.find_last_of("0123456789");  // the last metric's last digit
  edited[digit] = edited[digit] == '1' ? '2' : '1';
  write_text(csv, edited);
  const auto e = merge();
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.err.find("FNV-1a"), std::string::npos) << e.err;
  write_text(csv, original);
  const std::filesystem::path manifest = d.path() / "shard0" / "shard.json";
  auto j = nlohmann::ordered_json::parse(slurp(manifest));
  const auto original_manifest = j;
  j["extra"] = 1;
  write_text(manifest, j.dump(2));
  const auto u = merge();
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("unknown key 'extra'"), std::string::npos) << u.err;
  // A seed that is not an integer, a sample count beyond --samples' range.
  for (const auto& [key, value] :
       {std::pair{"seed", nlohmann::ordered_json(1.5)},
        std::pair{"samples", nlohmann::ordered_json(18446744073709551615ull)}}) {
    j = original_manifest;
    j[key] = value;
    write_text(manifest, j.dump(2));
    const auto b = merge();
    EXPECT_EQ(b.exit_code, 2) << key;
    EXPECT_NE(b.err.find(std::string("key '") + key + "'"), std::string::npos) << b.err;
  }
}
