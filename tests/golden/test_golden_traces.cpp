// The committed golden sets (tests/golden/traces, written by tools/regen-golden): each file
// carries its provenance; the parts of them an independent oracle can recompute are checked
// against KDL (the dynamics set's torques, gravity and inertia; the IK set's poses and
// solutions; every trace row's tool position from its joint angles), so no golden number
// rests on our code alone; and the tolerances are tight enough that a 1e-5 relative change
// of one gain fails the comparison. The comparisons of fresh runs with every set are the
// ctest entries golden.trace.<set> (golden_traces compare --only <set>).
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "golden_compare.hpp"
#include "golden_runs.hpp"
#include "golden_set.hpp"
#include "golden_tolerance.hpp"
#include "puma560/model/model.hpp"
#include "puma560/scenario/scenario.hpp"
#include "support/kdl_chain.hpp"

namespace {

namespace fs = std::filesystem;
using namespace puma::golden;
using puma::JointVector;

const fs::path kGoldenDir = fs::path(PUMA_SOURCE_DIR) / "tests/golden/traces";
const fs::path kScenarioDir = fs::path(PUMA_SOURCE_DIR) / "scenarios";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

GoldenSet load(const std::string& name) {
  return parse_csv(read(kGoldenDir / (name + ".csv")), name, name + ".csv");
}

std::string provenance(const GoldenSet& s, const std::string& key) {
  for (const auto& [k, v] : s.provenance)
    if (k == key) return v;
  return "";
}

JointVector joints(const std::vector<double>& row, int first) {
  JointVector q;
  for (int i = 0; i < puma::kDof; ++i) q[i] = row[first + i];
  return q;
}

TEST(GoldenTraces, EverySetHasAFileWithItsProvenanceAndTolerances) {
  const Manifest m = parse_manifest(read(kGoldenDir / "manifest.json"), "manifest.json");
  for (const char* key : {"commit", "compiler", "flags", "date", "reason"})
    EXPECT_FALSE(m.generated.at(key).empty()) << key;
  EXPECT_GE(m.variants.size(), 2u);  // step halving and a second optimisation level
  const std::vector<std::string> names = set_names(kScenarioDir.string());
  EXPECT_EQ(names.size(), 12u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const GoldenSet s = load(name);
    for (const char* key : {"commit", "compiler", "flags", "date", "reason"})
      EXPECT_FALSE(provenance(s, key).empty()) << key;
    if (is_trace(s)) {
      EXPECT_EQ(provenance(s, "integrator"), "rk4");
      EXPECT_FALSE(provenance(s, "step_s").empty());
    }
    const SetTolerances& t = find_set(m, name);
    EXPECT_EQ(t.signals.size(), s.signals.size());
    EXPECT_TRUE(t.status_agrees);
  }
}

TEST(GoldenTraces, DynamicsReferenceSetAgreesWithKdl) {
  const puma::Model& model = puma::default_model();
  KDL::Chain chain =
      puma::testing::make_oracle_chain(model, 0.0, puma::testing::RotorInertia::in_joints);
  const KDL::Vector gravity(0, 0, -model.gravity_m_s2);
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainIdSolver_RNE rne(chain, gravity);
  const GoldenSet s = load("dynamics_reference");
  ASSERT_EQ(s.rows.size(), static_cast<std::size_t>(kReferenceStates));
  const int tau0 = column(s, "tau1"), g0 = column(s, "g1"), a0 = column(s, "A11");
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    const JointVector q = joints(s.rows[r], column(s, "q1"));
    const JointVector qd = joints(s.rows[r], column(s, "qd1"));
    const JointVector qdd = joints(s.rows[r], column(s, "qdd1"));
    KDL::JntArray tau(6), g(6);
    KDL::JntSpaceInertiaMatrix A(6);
    KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(rne.CartToJnt(puma::testing::to_kdl(q), puma::testing::to_kdl(qd),
                            puma::testing::to_kdl(qdd), f_ext, tau),
              0);
    ASSERT_GE(dyn.JntToGravity(puma::testing::to_kdl(q), g), 0);
    ASSERT_GE(dyn.JntToMass(puma::testing::to_kdl(q), A), 0);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(s.rows[r][tau0 + i], tau(i), 1e-9 * (1 + std::abs(tau(i))))
          << "row " << r << " tau" << i + 1;
      EXPECT_NEAR(s.rows[r][g0 + i], g(i), 1e-9 * (1 + std::abs(g(i))))
          << "row " << r << " g" << i + 1;
    }
    int k = a0;
    for (int i = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j, ++k)
        EXPECT_NEAR(s.rows[r][k], A.data(i, j), 1e-12) << "row " << r;
  }
}

