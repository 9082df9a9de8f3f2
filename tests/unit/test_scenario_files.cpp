// The thesis scenario files under scenarios/: every file loads, its task passes the
// trajectory library's reachability check, and the ten experiments of Ch. 3 carry the gains,
// environment and cases printed in SPEC.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "puma560/scenario/scenario.hpp"
#include "puma560/trajectory/reachability.hpp"
#include "support/scenario_document.hpp"

namespace puma {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarioDir = fs::path(PUMA_SOURCE_DIR) / "scenarios";

std::vector<fs::path> scenario_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(kScenarioDir))  // with variants/
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename() != "variants.json")  // the variants' manifest, not a scenario
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

Scenario load(const std::string& stem) {
  return load_scenario_file((kScenarioDir / (stem + ".json")).string());
}

TEST(ScenarioFiles, EveryFileLoadsAndItsTaskIsReachable) {
  const auto files = scenario_files();
  ASSERT_GE(files.size(), 13u);  // the ten experiments and the variants
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Scenario s;
    ASSERT_NO_THROW(s = load_scenario_file(f.string()));
    EXPECT_EQ(s.name, f.stem().string());
    const Model model = scenario_model(s, kScenarioDir.string());
    ReachabilityReport r;
    if (s.task_kind() == TaskKind::planar) {
      ReachabilityOptions o;
      o.lock_planar_joints = true;
      r = check_planar_task(model, std::get<PlanarTaskParameters>(s.task), o);
    } else {
      r = check_sphere_task(model, std::get<SphereTaskParameters>(s.task));
    }
    EXPECT_TRUE(r.reachable) << to_string(r);
    EXPECT_TRUE(meets(r)) << to_string(r);
    // The run covers the whole task.
    const double task_end =
        s.task_kind() == TaskKind::planar
            ? make_planar_trajectory(std::get<PlanarTaskParameters>(s.task), 0).end_time_s
            : make_sphere_trajectory(std::get<SphereTaskParameters>(s.task)).end_time_s;
    EXPECT_GE(s.simulation.end_time_s, task_end - 1e-12);
    // Files are written in the canonical form, so a file and its re-serialisation agree.
    EXPECT_EQ(testing::scenario_difference(parse_scenario(scenario_to_json(s), "re"), s), "");
  }
}

TEST(ScenarioFiles, TheTenThesisExperimentsArePresent) {
  std::vector<std::string> expected = {
      "planar_dnl_case1",     "planar_dnl_case2",     "planar_dnl_case3", "planar_passive_case1",
      "planar_passive_case2", "planar_passive_case3", "sphere_dnl_case1", "sphere_dnl_case2",
      "sphere_passive_case1", "sphere_passive_case2"};
  for (const auto& e : expected) EXPECT_TRUE(fs::exists(kScenarioDir / (e + ".json"))) << e;
}

TEST(ScenarioFiles, TaskGeometryIsTheTrajectoryLibrarysDefault) {
  // Compare only the task: a default scenario, once with the file's task put in.
  for (const char* stem :
       {"planar_dnl_case1", "planar_dnl_case2", "planar_dnl_case3", "planar_passive_case1",
        "planar_passive_case2", "planar_passive_case3", "sphere_dnl_case1", "sphere_dnl_case2",
        "sphere_passive_case1", "sphere_passive_case2"}) {
    const Scenario s = load(stem);
    const TaskKind kind =
        std::string(stem).rfind("planar", 0) == 0 ? TaskKind::planar : TaskKind::sphere;
    ASSERT_EQ(s.task_kind(), kind) << stem;
    const Scenario d = default_scenario(kind);
    Scenario with_file_task = d;
    with_file_task.task = s.task;
    EXPECT_EQ(testing::scenario_difference(with_file_task, d), "") << stem;
  }
}

void expect_diag(const std::vector<double>& v, const std::vector<double>& expected,
                 const char* what) {
  ASSERT_EQ(v.size(), expected.size()) << what;
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_DOUBLE_EQ(v[i], expected[i]) << what << "[" << i << "]";
}

