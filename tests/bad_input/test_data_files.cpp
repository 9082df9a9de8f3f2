// README.md "Bad input", the data-file rows, for every program that reads one: a path that is
// not a regular file (a directory, /dev/zero, a FIFO) or a file larger than 16 MiB is refused
// naming it; a key given twice, an unknown key in the model file and the bytes after a NUL
// are bad input naming the file and the key; the errors about a scenario name its file.
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "programs_under_test.hpp"

namespace puma_bad_input_test {
namespace {

namespace fs = std::filesystem;

struct Invocation {
  std::string program, path;
  std::vector<std::string> args;
};

// Every invocation that reads the model file `model`: puma's commands and each analysis
// program whose --help offers --model (all of them load it before anything else).
std::vector<Invocation> model_invocations(const std::string& model) {
  static const std::vector<std::pair<std::string, std::string>> with_model = [] {
    std::vector<std::pair<std::string, std::string>> v;
    for (const auto& [program, path] : kPrograms)
      if (program != "puma" &&
          run_program(path, {"--help"}).out.find("--model") != std::string::npos)
        v.emplace_back(program, path);
    return v;
  }();
  std::vector<Invocation> out = {
      {"puma", puma_path(), {"fk", "--q", "0,0,0,0,0,0", "--model", model}},
      {"puma", puma_path(), {"check-dh", "--model", model}},
      {"puma", puma_path(), {"check-dh", "--reference", model}}};
  for (const auto& [program, path] : with_model) out.push_back({program, path, {"--model", model}});
  return out;
}

// Success when `c` exits 2 with every one of `named` in its stderr and nothing on stdout.
::testing::AssertionResult refused(const Invocation& c, const std::vector<std::string>& named) {
  const Outcome r = run_program(c.path, c.args);
  std::string line = c.program;
  for (const std::string& a : c.args) line += " " + a;
  if (r.exit_code != 2)
    return ::testing::AssertionFailure() << line << ": exit " << r.exit_code
                                         << ", not 2\nstdout: " << r.out << "\nstderr: " << r.err;
  for (const std::string& n : named)
    if (r.err.find(n) == std::string::npos)
      return ::testing::AssertionFailure() << line << ": stderr lacks '" << n << "'\n" << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << line << ": stdout: " << r.out;
  return ::testing::AssertionSuccess();
}

// golden_traces with `args`, at its built path.
Invocation golden_traces(std::vector<std::string> args) {
  return {"golden_traces", path_of("golden_traces"), std::move(args)};
}

nlohmann::json scenario_json(const std::string& name) {
  return nlohmann::json::parse(slurp(fs::path(PUMA_SCENARIO_DIR) / (name + ".json")));
}

// Paths named like data files that are not regular files: a folder and a FIFO.
struct NotRegularFiles {
  std::string folder, fifo;
};

::testing::AssertionResult make_not_regular_files(const TempDir& dir, NotRegularFiles* made) {
  made->folder = (dir.path() / "folder.json").string();
  made->fifo = (dir.path() / "fifo.json").string();
  if (!fs::create_directories(made->folder))
    return ::testing::AssertionFailure() << "cannot make the folder " << made->folder;
  if (::mkfifo(made->fifo.c_str(), 0600) != 0)
    return ::testing::AssertionFailure() << "cannot make the FIFO " << made->fifo;
  return ::testing::AssertionSuccess();
}

TEST(BadInput, EveryProgramRefusesAModelPathThatIsNotARegularFileNamingIt) {
  const TempDir dir;
  NotRegularFiles not_regular;
  ASSERT_TRUE(make_not_regular_files(dir, &not_regular));
  const auto& [folder, fifo] = not_regular;
  const std::vector<Invocation> cases = model_invocations(folder);
  ASSERT_GE(cases.size(), 5u) << "puma and the analysis programs with --model";
  for (const auto& [path, kind] : {std::pair<std::string, std::string>{folder, "a directory"},
                                   {"/dev/zero", "a character device"},
                                   {fifo, "a FIFO (named pipe)"}})
    for (const Invocation& c : model_invocations(path))
      EXPECT_TRUE(refused(c, {path + ": is " + kind + ", not a regular file"}));
}

TEST(BadInput, EveryProgramRefusesAModelFileLargerThan16MiB) {
  const TempDir dir;
  const fs::path big = dir.path() / "big.json";
  write_text(big, "{");
  fs::resize_file(big, (std::uintmax_t{16} << 20) + 1);  // sparse: nothing written
  for (const Invocation& c : model_invocations(big.string()))
    EXPECT_TRUE(refused(c, {big.string() + ": is 16777217 bytes, larger than the 16 MiB limit"}));
}

TEST(BadInput, AKeyGivenTwiceOrUnknownInTheModelFileIsRefusedNamingFileAndKey) {
  const TempDir dir;
  std::string text = slurp(fs::path(PUMA_SOURCE_DIR) / "lib/puma560/model/puma560_akb.json");
  const auto at = text.find("\"a_prev_m\": 0.4318");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"a_prev_m\": 0.5, ");
  const std::string twice = (dir.path() / "twice.json").string();
  write_text(twice, text);
  for (const Invocation& c : model_invocations(twice))
    EXPECT_TRUE(refused(c, {twice + ": key 'joints[2].dh.a_prev_m': duplicate key"}));
  nlohmann::json m = nlohmann::json::parse(
      slurp(fs::path(PUMA_SOURCE_DIR) / "lib/puma560/model/puma560_akb.json"));
  m["joints"][1]["dh"]["theta_offset_deg"] = 90;
  const std::string offset = (dir.path() / "offset.json").string();
  write_text(offset, m.dump(2));
  for (const Invocation& c : model_invocations(offset)) {
    if (c.args[0] == "check-dh" && c.args[1] == "--model") continue;  // a failed check, exit 1
    EXPECT_TRUE(refused(c, {offset + ": key 'joints[1].dh.theta_offset_deg': unknown key"}));
  }
}

TEST(BadInput, AScenarioFileThatIsNotARegularFileOrHasAKeyTwiceIsRefusedNamingIt) {
  const TempDir dir;
  NotRegularFiles not_regular;
  ASSERT_TRUE(make_not_regular_files(dir, &not_regular));
  const auto& [folder, fifo] = not_regular;
  for (const std::string& path : {folder, fifo, std::string("/dev/zero")})
    EXPECT_TRUE(refused({"puma", puma_path(), {"sim", path, "--check"}},
                        {path + ": is ", ", not a regular file"}));
  std::string text = scenario_json("planar_dnl_case1").dump(2);
  text.insert(text.find("\"end_time_s\""), "\"end_time_s\": 1,\n");
  const std::string twice = (dir.path() / "twice.json").string();
  write_text(twice, text);
  EXPECT_TRUE(refused({"puma", puma_path(), {"sim", twice, "--check"}},
                      {twice + ": key 'simulation.end_time_s': duplicate key"}));
  // Bytes after a NUL were ignored: this file ran.
  const std::string nul = (dir.path() / "nul.json").string();
  write_text(nul, scenario_json("planar_dnl_case1").dump(2) + std::string(1, '\0') + "}");
  EXPECT_TRUE(refused({"puma", puma_path(), {"sim", nul, "--check"}},
                      {nul + ": not valid JSON: a NUL byte at byte"}));
}

TEST(BadInput, ErrorsAboutAScenarioNameItsFileNotItsName) {
  const TempDir dir;
  nlohmann::json j = scenario_json("planar_dnl_case1");  // "name": "planar_dnl_case1"
  j["task"]["centre_x_m"] = 3.0;
  const std::string far = (dir.path() / "far.json").string();
  write_text(far, j.dump(2));
  EXPECT_TRUE(refused({"puma", puma_path(), {"sim", far, "--check"}},
                      {far + ": the task is not reachable"}));
  j = scenario_json("planar_dnl_case1");
  j["model"] = "no_such_model.json";
  const std::string model = (dir.path() / "model.json").string();
  write_text(model, j.dump(2));
  EXPECT_TRUE(refused({"puma", puma_path(), {"sim", model, "--check"}},
                      {model + ": key 'model': " + (dir.path() / "no_such_model.json").string() +
                       ": cannot open"}));
}

TEST(BadInput, AGoldenManifestThatIsNotARegularFileOrHasAKeyTwiceIsRefused) {
  ASSERT_FALSE(path_of("golden_traces").empty());
  const TempDir dir;
  const fs::path manifest = dir.path() / "manifest.json";
  fs::create_directories(manifest);
  EXPECT_TRUE(refused(golden_traces({"compare", "--golden", dir.path().string()}),
                      {manifest.string() + ": is a directory, not a regular file"}));
  fs::remove(manifest);
  std::string text = slurp(fs::path(PUMA_SOURCE_DIR) / "tests/golden/traces/manifest.json");
  text.insert(text.find("\"safety\""), "\"safety\": 1,\n");
  write_text(manifest, text);
  EXPECT_TRUE(refused(golden_traces({"compare", "--golden", dir.path().string()}),
                      {manifest.string() + ": key 'rule.safety': duplicate key"}));
}

// The adversarial pass on golden_traces: a bad scenario file was an internal error (exit 3),
// a scenario file named like a built-in set made record run that set twice into one CSV, a
// line break in --reason forged a '# status:' header line, and a manifest whose signals did
// not fit the golden CSV was an internal error (missing) or passed unread (unknown).
TEST(BadInput, GoldenTracesRefusesBadScenariosNamesHeaderTextsAndManifestsNamingThem) {
  ASSERT_FALSE(path_of("golden_traces").empty());
  const TempDir dir;
  const fs::path sc = dir.path() / "sc";
  fs::create_directories(sc);
  write_text(sc / "bad.json", R"({"format": "puma560-scenario/1", "format": "x"})");
  // (compare refuses it earlier, for want of a golden bad.csv)
  for (const char* mode : {"record"})
    EXPECT_TRUE(refused(golden_traces({mode, "--only", "bad", "--scenarios", sc.string(), "--out",
                                       (dir.path() / "out").string(), "--quiet"}),
                        {"bad: " + (sc / "bad.json").string() + ": key 'format': duplicate key"}));
  fs::remove(sc / "bad.json");
  nlohmann::json s = scenario_json("planar_dnl_case1");
  write_text(sc / "IK_Reference.json", s.dump(2));
  EXPECT_TRUE(refused(
      golden_traces({"record", "--scenarios", sc.string(), "--out", (dir.path() / "out").string()}),
      {(sc / "IK_Reference.json").string() +
       ": its set name is that of the built-in set 'ik_reference'"}));
  EXPECT_TRUE(refused(
      golden_traces({"assemble", "--reason", "x\n# status: diverged", "--date", "2026-01-01"}),
      {"--reason: a control character in 'x\\x0a# status: diverged'"}));

  const fs::path gd = dir.path() / "gd";
  fs::copy(fs::path(PUMA_SOURCE_DIR) / "tests/golden/traces", gd);
  nlohmann::ordered_json m = nlohmann::ordered_json::parse(slurp(gd / "manifest.json"));
  nlohmann::ordered_json& signals = m["sets"]["ik_reference"]["signals"];
  const nlohmann::ordered_json q1 = signals["q1_rad"];
  signals.erase("q1_rad");
  write_text(gd / "manifest.json", m.dump(2));
  const std::vector<std::string> compare = {"compare", "--golden",     gd.string(),
                                            "--only",  "ik_reference", "--quiet"};
  EXPECT_TRUE(refused(
      golden_traces(compare),
      {(gd / "manifest.json").string() + ": key 'sets.ik_reference.signals.q1_rad': missing"}));
  signals["q1_rad"] = q1;
  signals["nosuch"] = q1;
  write_text(gd / "manifest.json", m.dump(2));
  EXPECT_TRUE(
      refused(golden_traces(compare), {"key 'sets.ik_reference.signals.nosuch': unknown signal"}));
}

}  // namespace
}  // namespace puma_bad_input_test
