// puma check-dh as a CI guard sees it: exit 0 on the shipped file, exit 1 with a readable
// diff naming the changed entry on a mutated copy, exit 2 on unreadable or non-JSON input;
// --reference, --json and --out.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

std::string mutated_copy(const TempDir& dir, const std::string& name,
                         const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = model_file_json();
  edit(j);
  return dir.write(name, j.dump(2));
}

TEST(CheckDhCli, ShippedDataFilePasses) {
  const Outcome r = run_puma({"check-dh", "--model", PUMA_MODEL_FILE});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "check-dh: PASS"));
  const Outcome e = run_puma({"check-dh"});
  EXPECT_EQ(e.exit_code, 0) << e.out << e.err;
}

TEST(CheckDhCli, OneDigitChangeInTheTableFailsWithADiffLine) {
  const TempDir dir;
  const std::string file = mutated_copy(
      dir, "a2.json", [](nlohmann::json& j) { j["joints"][2]["dh"]["a_prev_m"] = 0.4319; });
  const Outcome r = run_puma({"check-dh", "--model", file});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "joints[2].dh.a_prev_m (elbow): reference 0.4318, file 0.4319"));
  // The consequence is shown too: the wrist centre at qz moves by the same 0.1 mm.
  EXPECT_TRUE(contains(r.out, "qz l6=0 DH product p_0E.x (m): reference 0.4115, file 0.4116"));
  EXPECT_NE(r.out.find("check-dh: FAIL"), std::string::npos);
}

TEST(CheckDhCli, OneDigitChangeInAnInertialParameterFails) {
  const TempDir dir;
  const std::string file = mutated_copy(
      dir, "m3.json", [](nlohmann::json& j) { j["joints"][2]["link"]["mass_kg"] = 4.9; });
  const Outcome r = run_puma({"check-dh", "--model", file, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json out = r.json();
  EXPECT_FALSE(out.at("pass").get<bool>());
  const nlohmann::json& values = out.at("groups").at(1);
  EXPECT_EQ(values.at("name"), "values");
  ASSERT_EQ(values.at("differences").size(), 1u);
  EXPECT_EQ(values.at("differences")[0].at("key"), "joints[2].link.mass_kg (elbow)");
  EXPECT_EQ(values.at("differences")[0].at("actual").get<double>(), 4.9);
}

TEST(CheckDhCli, StructurallyInvalidFileIsAFailedCheckWithTheLoaderMessage) {
  const TempDir dir;
  const std::string file = mutated_copy(
      dir, "alpha.json", [](nlohmann::json& j) { j["joints"][1]["dh"]["alpha_prev_deg"] = -91; });
  const Outcome r = run_puma({"check-dh", "--model", file});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "alpha_prev must be -90"));
  EXPECT_TRUE(contains(r.out, "joints[1].dh.alpha_prev_deg (shoulder): reference -90, file -91"));
  EXPECT_TRUE(contains(r.out, "not run: the file is invalid"));
}

