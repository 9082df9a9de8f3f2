// `puma dyn`: every printed term recombines into the printed torques, the switches change
// exactly what the model data file says they change, degrees are radians, and bad input is
// bad usage. The expectations are computed here from the JSON output and from the data
// file itself, never by the library.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

// Not puma::Matrix6 (puma560/model/types.hpp): these tests do not use the library.
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6x15 = Eigen::Matrix<double, 6, 15>;

constexpr double kDeg = std::numbers::pi / 180;

struct State {
  std::vector<double> q, qd, qdd;
};

// What `puma dyn --json` prints, as Eigen objects.
struct Dyn {
  nlohmann::json json;
  Matrix6 M, C, Ccent;
  Matrix6x15 B;
  Vector6 q, qd, qdd, g, Cqd, tau, friction, wrench, wrench_torque;
};

Vector6 vector6(const nlohmann::json& a) {
  if (a.size() != 6) throw std::runtime_error("expected 6 numbers: " + a.dump());
  Vector6 v;
  for (int i = 0; i < 6; ++i) v[i] = a[i].get<double>();
  return v;
}

Vector6 vector6(const std::vector<double>& a) { return Vector6(a.data()); }

Matrix6x15 matrix6x15(const nlohmann::json& rows) {
  if (rows.size() != 6) throw std::runtime_error("B does not have 6 rows");
  Matrix6x15 B;
  for (int r = 0; r < 6; ++r) {
    if (rows[r].size() != 15) throw std::runtime_error("a row of B does not have 15 entries");
    for (int c = 0; c < 15; ++c) B(r, c) = rows[r][c].get<double>();
  }
  return B;
}

std::vector<std::string> state_args(const State& s) {
  return {"--q", join17(s.q), "--qd", join17(s.qd), "--qdd", join17(s.qdd)};
}

Dyn dyn(const State& s, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"dyn"};
  for (const std::string& a : state_args(s)) args.push_back(a);
  args.insert(args.end(), extra.begin(), extra.end());
  args.emplace_back("--json");
  const Outcome r = run_puma(args);
  if (r.exit_code != 0) throw std::runtime_error("puma dyn failed: " + r.err);
  const nlohmann::json j = r.json();
  const auto m = [&j](const char* key) { return matrix6(j.at(key)); };
  const auto v = [&j](const char* key) { return vector6(j.at(key)); };
  return {.json = j,
          .M = m("M"),
          .C = m("C"),
          .Ccent = m("Ccent"),
          .B = matrix6x15(j.at("B")),
          .q = v("q"),
          .qd = v("qd"),
          .qdd = v("qdd"),
          .g = v("g"),
          .Cqd = v("Cqd"),
          .tau = v("tau"),
          .friction = v("friction"),
          .wrench = v("wrench"),
          .wrench_torque = v("wrench_torque")};
}

// A few states: random configurations inside the limits, velocities and accelerations in
// a box, plus rest at qz and qr-like poses.
std::vector<State> states() {
  std::vector<State> out;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> vel(-2, 2), acc(-8, 8);
  for (const std::vector<double>& q : random_configurations(4, 5)) {
    State s{q, {}, {}};
    for (int j = 0; j < 6; ++j) s.qd.push_back(vel(rng));
    for (int j = 0; j < 6; ++j) s.qdd.push_back(acc(rng));
    out.push_back(s);
  }
  out.push_back({{0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}});
  out.push_back({{0, -1.5707963267948966, 1.5707963267948966, 0, 0, 0},
                 {0.3, 0, -0.2, 0, 1.0, 0},
                 {0, 1, 0, -2, 0, 3}});
  return out;
}

double max_abs(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.cwiseAbs().maxCoeff(); }

// The documented order of [qd qd]: (qd1 qd2, qd1 qd3, ..., qd1 qd6, qd2 qd3, ..., qd5 qd6).
Eigen::Matrix<double, 15, 1> velocity_pairs(const Vector6& qd) {
  Eigen::Matrix<double, 15, 1> p;
  int k = 0;
  for (int j = 0; j < 6; ++j)
    for (int l = j + 1; l < 6; ++l) p[k++] = qd[j] * qd[l];
  return p;
}

