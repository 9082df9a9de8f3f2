// `puma fk`: the contract of its JSON, its options and its number format.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <regex>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

constexpr double kPi = std::numbers::pi;

Outcome fk(const std::vector<std::string>& args) { return run_puma_command("fk", args); }

TEST(FkCommand, AtQzThePositionIsTheSpecWristCentre) {
  const Outcome r = fk({"--q", "0,0,0,0,0,0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> p = numbers(r.json()["position"]);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 0.4115, 1e-12);
  EXPECT_NEAR(p[1], 0.1501, 1e-12);
  EXPECT_NEAR(p[2], 0.4331, 1e-12);
}

TEST(FkCommand, JsonHasTheContractShapeAndTIsConsistent) {
  const Outcome r = fk({"--q", "0.3,-0.7,1.1,0.4,-0.9,2.0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.json();
  const std::vector<std::string> keys = {"T", "position", "zyz", "zyz_case"};
  std::vector<std::string> got;
  for (auto it = j.begin(); it != j.end(); ++it) got.push_back(it.key());
  EXPECT_EQ(got, keys);  // exactly these keys, in this order
  const std::vector<double> T = numbers(j["T"]);
  ASSERT_EQ(T.size(), 16u);
  EXPECT_EQ(T[12], 0);
  EXPECT_EQ(T[13], 0);
  EXPECT_EQ(T[14], 0);
  EXPECT_EQ(T[15], 1);
  const std::vector<double> p = numbers(j["position"]);
  EXPECT_EQ(p, (std::vector<double>{T[3], T[7], T[11]}));
  Eigen::Matrix3d R;
  R << T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10];
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  // The Euler angles reproduce R by (1.14): R = RotZ(alpha) RotY(beta) RotZ(gamma).
  const std::vector<double> e = numbers(j["zyz"]);
  ASSERT_EQ(e.size(), 3u);
  const Eigen::Matrix3d Re = (Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()))
                                 .toRotationMatrix();
  EXPECT_LT((Re - R).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(j["zyz_case"], "regular");
  EXPECT_GT(e[1], 0);
  EXPECT_LT(e[1], kPi);
}

TEST(FkCommand, ZyzCaseNamesTheEulerBranchAtSinBetaZero) {
  const Outcome zero = fk({"--q", "0 0 0 0 0 0", "--json"});
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_EQ(zero.json()["zyz_case"], "beta_zero");
  const Outcome pi = fk({"--q", "0 0 0 0 180 0", "--deg", "--json"});
  ASSERT_EQ(pi.exit_code, 0) << pi.err;
  EXPECT_EQ(pi.json()["zyz_case"], "beta_pi");
  EXPECT_NEAR(numbers(pi.json()["zyz"])[1], kPi, 1e-15);
}

TEST(FkCommand, DegreesGiveTheSameResultAsRadians) {
  const std::vector<double> deg = {10, -20, 30, -40, 50, -60};
  std::vector<double> rad;
  rad.reserve(deg.size());
  for (double d : deg) rad.push_back(d * kPi / 180);
  const Outcome a = fk({"--q", join17(deg), "--deg", "--json"});
  const Outcome b = fk({"--q", join17(rad), "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* key : {"T", "position", "zyz"}) {
    const std::vector<double> x = numbers(a.json()[key]), y = numbers(b.json()[key]);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-12) << key << i;
  }
  // The output angles stay in radians with --deg.
  EXPECT_LT(std::abs(numbers(a.json()["zyz"])[1]), kPi + 1e-12);
}

TEST(FkCommand, CommaAndSpaceSeparatedVectorsGiveIdenticalOutput) {
  const Outcome commas = fk({"--q", "0.1,0.2,0.3,0.4,0.5,0.6", "--json"});
  ASSERT_EQ(commas.exit_code, 0) << commas.err;
  const std::vector<std::vector<std::string>> forms = {
      {"--q", "0.1 0.2 0.3 0.4 0.5 0.6", "--json"},
      {"--q", "0.1, 0.2, 0.3, 0.4, 0.5, 0.6", "--json"},
      {"--q", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "--json"},
      {"--q", "0.1,0.2,0.3", "0.4,0.5,0.6", "--json"},
      {"--json", "--q=0.1,0.2,0.3,0.4,0.5,0.6"},
      {"--q", "+0.1 0.2 0.3 0.4 0.5 6e-1", "--json"},
  };
  for (const auto& f : forms) {
    const Outcome r = fk(f);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, commas.out) << f[1];
  }
}

TEST(FkCommand, PrintsEveryNumberWithSeventeenSignificantDigits) {
  const Outcome r = fk({"--q", "0.1,0.2,0.3,0.4,0.5,0.6", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
  int tokens = 0, full = 0;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::string tok = it->str();
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", std::stod(tok));
    EXPECT_EQ(tok, buf) << "not printed with %.17g";
    std::string mantissa = tok.substr(0, tok.find_first_of("eE"));
    std::string digits;
    for (char c : mantissa)
      if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
    digits.erase(0, digits.find_first_not_of('0'));
    EXPECT_LE(digits.size(), 17u) << tok;
    full += digits.size() == 17 ? 1 : 0;
    ++tokens;
  }
  EXPECT_EQ(tokens, 16 + 3 + 3);
  EXPECT_GE(full, 10);  // e.g. the position 0.59496949550722589, not 0.594969
  EXPECT_TRUE(contains(r.out, "0.59496949550722589"));
}

TEST(FkCommand, OutputIsDeterministic) {
  const std::vector<std::string> args = {"--q", "1,2,3,-1,-2,-3", "--json"};
  EXPECT_EQ(fk(args).out, fk(args).out);
}

TEST(FkCommand, ToolLengthMovesThePointAlongZ6) {
  const Outcome a = fk({"--q", "0.3,-0.7,1.1,0.4,-0.9,2.0", "--json"});
  const Outcome b = fk({"--q", "0.3,-0.7,1.1,0.4,-0.9,2.0", "--tool", "0.25", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::vector<double> T = numbers(a.json()["T"]), p = numbers(b.json()["position"]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], T[4 * i + 3] + 0.25 * T[4 * i + 2], 1e-15);
  EXPECT_EQ(numbers(a.json()["zyz"]), numbers(b.json()["zyz"]));
}

TEST(FkCommand, ModelFileEqualToTheEmbeddedOneGivesTheSameOutput) {
  const Outcome a = fk({"--q", "0.3,-0.7,1.1,0.4,-0.9,2.0", "--json"});
  const Outcome b = fk({"--q", "0.3,-0.7,1.1,0.4,-0.9,2.0", "--model", PUMA_MODEL_FILE, "--json"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(FkCommand, WithoutJsonPrintsAReadableTable) {
  const Outcome r = fk({"--q", "0,0,0,0,0,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("position"), std::string::npos);
  // x of the wrist centre at qz (0.4115 m), with the 17 digits of the JSON.
  const double x = fk({"--q", "0,0,0,0,0,0", "--json"}).json()["position"][0].get<double>();
  char x17[40];
  std::snprintf(x17, sizeof x17, "%+.17g", x);
  EXPECT_TRUE(contains(r.out, std::string("position (m):      ") + x17));
  EXPECT_NE(r.out.find("beta_zero"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

}  // namespace
}  // namespace puma_cli_test
