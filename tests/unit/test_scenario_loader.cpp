// The scenario loader: round trip, and each class of bad input rejected with the file, the
// key path and what was expected in the message.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"
#include "support/error_message.hpp"
#include "support/scenario_document.hpp"

namespace puma {
namespace {

using nlohmann::json;
using testing::scenario_difference;

json default_json(TaskKind kind, const std::string& type = "dnl_pid") {
  return json::parse(scenario_to_json(default_scenario(kind, type)));
}

// Parses `j` and returns the ScenarioError message ("" when it did not throw).
std::string error_of(const json& j) {
  return puma::testing::error_message<ScenarioError>(
      [&] { (void)parse_scenario(j.dump(), "bad.json"); });
}

void expect_error(const json& j, const std::string& key, const std::string& what) {
  const std::string msg = error_of(j);
  ASSERT_FALSE(msg.empty()) << "accepted: " << j.dump();
  EXPECT_NE(msg.find("bad.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key '" + key + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
}

TEST(ScenarioLoader, DefaultsRoundTrip) {
  for (TaskKind kind : {TaskKind::planar, TaskKind::sphere})
    for (const char* type : {"dnl_pid", "passive_pid"}) {
      const Scenario s = default_scenario(kind, type);
      const Scenario back = parse_scenario(scenario_to_json(s), "roundtrip");
      EXPECT_EQ(scenario_difference(back, s), "") << scenario_to_json(s);
      EXPECT_EQ(scenario_to_json(back),
                scenario_to_json(parse_scenario(scenario_to_json(back), "again")));
    }
}

TEST(ScenarioLoader, NonDefaultValuesRoundTrip) {
  Scenario s = default_scenario(TaskKind::sphere, "impedance");
  s.model_path = "lib/puma560/model/puma560_akb.json";
  s.description = "every optional branch";
  s.model_error = {ModelErrorKind::random_box, 30.0, 1234567890123ULL};
  s.controller.gains.Kp = {1, 2, 3, 4, 5, 6};
  s.controller.gains.K_D = {0.5, 0.25, 0.125, 3, 2, 1};
  s.controller.gains.Kv.clear();
  s.environment.stiffness.steps = {{1.5, 2500}, {2.5, 1800}};
  s.environment.disturbance = {3.25, 0.5, -7.0};
  s.simulation.integrator = Integrator::dormand_prince;
  s.simulation.controller_timing = ControllerTiming::sampled;
  s.simulation.sample_period_s = 2e-3;
  auto& p = std::get<SphereTaskParameters>(s.task);
  p.u_start_rad = 0.7123456789;
  p.approach_start_orientation.gamma_rad = -2.9;
  const Scenario back = parse_scenario(scenario_to_json(s), "roundtrip");
  EXPECT_EQ(scenario_difference(back, s), "") << scenario_to_json(s);
  EXPECT_EQ(back.model_error.seed, 1234567890123ULL);
  EXPECT_EQ(back.simulation.integrator, Integrator::dormand_prince);
  EXPECT_EQ(back.simulation.controller_timing, ControllerTiming::sampled);
  ASSERT_EQ(back.environment.stiffness.steps.size(), 2u);
  EXPECT_TRUE(back.controller.gains.Kv.empty());
  EXPECT_NEAR(std::get<SphereTaskParameters>(back.task).u_start_rad, 0.7123456789, 1e-15);
}

TEST(ScenarioLoader, EveryChangedFieldChangesTheDocument) {
  const Scenario a = default_scenario(TaskKind::planar);
  Scenario b = a;
  EXPECT_EQ(scenario_difference(a, b), "");
  b.origin = "another file";  // not part of the scenario
  EXPECT_EQ(scenario_difference(a, b), "");
  // Within the comparison's relative 1e-13 (the degree conversion is not bit-exact), a number
  // is the same; beyond it, not.
  b = a;
  std::get<PlanarTaskParameters>(b.task).plane_angle_rad *= 1 + 1e-15;
  EXPECT_EQ(scenario_difference(a, b), "");
  std::get<PlanarTaskParameters>(b.task).plane_angle_rad += 1e-9;
  EXPECT_NE(scenario_difference(a, b), "");
  b = a;
  std::get<PlanarTaskParameters>(b.task).radius_m += 1e-6;
  EXPECT_NE(scenario_difference(a, b), "");
  b = a;
  b.controller.gains.Kp[2] = 1;
  EXPECT_NE(scenario_difference(a, b), "");
  b = a;
  b.environment.stiffness.steps.push_back({5, 3000});
  EXPECT_NE(scenario_difference(a, b), "");
  b = a;
  b.description += ".";
  EXPECT_NE(scenario_difference(a, b), "");
  // The seed is part of the scenario when it draws the model error (and only then written).
  Scenario drawn = a;
  drawn.model_error = {ModelErrorKind::random_box, 30.0, 7};
  b = drawn;
  b.model_error.seed += 1;
  EXPECT_NE(scenario_difference(drawn, b), "");
  b = a;
  b.simulation.integrator = Integrator::dormand_prince;
  EXPECT_NE(scenario_difference(a, b), "");
}

TEST(ScenarioLoader, ToolLengthGoesIntoTheTask) {
  json j = default_json(TaskKind::planar);
  j["tool_length_m"] = 0.05;
  const Scenario s = parse_scenario(j.dump(), "x");
  EXPECT_DOUBLE_EQ(std::get<PlanarTaskParameters>(s.task).tool_length_m, 0.05);
}

TEST(ScenarioLoader, AnglesAreDegreesInTheFile) {
  json j = default_json(TaskKind::planar);
  j["task"]["plane_angle_deg"] = 30.0;
  const Scenario s = parse_scenario(j.dump(), "x");
  EXPECT_NEAR(std::get<PlanarTaskParameters>(s.task).plane_angle_rad, 0.5235987755982988, 1e-15);
}

TEST(ScenarioLoader, NotJsonNamesTheFile) {
  try {
    parse_scenario("{ not json", "broken.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_scenario_file("/nonexistent/nowhere.json"), ScenarioError);
}

TEST(ScenarioLoader, MissingKeys) {
  for (const char* k : {"format", "name", "description", "tool_length_m", "model_error",
                        "controller", "task", "environment", "simulation"}) {
    json j = default_json(TaskKind::planar);
    j.erase(k);
    EXPECT_NO_FATAL_FAILURE(expect_error(j, k, "missing"));
  }
  // A member of a section, by its JSON pointer in the default scenario of that kind.
  const std::vector<std::pair<TaskKind, std::string>> members = {
      {TaskKind::planar, "/task/radius_m"},
      {TaskKind::sphere, "/task/v_end_deg"},
      {TaskKind::planar, "/environment/disturbance/amplitude_N"},
      {TaskKind::planar, "/simulation/controller_sample_period_s"},
      {TaskKind::planar, "/controller/gains/K_fi"}};
  for (const auto& [kind, pointer] : members) {
    json member = default_json(kind);
    const json::json_pointer at(pointer);
    member[at.parent_pointer()].erase(at.back());
    std::string key = pointer.substr(1);  // "task/radius_m" -> "task.radius_m"
    std::replace(key.begin(), key.end(), '/', '.');
    EXPECT_NO_FATAL_FAILURE(expect_error(member, key, "missing"));
  }
  json j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "scaled"}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.percent", "missing"));
  j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "random_box"}, {"percent", 10}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.seed", "missing"));
}

TEST(ScenarioLoader, GainsRequiredByTheControllerType) {
  json j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["gains"].erase("Kv");
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.Kv", "missing"));
  j = default_json(TaskKind::sphere, "passive_pid");
  j["controller"]["gains"].erase("Lambda");
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.Lambda", "missing"));
  // A gain of the other law is a mistake, not silently ignored.
  j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["gains"]["K_D"] = {1, 2, 3};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.K_D", "unknown key"));
  // Other controller types: any of the four diagonals, force gains still required.
  j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["type"] = "stiffness";
  j["controller"]["gains"]["K_D"] = {1, 2, 3};
  EXPECT_EQ(error_of(j), "");
  j["controller"]["gains"].erase("F_desired_N");
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.F_desired_N", "missing"));
}

TEST(ScenarioLoader, ContactLawAndFrictionCompensation) {
  json j = default_json(TaskKind::planar);
  j["environment"].erase("contact");
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.contact", "missing"));
  j = default_json(TaskKind::planar);
  j["environment"]["contact"] = "sticky";
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "environment.contact", "expected \"unilateral\" or \"bilateral\""));
  j = default_json(TaskKind::planar);
  j["controller"].erase("friction_compensation");
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.friction_compensation", "missing"));
  j = default_json(TaskKind::planar);
  j["controller"]["friction_compensation"] = 1;
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.friction_compensation", "expected true or false"));
  j = default_json(TaskKind::planar);
  j["controller"]["pseudo_inverse"] = "moore";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.pseudo_inverse",
                                       "expected \"euclidean\" or \"inertia_weighted\""));
  j = default_json(TaskKind::planar);
  j["controller"]["pseudo_inverse"] = "inertia_weighted";
  EXPECT_EQ(parse_scenario(j.dump(), "w.json").controller.pseudo_inverse,
            PseudoInverse::inertia_weighted);
  for (const char* law : {"unilateral", "bilateral"}) {
    j = default_json(TaskKind::sphere);
    j["environment"]["contact"] = law;
    j["controller"]["friction_compensation"] = false;
    const Scenario s = parse_scenario(j.dump(), "law.json");
    EXPECT_EQ(s.environment.contact,
              std::string(law) == "unilateral" ? ContactLaw::unilateral : ContactLaw::bilateral);
    EXPECT_FALSE(s.controller.friction_compensation);
    EXPECT_EQ(scenario_difference(parse_scenario(scenario_to_json(s), "round trip"), s), "");
  }
}