TEST(DynCommand, TauIsTheSumOfThePrintedTerms) {
  for (const State& s : states())
    for (const std::vector<std::string>& opts : std::vector<std::vector<std::string>>{
             {}, {"--no-friction"}, {"--no-motor-inertia"}, {"--tool", "0.15"}}) {
      const Dyn d = dyn(s, opts);
      const Vector6 sum = d.M * d.qdd + d.Cqd + d.g + d.friction;
      const double scale = max_abs(d.M.cwiseAbs() * d.qdd.cwiseAbs() + d.Cqd.cwiseAbs() +
                                   d.g.cwiseAbs() + d.friction.cwiseAbs()) +
                           1e-12;
      EXPECT_LE(max_abs(d.tau - sum), 1e-12 * scale)
          << "q " << join17(s.q) << " " << (opts.empty() ? "" : opts[0]) << "\ntau "
          << d.tau.transpose() << "\nsum " << sum.transpose();
      EXPECT_EQ(max_abs(d.wrench), 0.0);
      EXPECT_EQ(max_abs(d.wrench_torque), 0.0);
    }
}

TEST(DynCommand, CqdIsCTimesQd) {
  for (const State& s : states()) {
    const Dyn d = dyn(s);
    const double scale = max_abs(d.C.cwiseAbs() * d.qd.cwiseAbs()) + 1e-300;
    EXPECT_LE(max_abs(d.C * d.qd - d.Cqd), 1e-12 * scale) << join17(s.q);
  }
}

TEST(DynCommand, FactorisedCoriolisRecombinesIntoCqd) {
  for (const State& s : states()) {
    const Dyn d = dyn(s);
    const Vector6 bc = d.B * velocity_pairs(d.qd) + d.Ccent * d.qd.cwiseProduct(d.qd);
    const double scale = max_abs(d.C.cwiseAbs() * d.qd.cwiseAbs()) + 1e-300;
    EXPECT_LE(max_abs(bc - d.Cqd), 1e-12 * scale) << join17(s.q);
  }
}

TEST(DynCommand, FactorisedCoriolisDoesNotDependOnTheVelocity) {
  State a = states()[0], b = a;
  b.qd = {1, -1, 0.5, 2, 0, -3};
  const Dyn da = dyn(a), db = dyn(b);
  EXPECT_EQ(da.json["B"], db.json["B"]);
  EXPECT_EQ(da.json["Ccent"], db.json["Ccent"]);
  EXPECT_NE(da.json["C"], db.json["C"]);
}

TEST(DynCommand, InertiaIsSymmetricPositiveDefinite) {
  for (const State& s : states())
    for (const std::vector<std::string>& opts :
         std::vector<std::vector<std::string>>{{}, {"--no-motor-inertia"}}) {
      const Dyn d = dyn(s, opts);
      EXPECT_EQ(max_abs(d.M - d.M.transpose()), 0.0);
      const Eigen::SelfAdjointEigenSolver<Matrix6> eig(d.M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-6) << join17(s.q);
    }
}

TEST(DynCommand, AtRestTauIsGravity) {
  for (const State& s0 : states()) {
    State s = s0;
    s.qd.assign(6, 0);
    s.qdd.assign(6, 0);
    const Dyn d = dyn(s);
    EXPECT_EQ(max_abs(d.friction), 0.0);  // the smooth sign is 0 at rest
    EXPECT_EQ(max_abs(d.Cqd), 0.0);
    EXPECT_LE(max_abs(d.tau - d.g), 1e-12 * (1 + max_abs(d.g)));
    EXPECT_EQ(d.json["energy"]["kinetic"].get<double>(), 0.0);
  }
  // qz: the arm is horizontal, the shoulder carries links 2..6; the waist carries nothing.
  const Dyn qz = dyn(states()[4]);
  EXPECT_LT(std::abs(qz.g[0]), 1e-12);
  EXPECT_GT(std::abs(qz.g[1]), 10.0);
}

