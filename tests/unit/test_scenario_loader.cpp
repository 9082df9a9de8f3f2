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

// Success when `j` is refused with a message naming the file, the key and `what`.
::testing::AssertionResult refused_naming(const json& j, const std::string& key,
                                          const std::string& what) {
  const std::string msg = error_of(j);
  if (msg.empty()) return ::testing::AssertionFailure() << "accepted: " << j.dump();
  for (const std::string& part : {std::string("bad.json"), "key '" + key + "'", what})
    if (msg.find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "no '" << part << "' in: " << msg;
  return ::testing::AssertionSuccess();
}

// The JSON pointer of a dotted key path: "task.radius_m" -> "/task/radius_m".
json::json_pointer pointer_of(std::string key) {
  std::replace(key.begin(), key.end(), '.', '/');
  return json::json_pointer("/" + key);
}

json with_value(json j, const std::string& key, json value) {
  j[pointer_of(key)] = std::move(value);
  return j;
}

json without(json j, const std::string& key) {
  const json::json_pointer at = pointer_of(key);
  j[at.parent_pointer()].erase(at.back());
  return j;
}

// A value written at `key` of the default scenario of `kind`, and what its refusal says.
struct BadValue {
  std::string key;
  json value;
  std::string what;
  TaskKind kind = TaskKind::planar;
};

::testing::AssertionResult refused(const BadValue& b) {
  return refused_naming(with_value(default_json(b.kind), b.key, b.value), b.key, b.what);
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
    EXPECT_TRUE(refused_naming(without(default_json(TaskKind::planar), k), k, "missing"));
  }
  // A member of a section, in the default scenario of that kind.
  const std::vector<std::pair<TaskKind, std::string>> members = {
      {TaskKind::planar, "task.radius_m"},
      {TaskKind::sphere, "task.v_end_deg"},
      {TaskKind::planar, "environment.disturbance.amplitude_N"},
      {TaskKind::planar, "simulation.controller_sample_period_s"},
      {TaskKind::planar, "controller.gains.K_fi"}};
  for (const auto& [kind, key] : members)
    EXPECT_TRUE(refused_naming(without(default_json(kind), key), key, "missing"));
  json j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "scaled"}};
  EXPECT_TRUE(refused_naming(j, "model_error.percent", "missing"));
  j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "random_box"}, {"percent", 10}};
  EXPECT_TRUE(refused_naming(j, "model_error.seed", "missing"));
}

TEST(ScenarioLoader, GainsRequiredByTheControllerType) {
  json j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["gains"].erase("Kv");
  EXPECT_TRUE(refused_naming(j, "controller.gains.Kv", "missing"));
  j = default_json(TaskKind::sphere, "passive_pid");
  j["controller"]["gains"].erase("Lambda");
  EXPECT_TRUE(refused_naming(j, "controller.gains.Lambda", "missing"));
  // A gain of the other law is a mistake, not silently ignored.
  j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["gains"]["K_D"] = {1, 2, 3};
  EXPECT_TRUE(refused_naming(j, "controller.gains.K_D", "unknown key"));
  // Other controller types: any of the four diagonals, force gains still required.
  j = default_json(TaskKind::planar, "dnl_pid");
  j["controller"]["type"] = "stiffness";
  j["controller"]["gains"]["K_D"] = {1, 2, 3};
  EXPECT_EQ(error_of(j), "");
  j["controller"]["gains"].erase("F_desired_N");
  EXPECT_TRUE(refused_naming(j, "controller.gains.F_desired_N", "missing"));
}