TEST(ScenarioLoader, WrongTypes) {
  json j = default_json(TaskKind::planar);
  j["name"] = 3;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "name", "expected a string"));
  j = default_json(TaskKind::planar);
  j["task"]["centre_x_m"] = "0.7";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.centre_x_m", "expected a number"));
  j = default_json(TaskKind::planar);
  j["controller"]["gains"]["Kp"] = 25000;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.Kp", "expected an array of 3"));
  j = default_json(TaskKind::sphere);
  j["controller"]["gains"]["Kp"] = {1, 2, 3};  // the sphere task has 6 coordinates
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.Kp", "expected an array of 6"));
  j = default_json(TaskKind::sphere);
  j["task"]["sphere_centre_0_m"] = {0.4, 0.6};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.sphere_centre_0_m", "expected an array of 3"));
  j = default_json(TaskKind::planar);
  j["environment"]["k_e"]["steps"] = 3000;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.k_e.steps", "expected an array"));
  j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "random_box"}, {"percent", 10}, {"seed", -1}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.seed", "non-negative integer"));
  j["model_error"]["seed"] = 1.5;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.seed", "non-negative integer"));
  j = default_json(TaskKind::planar);
  j["environment"] = json::array();
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment", "expected an object"));
}

TEST(ScenarioLoader, NonFiniteNumbersAreRejected) {
  // JSON has no NaN or infinity literal; a number too large for a double (1e999) is the
  // only way to write one, and the JSON parser rejects it before any key is read: the
  // error is a ScenarioError naming the file, not an escaping nlohmann exception.
  std::string text = scenario_to_json(default_scenario(TaskKind::planar));
  const std::string from = "\"radius_m\": 0.1";
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << text;
  text.replace(pos, from.size(), "\"radius_m\": 1e999");
  try {
    parse_scenario(text, "bad.json");
    FAIL() << "accepted an infinite radius";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.json: not valid JSON"), std::string::npos) << msg;
    EXPECT_NE(msg.find("overflow"), std::string::npos) << msg;
  }
}