TEST(ScenarioFiles, GainsAsPrinted) {
  for (const char* task : {"planar", "sphere"}) {
    const int n = std::string(task) == "planar" ? 3 : 6;
    const std::vector<int> cases = n == 3 ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 2};
    for (int c : cases) {
      const std::string suffix = "_case" + std::to_string(c);
      const Scenario dnl = load(std::string(task) + "_dnl" + suffix);
      SCOPED_TRACE(dnl.name);
      EXPECT_EQ(dnl.controller.type, "dnl_pid");
      expect_diag(dnl.controller.gains.Kp, std::vector<double>(n, 25000.0), "Kp");
      expect_diag(dnl.controller.gains.Kv, std::vector<double>(n, 158.0), "Kv");
      const Scenario pas = load(std::string(task) + "_passive" + suffix);
      EXPECT_EQ(pas.controller.type, "passive_pid");
      if (n == 3) {
        expect_diag(pas.controller.gains.Lambda, {100, 100, 100}, "Lambda");
        expect_diag(pas.controller.gains.K_D, {500, 500, 500}, "K_D");
      } else {
        expect_diag(pas.controller.gains.Lambda, {600, 600, 600, 300, 300, 300}, "Lambda");
        expect_diag(pas.controller.gains.K_D, {600, 600, 600, 300, 300, 300}, "K_D");
      }
      for (const Scenario* s : {&dnl, &pas}) {
        EXPECT_DOUBLE_EQ(s->controller.gains.K_f, 100);
        EXPECT_DOUBLE_EQ(s->controller.gains.K_fv, 500);
        EXPECT_DOUBLE_EQ(s->controller.gains.K_fi, 100);
        EXPECT_DOUBLE_EQ(s->controller.gains.F_desired_N, 10);
        EXPECT_DOUBLE_EQ(s->environment.mass_kg, 0.3);
        EXPECT_DOUBLE_EQ(s->environment.damping_N_s_m, 1.0);
        EXPECT_DOUBLE_EQ(s->environment.stiffness.initial_N_m, 2000);
        // The reference configuration (README, "Decisions"; proofs/hybrid_control.md §8):
        // §1.4's rigid surface, unilateral, 1 mm beyond the planned contact point, contact
        // on the sensed touch with a 0.2 s transition, the pulse added to the measured
        // force; the controller's model knows the friction (the model error is inertial only).
        EXPECT_EQ(s->environment.contact, ContactLaw::unilateral) << s->name;
        EXPECT_EQ(s->environment.dynamics, EnvironmentDynamics::rigid_surface) << s->name;
        EXPECT_EQ(s->environment.sensor, ForceSensor::penetration) << s->name;
        EXPECT_EQ(s->environment.disturbance_input, DisturbanceInput::measured_force) << s->name;
        EXPECT_DOUBLE_EQ(s->environment.standoff_m, 1e-3) << s->name;
        EXPECT_EQ(s->controller.contact_entry.rule, ContactEntry::sensed_touch) << s->name;
        EXPECT_DOUBLE_EQ(s->controller.contact_entry.approach_speed_m_s, 0.004) << s->name;
        EXPECT_DOUBLE_EQ(s->controller.contact_entry.force_ramp_s, 0.2) << s->name;
        EXPECT_EQ(s->controller.passive_damping, PassiveDamping::joint) << s->name;
        EXPECT_TRUE(s->controller.friction_compensation) << s->name;
        EXPECT_EQ(s->controller.pseudo_inverse, PseudoInverse::euclidean)
            << s->name;  // (3.18) as printed
      }
    }
  }
}

TEST(ScenarioFiles, CasesAsPrinted) {
  for (const char* ctl : {"dnl", "passive"}) {
    for (const char* task : {"planar", "sphere"}) {
      const bool planar = std::string(task) == "planar";
      const std::string base = std::string(task) + "_" + ctl;
      // Case 1: no disturbance, exact model, constant stiffness.
      const Scenario c1 = load(base + "_case1");
      EXPECT_EQ(c1.model_error.kind, ModelErrorKind::none) << c1.name;
      EXPECT_EQ(c1.environment.disturbance.at(5.5), 0.0) << c1.name;
      EXPECT_EQ(c1.environment.disturbance.at(4.5), 0.0) << c1.name;
      EXPECT_TRUE(c1.environment.stiffness.steps.empty()) << c1.name;
      // Case 2: a square disturbance for 1 s from 5 s (planar) or 4 s (3-D), 1.5 N (the
      // thesis gives no amplitude; below the 2 N at which its edges reach the torque limits,
      // proofs/hybrid_control.md §8.3); 100 % error.
      const Scenario c2 = load(base + "_case2");
      EXPECT_EQ(c2.model_error.kind, ModelErrorKind::scaled) << c2.name;
      EXPECT_DOUBLE_EQ(c2.model_error.percent, 100.0) << c2.name;
      const double t0 = planar ? 5.0 : 4.0;
      EXPECT_DOUBLE_EQ(c2.environment.disturbance.start_s, t0) << c2.name;
      EXPECT_DOUBLE_EQ(c2.environment.disturbance.duration_s, 1.0) << c2.name;
      EXPECT_DOUBLE_EQ(c2.environment.disturbance.amplitude_N, 1.5) << c2.name;
      EXPECT_EQ(c2.environment.disturbance.at(t0 - 0.01), 0.0) << c2.name;
      EXPECT_EQ(c2.environment.disturbance.at(t0 + 0.5), 1.5) << c2.name;
      EXPECT_EQ(c2.environment.disturbance.at(t0 + 1.01), 0.0) << c2.name;
      EXPECT_TRUE(c2.environment.stiffness.steps.empty()) << c2.name;
      if (!planar) {
        EXPECT_FALSE(fs::exists(kScenarioDir / (base + "_case3.json")))
            << "no 3-D case 3 in the thesis";
        continue;
      }
      // Case 3 (planar only): 50 % model error, k_e 2000 -> 3000 (t = 5 s) -> 2000 (t = 7 s).
      const Scenario c3 = load(base + "_case3");
      EXPECT_EQ(c3.model_error.kind, ModelErrorKind::scaled) << c3.name;
      EXPECT_DOUBLE_EQ(c3.model_error.percent, 50.0) << c3.name;
      EXPECT_EQ(c3.environment.disturbance.at(5.5), 0.0) << c3.name;
      EXPECT_DOUBLE_EQ(c3.environment.stiffness.at(4.5), 2000) << c3.name;
      EXPECT_DOUBLE_EQ(c3.environment.stiffness.at(6.0), 3000) << c3.name;
      EXPECT_DOUBLE_EQ(c3.environment.stiffness.at(7.5), 2000) << c3.name;
      ASSERT_EQ(c3.environment.stiffness.steps.size(), 2u) << c3.name;
      EXPECT_DOUBLE_EQ(c3.environment.stiffness.steps[0].time_s, 5.0);
      EXPECT_DOUBLE_EQ(c3.environment.stiffness.steps[1].time_s, 7.0);
    }
  }
}

}  // namespace
}  // namespace puma