TEST(DynCommand, NoFrictionZeroesTheFrictionAndChangesTauByExactlyIt) {
  for (const State& s : states()) {
    const Dyn with = dyn(s), without = dyn(s, {"--no-friction"});
    EXPECT_TRUE(with.json["options"]["friction"].get<bool>());
    EXPECT_FALSE(without.json["options"]["friction"].get<bool>());
    EXPECT_EQ(max_abs(without.friction), 0.0);
    EXPECT_EQ(with.json["M"], without.json["M"]);
    EXPECT_EQ(with.json["C"], without.json["C"]);
    EXPECT_EQ(with.json["g"], without.json["g"]);
    const Vector6 delta = with.tau - without.tau;
    EXPECT_LE(max_abs(delta - with.friction), 1e-12 * (1 + max_abs(with.tau))) << join17(s.q);
  }
}

// Link-side friction from the data file (SPEC.md): viscous B G^2 qd plus Coulomb Tc |G|
// (Tc+ for qd > 0, Tc- for qd < 0). Far from rest the smooth sign is +-1 to rounding.
TEST(DynCommand, FrictionIsTheMotorFrictionOfTheDataFileMovedToTheLinkSide) {
  const nlohmann::json model = model_file_json();
  const State s{
      {0.1, -0.5, 0.8, 0.2, 0.3, -0.4}, {0.5, -0.7, 1.2, -2.0, 0.9, -1.5}, {0, 0, 0, 0, 0, 0}};
  const Dyn d = dyn(s);
  for (int i = 0; i < 6; ++i) {
    const nlohmann::json& motor = model["joints"][i]["motor"];
    const double G = motor["gear_ratio"].get<double>();
    const double qd = s.qd[i];
    const double coulomb =
        (qd > 0 ? 1 : -1) * std::abs(G) *
        motor[qd > 0 ? "coulomb_friction_positive_N_m" : "coulomb_friction_negative_N_m"]
            .get<double>();
    const double expected =
        coulomb + motor["viscous_friction_N_m_s_rad"].get<double>() * G * G * qd;
    EXPECT_NEAR(d.friction[i], expected, 1e-12 * std::abs(expected)) << "joint " << i + 1;
  }
}

TEST(DynCommand, NoMotorInertiaRemovesJmG2FromTheDiagonalOfM) {
  const nlohmann::json model = model_file_json();
  Vector6 rotor;
  for (int i = 0; i < 6; ++i) {
    const double G = model["joints"][i]["motor"]["gear_ratio"].get<double>();
    rotor[i] = model["joints"][i]["motor"]["inertia_kg_m2"].get<double>() * G * G;
  }
  ASSERT_GT(rotor.minCoeff(), 0.04);  // the data file's Jm G^2: from 0.04 to 4.8 kg m^2
  for (const State& s : states()) {
    const Dyn with = dyn(s), without = dyn(s, {"--no-motor-inertia"});
    EXPECT_TRUE(with.json["options"]["motor_inertia"].get<bool>());
    EXPECT_FALSE(without.json["options"]["motor_inertia"].get<bool>());
    const Matrix6 delta = with.M - without.M;
    EXPECT_LE(max_abs(Matrix6(delta.diagonal().asDiagonal()) - delta), 0.0) << "off-diagonal";
    EXPECT_LE(max_abs(delta.diagonal() - rotor), 1e-14 * max_abs(with.M)) << join17(s.q);
    // The torques change by Jm G^2 qdd; C and g do not change (the rotors spin about
    // fixed axes in this model).
    EXPECT_LE(max_abs(with.tau - without.tau - rotor.cwiseProduct(with.qdd)),
              1e-12 * (1 + max_abs(with.tau)));
    EXPECT_EQ(with.json["C"], without.json["C"]);
    EXPECT_EQ(with.json["g"], without.json["g"]);
  }
}