// A run asking for unbounded work or memory is refused at load time, naming the block and the
// limit; the limits are scenario keys, raised on purpose, and themselves bounded.
TEST(ScenarioLoader, RunsBeyondTheStepOrTraceLimitAreRefusedAtLoadTime) {
  for (const char* k : {"step_s", "controller_sample_period_s", "log_interval_s"}) {
    json j = default_json(TaskKind::planar);
    j["simulation"][k] = 1e-300;
    EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation", "more than max_steps")) << k;
  }
  json j = default_json(TaskKind::planar);
  j["simulation"]["integrator"] = "dopri5";
  j["simulation"]["max_step_s"] = 1e-300;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation", "more than max_steps"));
  j = default_json(TaskKind::planar);
  j["simulation"]["end_time_s"] = 1e5;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation", "more than max_steps"));
  j = default_json(TaskKind::planar);
  j["simulation"]["log_interval_s"] = 1e-7;
  j["simulation"]["max_steps"] = 1'000'000'000'000;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation", "more than max_trace_samples"));
  j["simulation"]["max_trace_samples"] = 1'000'000'000;
  EXPECT_EQ(error_of(j), "");
  const Scenario raised = parse_scenario(j.dump(), "raised.json");
  EXPECT_EQ(raised.simulation.max_trace_samples, 1'000'000'000);
  // Written back only when not the default, so that the round trip keeps them.
  EXPECT_EQ(scenario_difference(parse_scenario(scenario_to_json(raised), "again.json"), raised),
            "");
  j["simulation"]["max_steps"] = 0;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation.max_steps", "expected an integer in [1,"));
  j["simulation"]["max_steps"] = 1e13;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation.max_steps", "integer"));
}

// Work hidden outside the simulation block: every stiffness step is a breakpoint and a term
// of the environment (200 000 of them made a 1 s run take 17 s), every second of task is 100
// samples of the load-time reachability check (1e5 s took minutes before any run).
TEST(ScenarioLoader, StiffnessStepsAndTaskPhasesAreBounded) {
  json j = default_json(TaskKind::planar);
  json steps = json::array();
  for (int i = 0; i < 1001; ++i)
    steps.push_back({{"time_s", 1.0 + 1e-3 * i}, {"stiffness_N_m", 3000}});
  j["environment"]["k_e"]["steps"] = steps;
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "environment.k_e.steps", "expected at most 1000 steps, got 1001"));
  steps.erase(steps.size() - 1);
  j["environment"]["k_e"]["steps"] = steps;
  EXPECT_EQ(error_of(j), "");
  for (const char* k : {"free_duration_s", "sliding_duration_s", "contact_dwell_s"}) {
    j = default_json(TaskKind::planar);
    j["task"][k] = 1000.001;
    EXPECT_NO_FATAL_FAILURE(expect_error(j, std::string("task.") + k, "expected a number in"));
  }
  for (const char* k : {"approach_duration_s", "path_duration_s"}) {
    j = default_json(TaskKind::sphere);
    j["task"][k] = 1e5;
    EXPECT_NO_FATAL_FAILURE(expect_error(j, std::string("task.") + k, "expected a number in"));
  }
}

