// --model with a malformed or invalid data file: exit 2, and stderr names the file and the
// offending key. Every command that takes --model is checked.
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>

#include <gtest/gtest.h>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

// One invocation per command that accepts --model.
std::vector<std::vector<std::string>> invocations(const std::string& model) {
  return {{"fk", "--q", "0,0,0,0,0,0", "--model", model, "--json"},
          {"ik", "--pose", "1 0 0 0.5 0 1 0 0.2 0 0 1 0.3", "--model", model, "--json"},
          {"jac", "--q", "0,0,0,0,0,0", "--model", model, "--json"},
          {"dyn", "--q", "0,0,0,0,0,0", "--qd", "0,0,0,0,0,0", "--qdd", "0,0,0,0,0,0", "--model",
           model, "--json"},
          {"verify", "--samples", "5", "--model", model, "--json"}};
}

void expect_model_error(const std::string& model, const std::vector<std::string>& needles) {
  for (const auto& args : invocations(model)) {
    const Outcome r = run_puma(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << args[0] << ": " << r.out;
    EXPECT_NE(r.err.find(model), std::string::npos) << args[0] << " stderr: " << r.err;
    for (const std::string& n : needles)
      EXPECT_NE(r.err.find(n), std::string::npos)
          << args[0] << " stderr lacks '" << n << "': " << r.err;
  }
}

TEST(ModelFile, InvalidJsonIsBadInputNamingTheFile) {
  const TempDir dir;
  EXPECT_NO_FATAL_FAILURE(expect_model_error(
      dir.write("broken.json", "{ \"format\": \"puma560-model/1\", "), {"not valid JSON"}));
}

TEST(ModelFile, NanLiteralIsInvalidJson) {
  const TempDir dir;
  std::string text = model_file_json().dump();
  const std::string key = "\"gravity_m_s2\":9.81";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"gravity_m_s2\":NaN");
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("nan.json", text), {"not valid JSON"}));
}

TEST(ModelFile, NumberOverflowIsBadInput) {
  const TempDir dir;
  std::string text = model_file_json().dump();
  const std::string key = "\"gravity_m_s2\":9.81";
  text.replace(text.find(key), key.size(), "\"gravity_m_s2\":1e999");
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("overflow.json", text), {"1e999"}));
}

TEST(ModelFile, MissingKeyIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][2]["dh"].erase("d_m");
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(dir.write("missing.json", m.dump(2)), {"joints[2].dh.d_m", "missing"}));
}

TEST(ModelFile, OutOfRangeValueIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][1]["link"]["mass_kg"] = 1e6;
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(dir.write("heavy.json", m.dump(2)), {"joints[1].link.mass_kg"}));
}

TEST(ModelFile, NegativeMassIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][2]["link"]["mass_kg"] = -4.8;
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(dir.write("negative_mass.json", m.dump(2)), {"joints[2].link.mass_kg"}));
}

TEST(ModelFile, InertiaThatIsNotPositiveSemiDefiniteIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][1]["link"]["inertia_com_kg_m2"]["xy"] = 1.0;  // |Ixy| > sqrt(Ixx Iyy)
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("inertia.json", m.dump(2)),
                                             {"joints[1].link.inertia_com_kg_m2"}));
}

TEST(ModelFile, NanStringForANumberIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][3]["dh"]["a_prev_m"] = "nan";
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("nanstring.json", m.dump(2)),
                                             {"joints[3].dh.a_prev_m", "expected a number"}));
}

TEST(ModelFile, InvertedJointLimitsAreNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][4]["limits_deg"] = {100, -100};
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(dir.write("limits.json", m.dump(2)), {"joints[4].limits_deg"}));
}

TEST(ModelFile, TableWithoutThePumaStructureIsNamed) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][3]["dh"]["alpha_prev_deg"] = 0;  // valid number, but not the PUMA 560 twist
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("twist.json", m.dump(2)), {"joints[3].dh"}));
}

TEST(ModelFile, MissingFileIsNamed) {
  const TempDir dir;
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error((dir.path() / "does_not_exist.json").string(), {"cannot open"}));
}

// Issue 18: a key given twice was read as its last value; a key the loader does not read was
// ignored; a directory read as "not valid JSON", /dev/zero as std::bad_alloc (exit 3), and a
// FIFO blocked.
TEST(ModelFile, AKeyGivenTwiceIsBadInputNamingIt) {
  const TempDir dir;
  std::string text = model_file_json().dump(2);
  const auto at = text.find("\"a_prev_m\": 0.4318");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"a_prev_m\": 0.5,\n");
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("twice.json", text),
                                             {"key 'joints[2].dh.a_prev_m': duplicate key"}));
}

TEST(ModelFile, AnUnknownKeyIsBadInputNamingIt) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][1]["dh"]["theta_offset_deg"] = 90;
  EXPECT_NO_FATAL_FAILURE(expect_model_error(dir.write("offset.json", m.dump(2)),
                                             {"key 'joints[1].dh.theta_offset_deg': unknown key"}));
  m = model_file_json();
  m["payload_kg"] = 25;
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(dir.write("payload.json", m.dump(2)), {"key 'payload_kg': unknown key"}));
}

TEST(ModelFile, APathThatIsNotARegularFileIsBadInputNamingIt) {
  const TempDir dir;
  const std::filesystem::path folder = dir.path() / "folder.json";
  std::filesystem::create_directories(folder);
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error(folder.string(), {"is a directory, not a regular file"}));
  EXPECT_NO_FATAL_FAILURE(
      expect_model_error("/dev/zero", {"is a character device, not a regular file"}));
  const std::string fifo = (dir.path() / "fifo.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NO_FATAL_FAILURE(expect_model_error(fifo, {"is a FIFO (named pipe), not a regular file"}));
}

TEST(ModelFile, AFileLargerThan16MiBIsBadInput) {
  const TempDir dir;
  const std::string big = dir.write("big.json", "{");
  std::filesystem::resize_file(big, (std::uintmax_t{16} << 20) + 1);  // sparse
  EXPECT_NO_FATAL_FAILURE(expect_model_error(big, {"larger than the 16 MiB limit"}));
}

}  // namespace
}  // namespace puma_cli_test