TEST(DynCommand, DegreesAreRadians) {
  for (const State& s : states()) {
    State deg = s;
    for (auto* v : {&deg.q, &deg.qd, &deg.qdd})
      for (double& x : *v) x /= kDeg;
    const Dyn a = dyn(s), b = dyn(deg, {"--deg"});
    EXPECT_LE(max_abs(a.q - b.q), 1e-14 * (1 + max_abs(a.q)));
    EXPECT_LE(max_abs(a.qd - b.qd), 1e-14 * (1 + max_abs(a.qd)));
    EXPECT_LE(max_abs(a.qdd - b.qdd), 1e-14 * (1 + max_abs(a.qdd)));
    EXPECT_LE(max_abs(a.tau - b.tau), 1e-11 * (1 + max_abs(a.tau)));
    EXPECT_LE(max_abs(a.M - b.M), 1e-12 * max_abs(a.M));
    EXPECT_LE(max_abs(a.C - b.C), 1e-11 * (1 + max_abs(a.C)));
  }
}

TEST(DynCommand, EnergyIsHalfQdMQdPlusPotential) {
  for (const State& s : states()) {
    const Dyn d = dyn(s);
    const nlohmann::json& e = d.json["energy"];
    const double T = 0.5 * d.qd.dot(d.M * d.qd);
    EXPECT_NEAR(e["kinetic"].get<double>(), T, 1e-12 * (1 + T));
    EXPECT_NEAR(e["total"].get<double>(), e["kinetic"].get<double>() + e["potential"].get<double>(),
                1e-12 * (1 + T));
    State still = s;
    still.qd.assign(6, 0);
    EXPECT_EQ(dyn(still).json["energy"]["potential"], e["potential"]);
  }
}

// tau with a tool wrench F is tau without it plus J_0E^T F, with J_0E (tool point, base
// frame, rows v then omega) as `puma jac` prints it.
TEST(DynCommand, WrenchAddsJacobianTransposeTimesTheWrench) {
  const std::vector<double> F = {12, -7, 30, 1.5, -0.5, 2};
  for (const State& s : states())
    for (const char* l6 : {"0", "0.2"}) {
      const Dyn without = dyn(s, {"--tool", l6});
      const Dyn with = dyn(s, {"--tool", l6, "--wrench", join17(F)});
      const Outcome j = run_puma({"jac", "--q", join17(s.q), "--tool", l6, "--json"});
      ASSERT_EQ(j.exit_code, 0) << j.err;
      const Vector6 JtF = matrix6(j.json()["J"]).transpose() * vector6(F);
      EXPECT_LE(max_abs(with.tau - without.tau - JtF), 1e-11 * (1 + max_abs(with.tau)))
          << "l6 " << l6 << " q " << join17(s.q);
      EXPECT_LE(max_abs(with.wrench_torque - JtF), 1e-12 * (1 + max_abs(JtF)));
      EXPECT_EQ(with.wrench, vector6(F));
      EXPECT_EQ(with.json["M"], without.json["M"]);
    }
}

TEST(DynCommand, TextOutputShowsTheBreakdown) {
  const State s = states()[0];
  std::vector<std::string> args = {"dyn"};
  for (const std::string& a : state_args(s)) args.push_back(a);
  const Outcome r = run_puma(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* needle : {"tau (N m)", "A qdd", "C qd", "+ g", "friction", "A(q)", "C(q, qd)",
                             "kinetic", "motor inertia on, friction on"})
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << "\n" << r.out;
  EXPECT_THROW(r.json(), std::runtime_error);  // not JSON
}

void expect_bad_input(const std::vector<std::string>& extra_or_replacement,
                      const std::string& message) {
  const Outcome r = run_puma(extra_or_replacement);
  std::string cmd;
  for (const std::string& a : extra_or_replacement) cmd += a + " ";
  EXPECT_EQ(r.exit_code, 2) << cmd << "\nstdout: " << r.out;
  EXPECT_TRUE(r.out.empty()) << cmd;
  EXPECT_NE(r.err.find(message), std::string::npos) << cmd << "\nstderr: " << r.err;
}