TEST(CheckDhCli, UnreadableOrNonJsonFileIsBadInput) {
  const TempDir dir;
  const Outcome missing = run_puma({"check-dh", "--model", (dir.path() / "none.json").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.err, "none.json: cannot open"));
  const Outcome broken = run_puma({"check-dh", "--model", dir.write("b.json", "{ \"format\": ")});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_TRUE(contains(broken.err, "b.json: not valid JSON"));
  const Outcome unknown = run_puma({"check-dh", "--frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
}

// Found by the check_dh fuzzer: a number beyond double range, and a deeply nested document,
// are bad input (exit 2, naming the file), not an internal error or a stack overflow.
TEST(CheckDhCli, NumberBeyondDoubleRangeAndDeepNestingAreBadInput) {
  const TempDir dir;
  const Outcome big =
      run_puma({"check-dh", "--model", dir.write("big.json", "{\"gravity_m_s2\": 1e400}")});
  EXPECT_EQ(big.exit_code, 2) << big.out << big.err;
  EXPECT_TRUE(contains(big.err, "big.json"));
  const Outcome deep =
      run_puma({"check-dh", "--model",
                dir.write("deep.json", std::string(100000, '[') + std::string(100000, ']'))});
  EXPECT_EQ(deep.exit_code, 2) << deep.err;
}

// Issue 18: with a_prev_m given twice the last one was checked, so the file passed in one
// order; "theta_offset_deg": 90 or "payload_kg": 25 passed and changed nothing; a directory
// was "not a JSON document" and /dev/zero std::bad_alloc (exit 3).
TEST(CheckDhCli, AKeyGivenTwiceIsBadInputInEitherOrder) {
  const TempDir dir;
  const std::string text = model_file_json().dump(2);
  const auto at = text.find("\"a_prev_m\": 0.4318");
  ASSERT_NE(at, std::string::npos);
  for (const char* first : {"\"a_prev_m\": 0.5,\n", "\"a_prev_m\": 0.4318,\n"}) {
    std::string twice = text;
    twice.insert(at, first);
    const std::string file = dir.write("twice.json", twice);
    for (const char* option : {"--model", "--reference"}) {
      const Outcome r = run_puma({"check-dh", option, file});
      EXPECT_EQ(r.exit_code, 2) << option << " " << first << r.out << r.err;
      EXPECT_TRUE(contains(r.err, "twice.json: key 'joints[2].dh.a_prev_m': duplicate key"));
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

TEST(CheckDhCli, AnUnknownKeyIsAFailedCheckWithTheLoaderMessage) {
  const TempDir dir;
  const std::string offset = mutated_copy(
      dir, "offset.json", [](nlohmann::json& j) { j["joints"][1]["dh"]["theta_offset_deg"] = 90; });
  Outcome r = run_puma({"check-dh", "--model", offset});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "key 'joints[1].dh.theta_offset_deg': unknown key"));
  const std::string payload =
      mutated_copy(dir, "payload.json", [](nlohmann::json& j) { j["payload_kg"] = 25; });
  r = run_puma({"check-dh", "--model", payload});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "key 'payload_kg': unknown key"));
  // As a reference it is an invalid data file: bad input.
  r = run_puma({"check-dh", "--reference", payload});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "payload.json: key 'payload_kg': unknown key"));
}

TEST(CheckDhCli, APathThatIsNotARegularFileIsBadInputNamingIt) {
  const TempDir dir;
  for (const std::string& path : {dir.path().string(), std::string("/dev/zero")}) {
    for (const char* option : {"--model", "--reference"}) {
      const Outcome r = run_puma({"check-dh", option, path});
      EXPECT_EQ(r.exit_code, 2) << option << " " << path << r.out << r.err;
      EXPECT_TRUE(contains(r.err, path + ": is a"));
      EXPECT_TRUE(contains(r.err, "not a regular file"));
    }
  }
}

TEST(CheckDhCli, ACalibratedFileCanBeItsOwnReference) {
  const TempDir dir;
  const std::string file = mutated_copy(dir, "calibrated.json", [](nlohmann::json& j) {
    j["joints"][3]["dh"]["d_m"] = 0.4333;
    j["joints"][4]["link"]["mass_kg"] = 0.35;
  });
  EXPECT_EQ(run_puma({"check-dh", "--model", file, "--reference", file}).exit_code, 0);
  // ... and the shipped file against it shows both entries.
  const Outcome r = run_puma({"check-dh", "--reference", file});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.out, "joints[3].dh.d_m (wrist_roll): reference 0.4333, file 0.4331"));
  EXPECT_TRUE(contains(r.out, "joints[4].link.mass_kg (wrist_bend)"));
}

TEST(CheckDhCli, OutWritesJsonAndMarkdown) {
  const TempDir dir;
  const std::filesystem::path out = dir.path() / "guard";
  const Outcome r = run_puma({"check-dh", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream js(out / "check_dh.json");
  ASSERT_TRUE(js.good());
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j.at("format"), "puma560-check-dh/1");
  EXPECT_EQ(j.at("groups").size(), 4u);
  EXPECT_TRUE(std::filesystem::exists(out / "check_dh.md"));
}

}  // namespace
}  // namespace puma_cli_test
