// `puma ik`: all solutions, statuses, limits, seeds, and rejection of invalid poses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <set>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

constexpr double kPi = std::numbers::pi;

Outcome ik(const std::vector<std::string>& args) { return run_puma_command("ik", args); }

// The top 3x4 of T from `puma fk`, row-major, as one argument.
std::string pose_of(const std::vector<double>& q, const std::string& tool = "0") {
  const Outcome r = run_puma({"fk", "--q", join17(q), "--tool", tool, "--json"});
  if (r.exit_code != 0) throw std::runtime_error("fk failed: " + r.err);
  std::vector<double> T = numbers(r.json()["T"]);
  T.resize(12);
  return join17(T, " ");
}

TEST(IkCommand, RoundTripOfRandomConfigurationsGivesEightSolutionsIncludingTheOriginal) {
  const std::regex config(R"((left|right)/(up|down)/(no_flip|flip))");
  for (const std::vector<double>& q : random_configurations(5, 2024)) {
    const Outcome r = ik({"--pose", pose_of(q), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = r.json();
    EXPECT_EQ(j["status"], "regular");
    EXPECT_TRUE(j["singularities"].empty());
    EXPECT_EQ(j["rejected_by_limits"], 0);
    ASSERT_EQ(j["solutions"].size(), 8u) << r.out;
    int matches = 0;
    std::set<std::string> configs;
    for (const auto& s : j["solutions"]) {
      ASSERT_EQ(s["q"].size(), 6u);
      if (angle_distance(numbers(s["q"]), q) < 1e-9) ++matches;
      EXPECT_LT(s["residual"].get<double>(), 1e-9);
      EXPECT_LE(s["position_error"].get<double>(), s["residual"].get<double>());
      EXPECT_LE(s["rotation_error"].get<double>(), s["residual"].get<double>());
      EXPECT_TRUE(std::regex_match(s["config"].get<std::string>(), config)) << s["config"];
      EXPECT_TRUE(s["flags"].is_array());
      configs.insert(s["config"]);
    }
    EXPECT_EQ(matches, 1) << join17(q);
    EXPECT_EQ(configs.size(), 8u);  // every branch once
  }
}

TEST(IkCommand, EverySolutionReproducesThePoseThroughFk) {
  const std::vector<double> q = random_configurations(1, 77)[0];
  const std::string pose = pose_of(q, "0.1");
  const Outcome r = ik({"--pose", pose, "--tool", "0.1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.json()["solutions"].size(), 8u);
  std::vector<double> P;
  {
    std::istringstream in(pose);
    double x = 0;
    while (in >> x) P.push_back(x);
  }
  // A named copy: a range-for over a member of the temporary r.json() reads freed memory
  // (the temporary dies before the loop body runs; C++23 extends it, C++20 does not).
  const nlohmann::json answer = r.json();
  for (const auto& s : answer["solutions"]) {
    const std::string back = pose_of(numbers(s["q"]), "0.1");
    std::istringstream in(back);
    double x = 0;
    for (int i = 0; in >> x; ++i) EXPECT_NEAR(x, P[i], 1e-9) << s["config"];
  }
}

TEST(IkCommand, PoseOutOfReachReportsUnreachableElbowAndExitsZero) {
  const Outcome r = ik({"--pose", "1 0 0 2.0  0 1 0 0  0 0 1 0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.json()["status"], "unreachable_elbow");
  EXPECT_TRUE(r.json()["solutions"].empty());
}

TEST(IkCommand, WristCentreInsideTheShoulderCylinderReportsUnreachableShoulder) {
  // The wrist centre on z0 is closer to the axis than |d2 + d3| = 0.1501 m.
  const Outcome r = ik({"--pose", "1,0,0,0, 0,1,0,0, 0,0,1,0.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.json()["status"], "unreachable_shoulder");
  EXPECT_TRUE(r.json()["solutions"].empty());
}

TEST(IkCommand, WristSingularPoseReportsStatusSingular) {
  const Outcome r = ik({"--pose", pose_of({0, 0, 0, 0, 0, 0}), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.json();
  EXPECT_EQ(j["status"], "singular");
  EXPECT_NE(std::find(j["singularities"].begin(), j["singularities"].end(), "wrist"),
            j["singularities"].end())
      << r.out;
  // At qz only the branch through qz itself has s5 = 0: it is one representative of a
  // continuum; the other three arm branches keep both wrist solutions.
  ASSERT_EQ(j["solutions"].size(), 7u) << r.out;
  int singular = 0;
  for (const auto& s : j["solutions"]) {
    const auto has = [&](const char* f) {
      return std::find(s["flags"].begin(), s["flags"].end(), f) != s["flags"].end();
    };
    if (has("wrist_singular")) {
      ++singular;
      EXPECT_TRUE(has("one_parameter_family"));
      EXPECT_LT(angle_distance(numbers(s["q"]), {0, 0, 0, 0, 0, 0}), 1e-12);
    }
    EXPECT_LT(s["residual"].get<double>(), 1e-9);
  }
  EXPECT_EQ(singular, 1);
}

TEST(IkCommand, NonOrthonormalRotationIsRejectedWithExitTwo) {
  const Outcome r = ik({"--pose", "1.01 0 0 0.5  0 1 0 0.2  0 0 1 0.3", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "orthonormal"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(IkCommand, ReflectionIsRejectedWithExitTwo) {
  const Outcome r = ik({"--pose", "-1 0 0 0.5  0 1 0 0.2  0 0 1 0.3", "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "determinant"));
}

TEST(IkCommand, NanOrWrongCountInThePoseIsRejectedWithExitTwo) {
  for (const std::string& pose :
       {std::string("1 0 0 nan  0 1 0 0.2  0 0 1 0.3"), std::string("1 0 0 0.5  0 1 0 0.2  0 0 1"),
        std::string("1 0 0 0.5  0 1 0 0.2  0 0 1 0.3  0 0 0 1")}) {
    const Outcome r = ik({"--pose", pose, "--json"});
    EXPECT_EQ(r.exit_code, 2) << pose;
    EXPECT_TRUE(contains(r.err, "--pose"));
  }
}

TEST(IkCommand, LimitsKeepOnlySolutionsInsideTheModelLimitsAndCountTheRest) {
  const nlohmann::json model = model_file_json();
  const std::vector<double> q = random_configurations(1, 5)[0];
  const Outcome r = ik({"--pose", pose_of(q), "--limits", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.json();
  const int kept = static_cast<int>(j["solutions"].size());
  EXPECT_EQ(kept + j["rejected_by_limits"].get<int>(), 8) << r.out;
  bool original = false;
  for (const auto& s : j["solutions"]) {
    const std::vector<double> qs = numbers(s["q"]);
    for (int i = 0; i < 6; ++i) {
      EXPECT_GE(qs[i] * 180 / kPi, model["joints"][i]["limits_deg"][0].get<double>() - 1e-9);
      EXPECT_LE(qs[i] * 180 / kPi, model["joints"][i]["limits_deg"][1].get<double>() + 1e-9);
    }
    EXPECT_NE(std::find(s["flags"].begin(), s["flags"].end(), "within_limits"), s["flags"].end());
    original = original || angle_distance(qs, q) < 1e-9;
  }
  EXPECT_TRUE(original) << "q was drawn inside the limits";
}

TEST(IkCommand, SeedInDegreesPutsTheNearestSolutionFirst) {
  const std::vector<double> q = {0.4, -1.9, 2.6, -0.8, 1.2, 0.7};  // not the first branch
  const std::string pose = pose_of(q);
  std::vector<double> seed_deg;
  seed_deg.reserve(q.size());
  for (double x : q) seed_deg.push_back(x * 180 / kPi + 3.0);  // a few degrees off
  const Outcome r = ik({"--pose", pose, "--seed", join17(seed_deg), "--deg", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.json()["solutions"].size(), 8u);
  EXPECT_LT(angle_distance(numbers(r.json()["solutions"][0]["q"]), q), 1e-9) << r.out;
  // Without a seed the first solution is another branch, so the seed did the ordering.
  const Outcome plain = ik({"--pose", pose, "--json"});
  EXPECT_GT(angle_distance(numbers(plain.json()["solutions"][0]["q"]), q), 1e-3);
}

TEST(IkCommand, WithoutJsonPrintsAReadableTable) {
  const Outcome r = ik({"--pose", pose_of({0.1, 0.2, 0.3, 0.4, 0.5, 0.6})});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "status:"));
  EXPECT_NE(r.out.find("regular"), std::string::npos);
  EXPECT_TRUE(contains(r.out, "left/down/no_flip"));
}

TEST(IkCommand, SeedMetricOrdersByTheChosenDistance) {
  const std::vector<double> q = random_configurations(1, 91)[0];
  const std::string pose = pose_of(q);
  for (const char* metric : {"l2", "linf"}) {
    const Outcome r = ik({"--pose", pose, "--seed", join17(q), "--seed-metric", metric, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json out = r.json();
    const nlohmann::json& sols = out["solutions"];
    ASSERT_EQ(sols.size(), 8u);
    EXPECT_LT(angle_distance(numbers(sols[0]["q"]), q), 1e-9);
    auto dist = [&](const nlohmann::json& s) {
      const std::vector<double> x = numbers(s["q"]);
      double l2 = 0, linf = 0;
      for (int i = 0; i < 6; ++i) {
        l2 += (x[i] - q[i]) * (x[i] - q[i]);
        linf = std::max(linf, std::abs(x[i] - q[i]));
      }
      return std::string(metric) == "l2" ? std::sqrt(l2) : linf;
    };
    for (size_t i = 1; i < sols.size(); ++i) EXPECT_LE(dist(sols[i - 1]), dist(sols[i]) + 1e-15);
  }
  EXPECT_EQ(ik({"--pose", pose, "--seed", join17(q), "--seed-metric", "l3"}).exit_code, 2);
  EXPECT_EQ(ik({"--pose", pose, "--seed-metric", "linf"}).exit_code, 2);  // needs --seed
}

}  // namespace
}  // namespace puma_cli_test