// Finite inputs whose products overflow a double (q_dot^2 = 1e400) are bad input with a
// message, in both output forms; once they printed nan and null with exit 0.
TEST(DynCommand, InputsThatOverflowTheResultAreBadInputNotNan) {
  const std::string z = "0,0,0,0,0,0";
  for (const bool json : {false, true}) {
    std::vector<std::string> args = {"dyn", "--q", z, "--qd", "0,1e200,0,0,0,0", "--qdd", z};
    if (json) args.push_back("--json");
    EXPECT_NO_FATAL_FAILURE(expect_bad_input(args, "is not finite"));
    args = {"dyn", "--q", z, "--qd", z, "--qdd", "1e308,1e308,1e308,1e308,1e308,1e308"};
    if (json) args.push_back("--json");
    EXPECT_NO_FATAL_FAILURE(expect_bad_input(args, "is not finite"));
  }
  // The largest inputs that stay finite are computed as before.
  const Outcome ok = run_puma({"dyn", "--q", z, "--qd", "0,1e100,0,0,0,0", "--qdd", z, "--json"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(DynCommand, BadInputIsBadUsage) {
  const std::string z = "0,0,0,0,0,0";
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "abc", "1e999", "0x1"}) {
    const std::string v = std::string("0,0,") + bad + ",0,0,0";
    EXPECT_NO_FATAL_FAILURE(expect_bad_input({"dyn", "--q", v, "--qd", z, "--qdd", z}, "--q"));
    EXPECT_NO_FATAL_FAILURE(expect_bad_input({"dyn", "--q", z, "--qd", v, "--qdd", z}, "--qd"));
    EXPECT_NO_FATAL_FAILURE(expect_bad_input({"dyn", "--q", z, "--qd", z, "--qdd", v}, "--qdd"));
    EXPECT_NO_FATAL_FAILURE(
        expect_bad_input({"dyn", "--q", z, "--qd", z, "--qdd", z, "--wrench", v}, "--wrench"));
  }
  EXPECT_NO_FATAL_FAILURE(expect_bad_input({"dyn", "--q", "0,0,0,0,0", "--qd", z, "--qdd", z},
                                           "expected 6 numbers, got 5"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qd", "0 0 0 0 0 0 0", "--qdd", z}, "got 7"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qd", z, "--qdd", "0,,0,0,0,0,0"}, "empty entry"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qd", z, "--qdd", z, "--wrench", "1 2 3"}, "--wrench"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qd", z}, "missing required option --qdd"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qdd", z}, "missing required option --qd"));
  EXPECT_NO_FATAL_FAILURE(
      expect_bad_input({"dyn", "--q", z, "--qd", z, "--qdd", z, "--tool", "nan"}, "--tool"));
  EXPECT_NO_FATAL_FAILURE(expect_bad_input(
      {"dyn", "--q", z, "--qd", z, "--qdd", z, "--no-friction=1"}, "takes no value"));
  EXPECT_NO_FATAL_FAILURE(expect_bad_input(
      {"dyn", "--q", z, "--qd", z, "--qdd", z, "--frame", "base"}, "unknown option '--frame'"));
  EXPECT_NO_FATAL_FAILURE(expect_bad_input(
      {"dyn", "--q", z, "--qd", z, "--qdd", z, "--deg", "--deg"}, "more than once"));
}

TEST(DynCommand, ZeroAndNegativeVelocitiesAreValues) {
  const Outcome r = run_puma({"dyn", "--q", "-0.1", "-0.2", "0.3", "0", "0", "0", "--qd", "-1",
                              "-2", "-3", "-4", "-5", "-6", "--qdd", "0 0 0 0 0 -0.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(numbers(r.json()["qd"]), (std::vector<double>{-1, -2, -3, -4, -5, -6}));
}

}  // namespace
}  // namespace puma_cli_test