// Each key in range, together making the planned contact never happen: refused.
TEST(ScenarioLoader, AGuardedMoveTooSlowOrARampTooLongForTheContactPhaseIsRefused) {
  json j = default_json(TaskKind::planar);
  j["environment"]["standoff_m"] = 0.001;
  j["controller"]["contact_entry"] = {{"rule", "sensed_touch"},
                                      {"approach_speed_m_s", 1e-300},
                                      {"touch_window_s", 0.5},
                                      {"force_ramp_s", 0.2}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.contact_entry.approach_speed_m_s",
                                       "the contact would never happen"));
  j["controller"]["contact_entry"]["approach_speed_m_s"] = 0.004;
  EXPECT_EQ(error_of(j), "");
  j["controller"]["contact_entry"]["force_ramp_s"] = 1e4;
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.contact_entry.force_ramp_s", "F^d would never be reached"));
}

TEST(ScenarioLoader, OutOfRange) {
  json j = default_json(TaskKind::planar);
  j["task"]["radius_m"] = -0.1;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.radius_m", "expected a number in [0, 5]"));
  j = default_json(TaskKind::planar);
  j["task"]["radius_m"] = 100;  // mm for m
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.radius_m", "expected a number in [0, 5]"));
  j = default_json(TaskKind::planar);
  j["controller"]["gains"]["Kp"][1] = 0;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.gains.Kp[1]", "positive"));
  j = default_json(TaskKind::planar);
  j["simulation"]["step_s"] = 0;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation.step_s", "positive"));
  j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "scaled"}, {"percent", -100}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.percent", "expected a number in [-99"));
  j = default_json(TaskKind::sphere);
  j["task"]["u_start_deg"] = 200;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.u_start_deg", "expected a number in [0, 180]"));
  j = default_json(TaskKind::planar);
  j["environment"]["k_e"]["steps"] = {{{"time_s", 7.0}, {"stiffness_N_m", 3000}},
                                      {{"time_s", 5.0}, {"stiffness_N_m", 2000}}};
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "environment.k_e.steps[1].time_s", "after the previous step"));
}