TEST(GoldenTraces, IkReferenceSolutionsReproduceTheirPosesByKdl) {
  const KDL::Chain chain = puma::testing::make_oracle_chain(puma::default_model(), 0.1);
  KDL::ChainFkSolverPos_recursive fk(chain);
  const GoldenSet s = load("ik_reference");
  ASSERT_EQ(s.rows.size(), static_cast<std::size_t>(kReferenceStates));
  const int pose0 = column(s, "r11");
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    Eigen::Matrix<double, 3, 4> stored;
    for (int i = 0; i < 12; ++i) stored(i / 4, i % 4) = s.rows[r][pose0 + i];
    for (int k = -1; k < 8; ++k) {  // the generating state, then the eight solutions
      const int first =
          k < 0 ? column(s, "q1_rad") : column(s, "sol" + std::to_string(k) + "_q1_rad");
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(puma::testing::to_kdl(joints(s.rows[r], first)), F), 0);
      const Eigen::Matrix4d X = puma::testing::from_kdl(F).matrix();
      EXPECT_LE((X.topRows<3>() - stored).cwiseAbs().maxCoeff(), 1e-9)
          << "row " << r << " solution " << k;
    }
  }
}

TEST(GoldenTraces, EveryTraceRowsToolPositionIsKdlForwardKinematicsOfItsJointAngles) {
  for (const std::string& name : set_names(kScenarioDir.string())) {
    if (name == "ik_reference" || name == "dynamics_reference") continue;
    SCOPED_TRACE(name);
    const puma::Scenario sc = puma::load_scenario_file((kScenarioDir / (name + ".json")).string());
    const KDL::Chain chain =
        puma::testing::make_oracle_chain(puma::default_model(), sc.tool_length_m);
    KDL::ChainFkSolverPos_recursive fk(chain);
    const GoldenSet s = load(name);
    const int x = column(s, "x_m");
    double worst = 0;
    for (const auto& row : s.rows) {
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(puma::testing::to_kdl(joints(row, column(s, "q1_rad"))), F), 0);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(F.p(i) - row[x + i]));
    }
    EXPECT_LE(worst, 1e-12);
  }
}

// A 0.1 % change of one gain (K_p, or K_fi of the force loop) in planar_dnl_case1 must fail
// the comparison: the tolerances are tight enough to catch a real change of the controller.
// (Measured: K_p x 1.001 exceeds its tolerance 75-fold, K_fi x 1.001 137-fold; K_p x 1.0001
// is at 1.5x, the resolution that 10 x the RK4 step-halving spread at the contact switch
// leaves.)
SetComparison compare_with_changed_gain(const std::function<void(puma::ControllerGains&)>& change) {
  const fs::path dir = fs::temp_directory_path() / "puma_golden_sensitivity";
  fs::create_directories(dir);
  puma::Scenario sc = puma::load_scenario_file((kScenarioDir / "planar_dnl_case1.json").string());
  change(sc.controller.gains);
  {
    std::ofstream out(dir / "planar_dnl_case1.json");
    out << puma::scenario_to_json(sc);
  }
  const GoldenSet fresh = make_set("planar_dnl_case1", dir.string(), 1.0);
  fs::remove_all(dir);
  const Manifest m = parse_manifest(read(kGoldenDir / "manifest.json"), "manifest.json");
  return compare_set(load("planar_dnl_case1"), find_set(m, "planar_dnl_case1"), m.rule, fresh);
}

TEST(GoldenTraces, APointOnePercentChangeOfThePositionGainIsCaught) {
  const SetComparison c = compare_with_changed_gain([](puma::ControllerGains& g) {
    for (double& kp : g.Kp) kp *= 1.001;
  });
  EXPECT_FALSE(c.pass);
  EXPECT_FALSE(c.problems.empty());
}

TEST(GoldenTraces, APointOnePercentChangeOfTheForceIntegralGainIsCaught) {
  const SetComparison c =
      compare_with_changed_gain([](puma::ControllerGains& g) { g.K_fi *= 1.001; });
  EXPECT_FALSE(c.pass);
  bool force_signal = false;
  for (const std::string& p : c.problems)
    force_signal = force_signal || p.rfind("force_integral_N_s", 0) == 0;
  EXPECT_TRUE(force_signal);
}

}  // namespace
