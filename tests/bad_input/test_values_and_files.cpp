// Rows of README.md's "Bad input" table not pinned elsewhere: joint angles outside the joint
// limits (computed, not refused: the limits are the robot's, the kinematics are periodic),
// and non-finite numbers in a scenario file given to `puma sim` (refused naming the file).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "programs_under_test.hpp"

namespace puma_bad_input_test {
namespace {

std::vector<double> numbers(const nlohmann::json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.get<double>());
  return v;
}

std::string vector_text(const std::vector<double>& q) {
  std::string s;
  char buf[40];
  for (double x : q) {
    std::snprintf(buf, sizeof buf, "%s%.17g", s.empty() ? "" : " ", x);
    s += buf;
  }
  return s;
}

TEST(BadInput, JointAnglesOutsideTheJointLimitsAreComputedNotRejected) {
  // q1 = 0.3 + 6 pi (1100 deg, far beyond the +-160 deg limit) is the same arm pose as
  // q1 = 0.3: fk exits 0 and gives the same pose to rounding (periodicity, not the code's
  // own numbers, is the oracle). `puma ik --limits` is where the limits apply.
  const std::vector<double> inside = {0.3, -0.7, 1.1, 0.2, 0.5, -0.4};
  std::vector<double> outside = inside;
  outside[0] += 6 * std::numbers::pi;
  outside[3] -= 4 * std::numbers::pi;  // joint 4 too (limits about +-266 deg)
  const Outcome a = run_program(puma_path(), {"fk", "--q", vector_text(inside), "--json"});
  const Outcome b = run_program(puma_path(), {"fk", "--q", vector_text(outside), "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  const std::vector<double> Ta = numbers(ja.at("T")), Tb = numbers(jb.at("T"));
  ASSERT_EQ(Ta.size(), 16u);
  ASSERT_EQ(Tb.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(Ta[i], Tb[i], 1e-12) << "T entry " << i;
  EXPECT_GT(std::abs(Ta[3]) + std::abs(Ta[7]), 0.1);  // px, py: not a degenerate pose
}

TEST(BadInput, NonFiniteNumbersInAScenarioFileAreBadInputNamingTheFile) {
  std::ifstream f(std::string(PUMA_SCENARIO_DIR) + "/planar_dnl_case1.json");
  const nlohmann::json scenario = nlohmann::json::parse(f);
  const TempDir dir;
  // JSON has no NaN literal: 1e999 (overflow) and a NaN literal are invalid JSON; "nan" as a
  // string is a wrong type. Each is refused before anything runs, naming file (and key).
  std::string text = scenario.dump(2);
  const std::string key = "\"radius_m\": ";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find_first_of(",\n", at + key.size());
  struct Case {
    std::string file, value, named;
  };
  for (const Case& c : {Case{"overflow.json", "1e999", "overflow.json"},
                        Case{"nan_literal.json", "NaN", "nan_literal.json"},
                        Case{"nan_string.json", "\"nan\"", "task.radius_m"}}) {
    std::string bad = text;
    bad.replace(at + key.size(), end - at - key.size(), c.value);
    const std::string path = (dir.path() / c.file).string();
    write_text(path, bad);
    const Outcome r =
        run_program(puma_path(), {"sim", path, "--out", (dir.path() / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << c.file << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find("invalid scenario"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "trace.csv")) << c.file;
  }
}

// A scenario asking for unbounded work (a 1e-300 s step: once a run that never ended) or
// memory (1e-5 s logging over 10 s) is refused by `puma sim` at load time, in well under a second,
// naming the file and the limit, with nothing written.
TEST(BadInput, AScenarioBeyondTheStepOrTraceLimitIsRefusedBeforeItRuns) {
  std::ifstream f(std::string(PUMA_SCENARIO_DIR) + "/planar_dnl_case1.json");
  const nlohmann::json scenario = nlohmann::json::parse(f);
  const TempDir dir;
  struct Case {
    const char* key;
    double value;
    const char* limit;
  };
  for (const Case& c :
       {Case{"step_s", 1e-300, "max_steps"},
        Case{"controller_sample_period_s", 1e-300, "max_steps"},
        Case{"end_time_s", 1e5, "max_steps"}, Case{"log_interval_s", 1e-5, "max_trace_samples"}}) {
    nlohmann::json bad = scenario;
    bad["simulation"][c.key] = c.value;
    const std::string path = (dir.path() / (std::string(c.key) + ".json")).string();
    write_text(path, bad.dump(2));
    const std::filesystem::path out = dir.path() / (std::string("out_") + c.key);
    const Outcome r = run_program(puma_path(), {"sim", path, "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << c.key << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("more than ") + c.limit), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "trace.csv")) << c.key;
  }
}

}  // namespace
}  // namespace puma_bad_input_test