TEST(ScenarioLoader, TheStructsOwnValidateIsApplied) {
  // Each field in range, but the combination violates the trajectory library's validate().
  json j = default_json(TaskKind::planar);
  j["task"]["free_acceleration_time_s"] = 2.0;  // > free_duration_s / 2
  const std::string msg = error_of(j);
  EXPECT_NE(msg.find("key 'task'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("acceleration"), std::string::npos) << msg;
  j = default_json(TaskKind::sphere);
  j["task"]["u_start_deg"] = 5.0;  // inside the 10 deg Euler margin
  EXPECT_NE(error_of(j).find("key 'task'"), std::string::npos) << error_of(j);
}

// A string value from the file is echoed in messages: a line break in it forged a line of
// `puma sim --check`'s output and a NUL ("\u0000") cut the message before the closing quote,
// so the two values read as equal. Control characters in a string are bad input.
TEST(ScenarioLoader, AStringWithAControlCharacterIsRefusedAndEchoedEscaped) {
  json j = default_json(TaskKind::planar);
  j["controller"]["type"] = "dnl\nfake line";
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.type",
                   "expected a string without control characters, got \"dnl\\x0afake line\""));
  EXPECT_EQ(error_of(j).find('\n'), std::string::npos) << error_of(j);
  j = default_json(TaskKind::planar);
  j["format"] = std::string("puma560-scenario/1\0x", 20);
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "format", "got \"puma560-scenario/1\\x00x\""));
}

TEST(ScenarioLoader, UnknownEnumStrings) {
  json j = default_json(TaskKind::planar);
  j["format"] = "puma560-scenario/2";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "format", "expected \"puma560-scenario/1\""));
  j = default_json(TaskKind::planar);
  j["model_error"]["kind"] = "scale";
  EXPECT_NO_FATAL_FAILURE(expect_error(
      j, "model_error.kind", "expected \"none\", \"scaled\" or \"random_box\", got \"scale\""));
  j = default_json(TaskKind::planar);
  j["task"]["kind"] = "cylinder";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.kind", "expected \"planar\" or \"sphere\""));
  j = default_json(TaskKind::planar);
  j["simulation"]["integrator"] = "euler";
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "simulation.integrator", "expected \"rk4\" or \"dopri5\""));
  j = default_json(TaskKind::planar);
  j["simulation"]["controller_sample_period_s"] = "sampled";
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "simulation.controller_sample_period_s", "\"continuous\""));
}

TEST(ScenarioLoader, UnknownKeysAreRejected) {
  json j = default_json(TaskKind::planar);
  j["tool_lenght_m"] = 0.1;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "tool_lenght_m", "unknown key"));
  j = default_json(TaskKind::planar);
  j["task"]["plane_angle_rad"] = 0.3;  // the file takes degrees
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.plane_angle_rad", "unknown key"));
  j = default_json(TaskKind::planar);
  j["task"]["tool_length_m"] = 0.1;  // top level only
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "task.tool_length_m", "unknown key"));
  j = default_json(TaskKind::planar);
  j["environment"]["disturbance"]["amplitude"] = 5;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.disturbance.amplitude", "unknown key"));
  j = default_json(TaskKind::planar);
  j["model_error"]["percent"] = 10;  // kind none takes no percent
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model_error.percent", "unknown key"));
  j = default_json(TaskKind::planar);
  j["simulation"]["t_end"] = 3;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "simulation.t_end", "unknown key"));
}

TEST(ScenarioLoader, ModelPathIsOptional) {
  json j = default_json(TaskKind::planar);
  EXPECT_FALSE(parse_scenario(j.dump(), "x").model_path.has_value());
  j["model"] = "";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "model", "non-empty"));
  j["model"] = "m.json";
  EXPECT_EQ(*parse_scenario(j.dump(), "x").model_path, "m.json");
}

}  // namespace
}  // namespace puma