TEST(ScenarioLoader, ContactLawAndFrictionCompensation) {
  for (const char* key : {"environment.contact", "controller.friction_compensation"})
    EXPECT_TRUE(refused_naming(without(default_json(TaskKind::planar), key), key, "missing"));
  const std::vector<BadValue> bad_values = {
      {.key = "environment.contact",
       .value = "sticky",
       .what = "expected \"unilateral\" or \"bilateral\""},
      {.key = "controller.friction_compensation", .value = 1, .what = "expected true or false"},
      {.key = "controller.pseudo_inverse",
       .value = "moore",
       .what = "expected \"euclidean\" or \"inertia_weighted\""},
  };
  for (const BadValue& b : bad_values) EXPECT_TRUE(refused(b)) << b.key;
  json j = default_json(TaskKind::planar);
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
  const std::vector<BadValue> bad_values = {
      {.key = "name", .value = 3, .what = "expected a string"},
      {.key = "task.centre_x_m", .value = "0.7", .what = "expected a number"},
      {.key = "controller.gains.Kp", .value = 25000, .what = "expected an array of 3"},
      // The sphere task has 6 coordinates.
      {.key = "controller.gains.Kp",
       .value = {1, 2, 3},
       .what = "expected an array of 6",
       .kind = TaskKind::sphere},
      {.key = "task.sphere_centre_0_m",
       .value = {0.4, 0.6},
       .what = "expected an array of 3",
       .kind = TaskKind::sphere},
      {.key = "environment.k_e.steps", .value = 3000, .what = "expected an array"},
      {.key = "environment", .value = json::array(), .what = "expected an object"},
  };
  for (const BadValue& b : bad_values) EXPECT_TRUE(refused(b)) << b.key;
  json j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "random_box"}, {"percent", 10}, {"seed", -1}};
  EXPECT_TRUE(refused_naming(j, "model_error.seed", "non-negative integer"));
  j["model_error"]["seed"] = 1.5;
  EXPECT_TRUE(refused_naming(j, "model_error.seed", "non-negative integer"));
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
    EXPECT_TRUE(refused_naming(j, "simulation", "more than max_steps")) << k;
  }
  json j = default_json(TaskKind::planar);
  j["simulation"]["integrator"] = "dopri5";
  j["simulation"]["max_step_s"] = 1e-300;
  EXPECT_TRUE(refused_naming(j, "simulation", "more than max_steps"));
  j = default_json(TaskKind::planar);
  j["simulation"]["end_time_s"] = 1e5;
  EXPECT_TRUE(refused_naming(j, "simulation", "more than max_steps"));
  j = default_json(TaskKind::planar);
  j["simulation"]["log_interval_s"] = 1e-7;
  j["simulation"]["max_steps"] = 1'000'000'000'000;
  EXPECT_TRUE(refused_naming(j, "simulation", "more than max_trace_samples"));
  j["simulation"]["max_trace_samples"] = 1'000'000'000;
  EXPECT_EQ(error_of(j), "");
  const Scenario raised = parse_scenario(j.dump(), "raised.json");
  EXPECT_EQ(raised.simulation.max_trace_samples, 1'000'000'000);
  // Written back only when not the default, so that the round trip keeps them.
  EXPECT_EQ(scenario_difference(parse_scenario(scenario_to_json(raised), "again.json"), raised),
            "");
  j["simulation"]["max_steps"] = 0;
  EXPECT_TRUE(refused_naming(j, "simulation.max_steps", "expected an integer in [1,"));
  j["simulation"]["max_steps"] = 1e13;
  EXPECT_TRUE(refused_naming(j, "simulation.max_steps", "integer"));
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
  EXPECT_TRUE(refused_naming(j, "environment.k_e.steps", "expected at most 1000 steps, got 1001"));
  steps.erase(steps.size() - 1);
  j["environment"]["k_e"]["steps"] = steps;
  EXPECT_EQ(error_of(j), "");
  for (const char* k : {"free_duration_s", "sliding_duration_s", "contact_dwell_s"}) {
    j = default_json(TaskKind::planar);
    j["task"][k] = 1000.001;
    EXPECT_TRUE(refused_naming(j, std::string("task.") + k, "expected a number in"));
  }
  for (const char* k : {"approach_duration_s", "path_duration_s"}) {
    j = default_json(TaskKind::sphere);
    j["task"][k] = 1e5;
    EXPECT_TRUE(refused_naming(j, std::string("task.") + k, "expected a number in"));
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
  EXPECT_TRUE(refused_naming(j, "controller.contact_entry.approach_speed_m_s",
                             "the contact would never happen"));
  j["controller"]["contact_entry"]["approach_speed_m_s"] = 0.004;
  EXPECT_EQ(error_of(j), "");
  j["controller"]["contact_entry"]["force_ramp_s"] = 1e4;
  EXPECT_TRUE(
      refused_naming(j, "controller.contact_entry.force_ramp_s", "F^d would never be reached"));
}

TEST(ScenarioLoader, OutOfRange) {
  const std::vector<BadValue> bad_values = {
      {.key = "task.radius_m", .value = -0.1, .what = "expected a number in [0, 5]"},
      {.key = "task.radius_m", .value = 100, .what = "expected a number in [0, 5]"},  // mm
      {.key = "simulation.step_s", .value = 0, .what = "positive"},
      {.key = "task.u_start_deg",
       .value = 200,
       .what = "expected a number in [0, 180]",
       .kind = TaskKind::sphere},
  };
  for (const BadValue& b : bad_values) EXPECT_TRUE(refused(b)) << b.key;
  json j = default_json(TaskKind::planar);
  j["controller"]["gains"]["Kp"][1] = 0;
  EXPECT_TRUE(refused_naming(j, "controller.gains.Kp[1]", "positive"));
  j = default_json(TaskKind::planar);
  j["model_error"] = {{"kind", "scaled"}, {"percent", -100}};
  EXPECT_TRUE(refused_naming(j, "model_error.percent", "expected a number in [-99"));
  j = default_json(TaskKind::planar);
  j["environment"]["k_e"]["steps"] = {{{"time_s", 7.0}, {"stiffness_N_m", 3000}},
                                      {{"time_s", 5.0}, {"stiffness_N_m", 2000}}};
  EXPECT_TRUE(refused_naming(j, "environment.k_e.steps[1].time_s", "after the previous step"));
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
  EXPECT_TRUE(
      refused_naming(j, "controller.type",
                     "expected a string without control characters, got \"dnl\\x0afake line\""));
  EXPECT_EQ(error_of(j).find('\n'), std::string::npos) << error_of(j);
  j = default_json(TaskKind::planar);
  j["format"] = std::string("puma560-scenario/1\0x", 20);
  EXPECT_TRUE(refused_naming(j, "format", "got \"puma560-scenario/1\\x00x\""));
}

TEST(ScenarioLoader, UnknownEnumStrings) {
  const std::vector<BadValue> bad_values = {
      {.key = "format", .value = "puma560-scenario/2", .what = "expected \"puma560-scenario/1\""},
      {.key = "model_error.kind",
       .value = "scale",
       .what = "expected \"none\", \"scaled\" or \"random_box\", got \"scale\""},
      {.key = "task.kind", .value = "cylinder", .what = "expected \"planar\" or \"sphere\""},
      {.key = "simulation.integrator", .value = "euler", .what = "expected \"rk4\" or \"dopri5\""},
      {.key = "simulation.controller_sample_period_s",
       .value = "sampled",
       .what = "\"continuous\""},
  };
  for (const BadValue& b : bad_values) EXPECT_TRUE(refused(b)) << b.key;
}

TEST(ScenarioLoader, UnknownKeysAreRejected) {
  const std::vector<BadValue> bad_values = {
      {.key = "tool_lenght_m", .value = 0.1, .what = "unknown key"},
      {.key = "task.plane_angle_rad", .value = 0.3, .what = "unknown key"},  // takes degrees
      {.key = "task.tool_length_m", .value = 0.1, .what = "unknown key"},    // top level only
      {.key = "environment.disturbance.amplitude", .value = 5, .what = "unknown key"},
      // Model error of kind none takes no percent.
      {.key = "model_error.percent", .value = 10, .what = "unknown key"},
      {.key = "simulation.t_end", .value = 3, .what = "unknown key"},
  };
  for (const BadValue& b : bad_values) EXPECT_TRUE(refused(b)) << b.key;
}

TEST(ScenarioLoader, ModelPathIsOptional) {
  json j = default_json(TaskKind::planar);
  EXPECT_FALSE(parse_scenario(j.dump(), "x").model_path.has_value());
  j["model"] = "";
  EXPECT_TRUE(refused_naming(j, "model", "non-empty"));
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
  EXPECT_TRUE(
      refused_naming(j, "controller.contact_entry.rule", "expected \"clock\" or \"sensed_touch\""));
  j["controller"]["contact_entry"] = {{"rule", "sensed_touch"}, {"force_ramp_s", 0.2}};
  EXPECT_TRUE(refused_naming(j, "controller.contact_entry.approach_speed_m_s", "missing"));
  j["controller"]["contact_entry"] = {
      {"rule", "clock"}, {"force_ramp_s", 0.2}, {"approach_speed_m_s", 0.004}};
  EXPECT_TRUE(refused_naming(j, "controller.contact_entry.approach_speed_m_s", "unknown key"));
  j["controller"]["contact_entry"] = {{"rule", "clock"}, {"force_ramp_s", -1.0}};
  EXPECT_TRUE(refused_naming(j, "controller.contact_entry.force_ramp_s", "in [0"));
  j = default_json(TaskKind::planar);
  j["controller"]["passive_damping"] = "everywhere";
  EXPECT_TRUE(refused_naming(j, "controller.passive_damping",
                             "expected \"joint\" or \"position_directions\""));
  j = default_json(TaskKind::planar);
  j["environment"]["dynamics"] = "jelly";
  EXPECT_TRUE(refused_naming(j, "environment.dynamics", "rigid_surface"));
  j = default_json(TaskKind::planar);
  j["environment"]["sensor"] = "telepathy";
  EXPECT_TRUE(refused_naming(j, "environment.sensor", "interaction_force"));
  j = default_json(TaskKind::planar);
  j["environment"]["disturbance"]["applied_to"] = "robot";
  EXPECT_TRUE(refused_naming(j, "environment.disturbance.applied_to", "measured_force"));
  j = default_json(TaskKind::planar);
  j["environment"]["standoff_m"] = 0.5;
  EXPECT_TRUE(refused_naming(j, "environment.standoff_m", "in [0, 0.1]"));
  j = default_json(TaskKind::planar);
  j["environment"]["dynamics"] = "rigid_surface";
  j["environment"]["sensor"] = "interaction_force";
  EXPECT_TRUE(refused_naming(j, "environment", "a rigid surface has no environment"));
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
  // (error_message: "" when make_experiment accepts it)
  const std::string unreachable =
      testing::error_message<ScenarioError>([&] { (void)make_experiment(s); });
  EXPECT_EQ(unreachable.rfind("dir/far.json: the task is not reachable", 0), 0u) << unreachable;
  j = default_json(TaskKind::planar);
  j["model"] = "no_such_model.json";
  s = parse_scenario(j.dump(), "dir/m.json");
  EXPECT_EQ(testing::error_message<ModelError>([&] { (void)make_experiment(s, "base"); }),
            "dir/m.json: key 'model': base/no_such_model.json: cannot open the model data "
            "file: No such file or directory");
  j = default_json(TaskKind::planar);
  j["controller"]["type"] = "stiffness";
  s = parse_scenario(j.dump(), "dir/other.json");
  const std::string unknown_type =
      testing::error_message<ScenarioError>([&] { (void)make_experiment(s); });
  EXPECT_EQ(unknown_type.rfind("dir/other.json: key 'controller.type'", 0), 0u) << unknown_type;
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
