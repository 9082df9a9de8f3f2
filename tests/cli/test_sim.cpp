// `puma sim FILE [--out DIR]`: the trace and summary files, byte-identical reruns, and what
// a user sees for a malformed scenario or an unstable one.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

nlohmann::json scenario(const std::string& name) {
  std::ifstream f(std::string(PUMA_SCENARIO_DIR) + "/" + name + ".json");
  return nlohmann::json::parse(f);
}

// The planar DNL experiment cut shortly after the contact onset (t = 3.26 s: the planned
// arrival at 3 s, then the 1 mm guarded move).
std::string short_planar(const TempDir& dir, double end_s = 3.6) {
  nlohmann::json j = scenario("planar_dnl_case1");
  j["simulation"]["end_time_s"] = end_s;
  j["simulation"]["log_interval_s"] = 0.01;
  return dir.write("short.json", j.dump(2));
}

TEST(CliSim, WritesTheTraceAndThePerPhaseSummary) {
  const TempDir dir;
  const std::string file = short_planar(dir);
  const Outcome r = run_puma({"sim", file, "--out", (dir.path() / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "status completed"));
  const std::string csv = slurp(dir.path() / "out" / "trace.csv");
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  for (const char* col :
       {"t_s", "mode", "in_contact", "q1_rad", "qd6_rad_s", "tau3_N_m", "x_m", "xd_m", "e0_x_m",
        "e0_ry_deg", "ec_z_m", "eo_1_deg", "F_measured_N", "F_desired_N", "fc_z_N",
        "normal_velocity_m_s", "sigma_min", "force_integral_N_s"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0, contact_rows = 0;
  const auto columns = std::count(header.begin(), header.end(), ',');
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    if (line.find(",1,1,") != std::string::npos) ++contact_rows;
  }
  EXPECT_EQ(rows, 361);  // t = 0, 0.01, ..., 3.6
  EXPECT_GT(contact_rows, 20);
  const auto s = nlohmann::json::parse(slurp(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(s.at("format"), "puma560-sim-summary/1");
  EXPECT_EQ(s.at("simulation").at("status"), "completed");
  EXPECT_TRUE(s.at("phases").at("free_motion").at("present").get<bool>());
  EXPECT_TRUE(s.at("phases").at("contact").at("present").get<bool>());
  EXPECT_LT(s.at("phases").at("free_motion").at("max_position_error_m").get<double>(), 1e-5);
  EXPECT_EQ(s.at("phases").at("contact").at("peak_torque_ratio").size(), 6u);
  EXPECT_GT(s.at("contact").at("onset_time_s").get<double>(), 3.0);
}

TEST(CliSim, TheSameFileGivesByteIdenticalOutput) {
  const TempDir dir;
  const std::string file = short_planar(dir);
  const Outcome a = run_puma({"sim", file, "--out", (dir.path() / "a").string(), "--quiet"});
  const Outcome b = run_puma({"sim", file, "--out", (dir.path() / "b").string(), "--quiet"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(a.out.empty());
  for (const char* f : {"trace.csv", "summary.json"}) {
    const std::string x = slurp(dir.path() / "a" / f), y = slurp(dir.path() / "b" / f);
    EXPECT_GT(x.size(), 1000u);
    EXPECT_EQ(x, y) << f;
  }
  const Outcome c = run_puma({"sim", file});  // without --out: the summary on stdout
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out, slurp(dir.path() / "a" / "summary.json"));
}

TEST(CliSim, MalformedScenariosAreRejectedNamingFileAndKey) {
  const TempDir dir;
  nlohmann::json j = scenario("planar_dnl_case1");
  j["controller"]["gains"]["Kq"] = 1;
  const std::string typo = dir.write("typo.json", j.dump());
  Outcome r = run_puma({"sim", typo});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "typo.json"));
  EXPECT_TRUE(contains(r.err, "controller.gains.Kq"));
  r = run_puma({"sim", dir.write("broken.json", "{ \"format\": ")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "broken.json"));
  r = run_puma({"sim", (dir.path() / "missing.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "missing.json"));
  r = run_puma({"sim"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "missing FILE"));
  r = run_puma({"sim", typo, "extra.json"});
  EXPECT_EQ(r.exit_code, 2);
  // An unreachable task: the semicircle centre 3 m away.
  j = scenario("planar_dnl_case1");
  j["task"]["centre_x_m"] = 3.0;
  r = run_puma({"sim", dir.write("far.json", j.dump())});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "not reachable"));
  j = scenario("planar_dnl_case1");
  j["controller"]["type"] = "stiffness";
  r = run_puma({"sim", dir.write("other.json", j.dump())});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "controller.type"));
}

TEST(CliSim, CheckReportsTheMarginsOfEveryThesisScenario) {
  for (const char* name :
       {"planar_dnl_case1", "planar_passive_case3", "sphere_dnl_case2", "sphere_passive_case1"}) {
    const Outcome r =
        run_puma({"sim", std::string(PUMA_SCENARIO_DIR) + "/" + name + ".json", "--check"});
    EXPECT_EQ(r.exit_code, 0) << name << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "reachable, inside the joint limits, away from singularities"));
    EXPECT_TRUE(contains(r.out, "sigma_min"));
  }
}

TEST(CliSim, AnUnstableScenarioIsReportedAsDivergedWithItsTime) {
  // The DNL law sampled every 10 ms with K_p = 1e7: K_p T^2 = 1000 >> 4, unstable in a few
  // samples.
  const TempDir dir;
  nlohmann::json j = scenario("planar_dnl_case1");
  j["controller"]["gains"]["Kp"] = {1e7, 1e7, 1e7};
  j["simulation"]["controller_sample_period_s"] = 0.01;
  j["simulation"]["end_time_s"] = 2.0;
  const Outcome r =
      run_puma({"sim", dir.write("unstable.json", j.dump()), "--out", (dir.path() / "o").string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "DIVERGED"));
  const auto s = nlohmann::json::parse(slurp(dir.path() / "o" / "summary.json"));
  EXPECT_EQ(s.at("simulation").at("status"), "diverged");
  const double t = s.at("simulation").at("end_time_s").get<double>();
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1.0);
  EXPECT_NE(s.at("simulation").at("message").get<std::string>().find("diverged at t ="),
            std::string::npos);
  EXPECT_EQ(slurp(dir.path() / "o" / "trace.csv").find("nan"), std::string::npos);
}

}  // namespace
}  // namespace puma_cli_test