namespace puma {
namespace {

// The keys of the choices the thesis leaves open (issue 17): optional, with the behaviour of
// files written before them when absent, named in every error, and written back in full.
TEST(ScenarioLoader, OpenChoiceKeysRoundTripAndDefaultToTheEarlierBehaviour) {
  Scenario s = default_scenario(TaskKind::planar, "passive_pid");
  s.controller.contact_entry = ContactTransition{ContactEntry::sensed_touch, 0.003, 0.4, 0.25};
  s.controller.passive_damping = PassiveDamping::position_directions;
  s.environment.dynamics = EnvironmentDynamics::rigid_surface;
  s.environment.disturbance_input = DisturbanceInput::measured_force;
  s.environment.standoff_m = 0.002;
  const Scenario back = parse_scenario(scenario_to_json(s), "roundtrip");
  EXPECT_EQ(scenario_difference(back, s), "");
  EXPECT_EQ(back.controller.contact_entry.rule, ContactEntry::sensed_touch);
  EXPECT_DOUBLE_EQ(back.controller.contact_entry.approach_speed_m_s, 0.003);
  EXPECT_EQ(back.environment.dynamics, EnvironmentDynamics::rigid_surface);
  Scenario changed = s;
  changed.controller.contact_entry.force_ramp_s = 0.3;
  EXPECT_NE(scenario_difference(changed, s), "");
  changed = s;
  changed.environment.sensor = ForceSensor::interaction_force;
  changed.environment.dynamics = EnvironmentDynamics::mass_damper_spring;
  EXPECT_NE(scenario_difference(changed, s), "");

  json j = default_json(TaskKind::planar);
  j["controller"].erase("contact_entry");
  j["controller"].erase("passive_damping");
  j["environment"].erase("dynamics");
  j["environment"].erase("sensor");
  j["environment"].erase("standoff_m");
  j["environment"]["disturbance"].erase("applied_to");
  const Scenario old = parse_scenario(j.dump(), "old.json");
  EXPECT_EQ(old.controller.contact_entry.rule, ContactEntry::clock);
  EXPECT_EQ(old.controller.contact_entry.force_ramp_s, 0.0);
  EXPECT_EQ(old.controller.passive_damping, PassiveDamping::joint);
  EXPECT_EQ(old.environment.dynamics, EnvironmentDynamics::mass_damper_spring);
  EXPECT_EQ(old.environment.sensor, ForceSensor::penetration);
  EXPECT_EQ(old.environment.disturbance_input, DisturbanceInput::environment);
  EXPECT_EQ(old.environment.standoff_m, 0.0);
}

TEST(ScenarioLoader, OpenChoiceKeysRejectBadValuesNamingTheKey) {
  json j = default_json(TaskKind::planar);
  j["controller"]["contact_entry"] = {{"rule", "on_a_whim"}, {"force_ramp_s", 0.0}};
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.contact_entry.rule", "expected \"clock\" or \"sensed_touch\""));
  j["controller"]["contact_entry"] = {{"rule", "sensed_touch"}, {"force_ramp_s", 0.2}};
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.contact_entry.approach_speed_m_s", "missing"));
  j["controller"]["contact_entry"] = {
      {"rule", "clock"}, {"force_ramp_s", 0.2}, {"approach_speed_m_s", 0.004}};
  EXPECT_NO_FATAL_FAILURE(
      expect_error(j, "controller.contact_entry.approach_speed_m_s", "unknown key"));
  j["controller"]["contact_entry"] = {{"rule", "clock"}, {"force_ramp_s", -1.0}};
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.contact_entry.force_ramp_s", "in [0"));
  j = default_json(TaskKind::planar);
  j["controller"]["passive_damping"] = "everywhere";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "controller.passive_damping",
                                       "expected \"joint\" or \"position_directions\""));
  j = default_json(TaskKind::planar);
  j["environment"]["dynamics"] = "jelly";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.dynamics", "rigid_surface"));
  j = default_json(TaskKind::planar);
  j["environment"]["sensor"] = "telepathy";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.sensor", "interaction_force"));
  j = default_json(TaskKind::planar);
  j["environment"]["disturbance"]["applied_to"] = "robot";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.disturbance.applied_to", "measured_force"));
  j = default_json(TaskKind::planar);
  j["environment"]["standoff_m"] = 0.5;
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment.standoff_m", "in [0, 0.1]"));
  j = default_json(TaskKind::planar);
  j["environment"]["dynamics"] = "rigid_surface";
  j["environment"]["sensor"] = "interaction_force";
  EXPECT_NO_FATAL_FAILURE(expect_error(j, "environment", "a rigid surface has no environment"));
}

}  // namespace
}  // namespace puma

namespace puma {
namespace {

// `text` with `fragment` (a `"key": value` pair) inserted before the first occurrence of
// `before`.
std::string inserted(std::string text, const std::string& before, const std::string& fragment) {
  const auto at = text.find(before);
  EXPECT_NE(at, std::string::npos) << before;
  text.insert(at, fragment);
  return text;
}

std::string text_error(const std::string& text) {
  return puma::testing::error_message<ScenarioError>(
      [&] { (void)parse_scenario(text, "bad.json"); });
}

// Issue 18: a key given twice was read as its last value (a scenario with two end_time_s ran
// with the second); the bytes after a NUL were ignored.
TEST(ScenarioLoader, AKeyGivenTwiceIsRejectedNamingItsPath) {
  const std::string text = default_json(TaskKind::planar).dump();
  EXPECT_EQ(text_error(inserted(text, "\"end_time_s\"", "\"end_time_s\":1,")),
            "bad.json: key 'simulation.end_time_s': duplicate key");
  EXPECT_EQ(text_error(inserted(text, "\"name\"", "\"name\":\"other\",")),
            "bad.json: key 'name': duplicate key");
  json j = default_json(TaskKind::planar);
  j["environment"]["k_e"]["steps"] =
      json::array({{{"time_s", 1}, {"stiffness_N_m", 10}}, {{"time_s", 2}, {"stiffness_N_m", 20}}});
  const std::string steps = j.dump();
  const auto second = steps.find("\"time_s\":2");
  ASSERT_NE(second, std::string::npos);
  std::string twice = steps;
  twice.insert(second, "\"stiffness_N_m\":5,");
  EXPECT_EQ(text_error(twice),
            "bad.json: key 'environment.k_e.steps[1].stiffness_N_m': duplicate key");
}

TEST(ScenarioLoader, BytesAfterANulAreNotIgnored) {
  // The object, a NUL, then two closing braces (0x7d) that a reader stopping at the NUL never
  // sees.
  const std::string text = default_json(TaskKind::planar).dump() + std::string(1, '\0') +
                           std::string(2, static_cast<char>(0x7d));
  const std::string message = text_error(text);
  EXPECT_NE(message.find("bad.json: not valid JSON: a NUL byte at byte"), std::string::npos)
      << message;
}

// Issue 18: the errors about a scenario named its "name", which need not be its file's.
TEST(ScenarioLoader, ErrorsAboutAScenarioNameItsFileNotItsName) {
  json j = default_json(TaskKind::planar);
  j["name"] = "some_name";
  j["task"]["centre_x_m"] = 3.0;  // 3 m away: not reachable
  Scenario s = parse_scenario(j.dump(), "dir/far.json");
  EXPECT_EQ(s.origin, "dir/far.json");
  EXPECT_EQ(origin_of(s), "dir/far.json");
  try {
    (void)make_experiment(s);
    FAIL() << "an unreachable task was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("dir/far.json: the task is not reachable", 0), 0u)
        << e.what();
  }
  j = default_json(TaskKind::planar);
  j["model"] = "no_such_model.json";
  s = parse_scenario(j.dump(), "dir/m.json");
  try {
    (void)make_experiment(s, "base");
    FAIL() << "a missing model file was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "dir/m.json: key 'model': base/no_such_model.json: cannot open the model data "
              "file: No such file or directory");
  }
  j = default_json(TaskKind::planar);
  j["controller"]["type"] = "stiffness";
  s = parse_scenario(j.dump(), "dir/other.json");
  try {
    (void)make_experiment(s);
    FAIL() << "an unknown controller type was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("dir/other.json: key 'controller.type'", 0), 0u)
        << e.what();
  }
  // One built in code has no file: its name, said to be one.
  Scenario built = default_scenario(TaskKind::planar);
  EXPECT_EQ(origin_of(built), "scenario '" + built.name + "'");
  EXPECT_EQ(built.name, "planar_dnl_pid_default");
  // The origin is not part of the scenario.
  EXPECT_EQ(scenario_difference(parse_scenario(scenario_to_json(built), "a.json"),
                                parse_scenario(scenario_to_json(built), "b.json")),
            "");
}

}  // namespace
}  // namespace puma
