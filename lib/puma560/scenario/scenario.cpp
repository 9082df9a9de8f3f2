#include "puma560/scenario/scenario.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

#include "puma560/io/data_file.hpp"
#include "puma560/io/json_reader.hpp"
#include "puma560/io/strict_json.hpp"
#include "puma560/output/number_format.hpp"

namespace puma {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Plausibility bounds: wide enough for any experiment, tight enough to catch unit slips.
constexpr double kMaxLength_m = 5.0;
constexpr double kMaxTime_s = 1e5;
constexpr double kMaxGain = 1e9;
constexpr double kMaxForce_N = 1e5;
constexpr double kMaxAngle_deg = 720.0;
// A task phase lasts at most this long: the load-time reachability check samples the path
// every 10 ms (about 1.3 s of checking per 1000 s of task), and the thesis' phases last
// seconds.
constexpr double kMaxTaskDuration_s = 1000.0;
// At most this many stiffness steps: each is a breakpoint the integrator lands on and a term
// the environment scans (the thesis has one or two).
constexpr std::size_t kMaxStiffnessSteps = 1000;

using Reader = io::JsonReader<ScenarioError>;

ModelErrorSpec read_model_error(const Reader& r, const json& root) {
  const std::string key = "model_error";
  const json& j = r.child(root, "", key);
  r.object(j, key);
  const std::string kind = r.text(j, key, "kind");
  ModelErrorSpec m;
  if (kind == "none") {
    r.only(j, key, {"kind"});
    m.kind = ModelErrorKind::none;
  } else if (kind == "scaled") {
    r.only(j, key, {"kind", "percent"});
    m.kind = ModelErrorKind::scaled;
    m.percent = r.number(j, key, "percent", -99.0, 1000.0);
  } else if (kind == "random_box") {
    r.only(j, key, {"kind", "percent", "seed"});
    m.kind = ModelErrorKind::random_box;
    m.percent = r.number(j, key, "percent", 0.0, 99.0);
    m.seed = r.unsigned_integer(j, key, "seed");
  } else {
    r.fail(key + ".kind", "expected \"none\", \"scaled\" or \"random_box\", got \"" + kind + "\"");
  }
  return m;
}

// One of `names` (the enum values in order) at parent.name.
template <class Enum, std::size_t N>
Enum read_choice(const Reader& r, const json& parent, const std::string& parent_key,
                 const std::string& name, const std::array<std::string_view, N>& names) {
  const std::string v = r.text(parent, parent_key, name);
  for (std::size_t i = 0; i < N; ++i)
    if (v == names[i]) return static_cast<Enum>(i);
  std::string list;
  for (std::size_t i = 0; i < N; ++i)
    list += (i == 0 ? "" : (i + 1 == N ? " or " : ", ")) + ("\"" + std::string(names[i]) + "\"");
  r.fail(parent_key + "." + name, "expected " + list + ", got \"" + v + "\"");
  return static_cast<Enum>(0);
}

constexpr std::array<std::string_view, 2> kContactEntryNames{"clock", "sensed_touch"};
constexpr std::array<std::string_view, 2> kPassiveDampingNames{"joint", "position_directions"};
constexpr std::array<std::string_view, 2> kDynamicsNames{"mass_damper_spring", "rigid_surface"};
constexpr std::array<std::string_view, 2> kSensorNames{"penetration", "interaction_force"};
constexpr std::array<std::string_view, 2> kDisturbanceInputNames{"environment", "measured_force"};
constexpr std::array<std::string_view, 2> kPseudoInverseNames{"euclidean", "inertia_weighted"};
constexpr std::array<std::string_view, 2> kContactLawNames{"unilateral", "bilateral"};
// The JSON spelling of Integrator::dormand_prince is its usual short name.
constexpr std::array<std::string_view, 2> kIntegratorNames{"rk4", "dopri5"};

ContactTransition read_contact_entry(const Reader& r, const json& parent,
                                     const std::string& parent_key) {
  const std::string key = parent_key + ".contact_entry";
  const json& j = r.child(parent, parent_key, "contact_entry");
  r.object(j, key);
  ContactTransition c;
  c.rule = read_choice<ContactEntry>(r, j, key, "rule", kContactEntryNames);
  if (c.rule == ContactEntry::clock) {
    r.only(j, key, {"rule", "force_ramp_s"});
  } else {
    r.only(j, key, {"rule", "approach_speed_m_s", "touch_window_s", "force_ramp_s"});
    c.approach_speed_m_s = r.positive(j, key, "approach_speed_m_s", 1.0);
    c.touch_window_s = r.number(j, key, "touch_window_s", 0.0, kMaxTime_s);
  }
  c.force_ramp_s = r.number(j, key, "force_ramp_s", 0.0, kMaxTime_s);
  return c;
}

ControllerSpec read_controller(const Reader& r, const json& root, int n) {
  const std::string key = "controller";
  const json& j = r.child(root, "", key);
  r.only(j, key,
         {"type", "friction_compensation", "pseudo_inverse", "contact_entry", "passive_damping",
          "gains"});
  ControllerSpec c;
  c.type = r.text(j, key, "type");
  if (c.type.empty()) r.fail(key + ".type", "expected a controller name, got an empty string");
  c.friction_compensation = r.boolean(j, key, "friction_compensation");
  c.pseudo_inverse = read_choice<PseudoInverse>(r, j, key, "pseudo_inverse", kPseudoInverseNames);
  if (j.contains("contact_entry")) c.contact_entry = read_contact_entry(r, j, key);
  if (j.contains("passive_damping"))
    c.passive_damping =
        read_choice<PassiveDamping>(r, j, key, "passive_damping", kPassiveDampingNames);
  const std::string gk = key + ".gains";
  const json& g = r.child(j, key, "gains");
  const bool dnl = c.type == "dnl_pid";
  const bool passive = c.type == "passive_pid";
  if (dnl)
    r.only(g, gk, {"Kp", "Kv", "K_f", "K_fv", "K_fi", "F_desired_N"});
  else if (passive)
    r.only(g, gk, {"Lambda", "K_D", "K_f", "K_fv", "K_fi", "F_desired_N"});
  else
    r.only(g, gk, {"Kp", "Kv", "Lambda", "K_D", "K_f", "K_fv", "K_fi", "F_desired_N"});
  auto diag = [&](const char* name, bool required) -> std::vector<double> {
    if (!required && !g.contains(name)) return {};
    return r.diagonal(g, gk, name, n, kMaxGain);
  };
  c.gains.Kp = diag("Kp", dnl);
  c.gains.Kv = diag("Kv", dnl);
  c.gains.Lambda = diag("Lambda", passive);
  c.gains.K_D = diag("K_D", passive);
  c.gains.K_f = r.number(g, gk, "K_f", 0.0, kMaxGain);
  c.gains.K_fv = r.number(g, gk, "K_fv", 0.0, kMaxGain);
  c.gains.K_fi = r.number(g, gk, "K_fi", 0.0, kMaxGain);
  c.gains.F_desired_N = r.number(g, gk, "F_desired_N", 0.0, kMaxForce_N);
  return c;
}

double deg(const Reader& r, const json& j, const std::string& key, const std::string& name,
           double lo_deg = -kMaxAngle_deg, double hi_deg = kMaxAngle_deg) {
  return r.number(j, key, name, lo_deg, hi_deg) * kDegToRad;
}

PlanarTaskParameters read_planar(const Reader& r, const json& j, const std::string& key) {
  r.only(j, key,
         {"kind", "centre_x_m", "centre_z_m", "radius_m", "plane_angle_deg", "free_duration_s",
          "free_acceleration_time_s", "contact_dwell_s", "sliding_duration_s",
          "sliding_acceleration_time_s", "sliding_end_r_m"});
  PlanarTaskParameters p;
  p.centre_x_m = r.number(j, key, "centre_x_m", -kMaxLength_m, kMaxLength_m);
  p.centre_z_m = r.number(j, key, "centre_z_m", -kMaxLength_m, kMaxLength_m);
  p.radius_m = r.positive(j, key, "radius_m", kMaxLength_m);
  p.plane_angle_rad = deg(r, j, key, "plane_angle_deg", -180.0, 180.0);
  p.free_duration_s = r.positive(j, key, "free_duration_s", kMaxTaskDuration_s);
  p.free_acceleration_time_s = r.positive(j, key, "free_acceleration_time_s", kMaxTaskDuration_s);
  p.contact_dwell_s = r.number(j, key, "contact_dwell_s", 0.0, kMaxTaskDuration_s);
  p.sliding_duration_s = r.positive(j, key, "sliding_duration_s", kMaxTaskDuration_s);
  p.sliding_acceleration_time_s =
      r.positive(j, key, "sliding_acceleration_time_s", kMaxTaskDuration_s);
  p.sliding_end_r_m = r.number(j, key, "sliding_end_r_m", -kMaxLength_m, kMaxLength_m);
  return p;
}

SphereTaskParameters read_sphere(const Reader& r, const json& j, const std::string& key) {
  r.only(
      j, key,
      {"kind", "sphere_centre_0_m", "sphere_radius_m", "approach_start_0_m",
       "approach_start_orientation_zyz_deg", "approach_duration_s", "approach_acceleration_time_s",
       "contact_dwell_s", "u_start_deg", "u_end_deg", "v_start_deg", "v_end_deg", "path_duration_s",
       "path_acceleration_time_s", "euler_margin_deg"});
  SphereTaskParameters p;
  p.sphere_centre_0_m = r.vector3(j, key, "sphere_centre_0_m", -kMaxLength_m, kMaxLength_m);
  p.sphere_radius_m = r.positive(j, key, "sphere_radius_m", kMaxLength_m);
  p.approach_start_0_m = r.vector3(j, key, "approach_start_0_m", -kMaxLength_m, kMaxLength_m);
  const Eigen::Vector3d e =
      r.vector3(j, key, "approach_start_orientation_zyz_deg", -kMaxAngle_deg, kMaxAngle_deg) *
      kDegToRad;
  p.approach_start_orientation = EulerZyz{e[0], e[1], e[2]};
  p.approach_duration_s = r.positive(j, key, "approach_duration_s", kMaxTaskDuration_s);
  p.approach_acceleration_time_s =
      r.positive(j, key, "approach_acceleration_time_s", kMaxTaskDuration_s);
  p.contact_dwell_s = r.number(j, key, "contact_dwell_s", 0.0, kMaxTaskDuration_s);
  p.u_start_rad = deg(r, j, key, "u_start_deg", 0.0, 180.0);
  p.u_end_rad = deg(r, j, key, "u_end_deg", 0.0, 180.0);
  p.v_start_rad = deg(r, j, key, "v_start_deg");
  p.v_end_rad = deg(r, j, key, "v_end_deg");
  p.path_duration_s = r.positive(j, key, "path_duration_s", kMaxTaskDuration_s);
  p.path_acceleration_time_s = r.positive(j, key, "path_acceleration_time_s", kMaxTaskDuration_s);
  p.euler_margin_rad = deg(r, j, key, "euler_margin_deg", 0.0, 90.0);
  return p;
}

EnvironmentParameters read_environment(const Reader& r, const json& root) {
  const std::string key = "environment";
  const json& j = r.child(root, "", key);
  r.only(
      j, key,
      {"contact", "dynamics", "sensor", "M_e_kg", "B_e_N_s_m", "k_e", "disturbance", "standoff_m"});
  EnvironmentParameters env;
  if (j.contains("dynamics"))
    env.dynamics = read_choice<EnvironmentDynamics>(r, j, key, "dynamics", kDynamicsNames);
  if (j.contains("sensor"))
    env.sensor = read_choice<ForceSensor>(r, j, key, "sensor", kSensorNames);
  if (j.contains("standoff_m")) env.standoff_m = r.number(j, key, "standoff_m", 0.0, 0.1);
  env.contact = read_choice<ContactLaw>(r, j, key, "contact", kContactLawNames);
  env.mass_kg = r.number(j, key, "M_e_kg", 0.0, 1e4);
  env.damping_N_s_m = r.number(j, key, "B_e_N_s_m", 0.0, 1e7);
  const std::string kk = key + ".k_e";
  const json& k = r.child(j, key, "k_e");
  r.only(k, kk, {"initial_N_m", "steps"});
  env.stiffness.initial_N_m = r.positive(k, kk, "initial_N_m", 1e9);
  const std::string sk = kk + ".steps";
  const json& steps = r.child(k, kk, "steps");
  if (!steps.is_array()) r.fail(sk, "expected an array of {\"time_s\", \"stiffness_N_m\"} objects");
  if (steps.size() > kMaxStiffnessSteps)
    r.fail(sk, "expected at most " + std::to_string(kMaxStiffnessSteps) + " steps, got " +
                   std::to_string(steps.size()));
  env.stiffness.steps.clear();
  double previous = -kInf;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string ik = sk + "[" + std::to_string(i) + "]";
    r.only(steps[i], ik, {"time_s", "stiffness_N_m"});
    StiffnessSchedule::Step s;
    s.time_s = r.number(steps[i], ik, "time_s", 0.0, kMaxTime_s);
    s.stiffness_N_m = r.positive(steps[i], ik, "stiffness_N_m", 1e9);
    if (!(s.time_s > previous))
      r.fail(ik + ".time_s",
             "expected a time after the previous step's " + significant(previous, 10) + " s");
    previous = s.time_s;
    env.stiffness.steps.push_back(s);
  }
  const std::string dk = key + ".disturbance";
  const json& d = r.child(j, key, "disturbance");
  r.only(d, dk, {"start_s", "duration_s", "amplitude_N", "applied_to"});
  if (d.contains("applied_to"))
    env.disturbance_input =
        read_choice<DisturbanceInput>(r, d, dk, "applied_to", kDisturbanceInputNames);
  env.disturbance.start_s = r.number(d, dk, "start_s", 0.0, kMaxTime_s);
  env.disturbance.duration_s = r.number(d, dk, "duration_s", 0.0, kMaxTime_s);
  env.disturbance.amplitude_N = r.number(d, dk, "amplitude_N", -kMaxForce_N, kMaxForce_N);
  try {
    validate(env);
  } catch (const std::invalid_argument& e) {
    r.fail(key, e.what());
  }
  return env;
}

SimulationOptions read_simulation(const Reader& r, const json& root) {
  const std::string key = "simulation";
  const json& j = r.child(root, "", key);
  r.only(j, key,
         {"integrator", "step_s", "max_step_s", "absolute_tolerance", "relative_tolerance",
          "end_time_s", "controller_sample_period_s", "log_interval_s", "max_joint_speed_rad_s",
          "max_penetration_m", "event_time_tolerance_s", "max_steps", "max_trace_samples"});
  SimulationOptions o;
  o.integrator = read_choice<Integrator>(r, j, key, "integrator", kIntegratorNames);
  o.step_s = r.positive(j, key, "step_s", 1.0);
  o.max_step_s = r.positive(j, key, "max_step_s", 10.0);
  o.absolute_tolerance = r.positive(j, key, "absolute_tolerance", 1.0);
  o.relative_tolerance = r.positive(j, key, "relative_tolerance", 1.0);
  o.end_time_s = r.positive(j, key, "end_time_s", kMaxTime_s);
  const json& sp = r.child(j, key, "controller_sample_period_s");
  if (sp.is_string()) {
    if (sp.get<std::string>() != "continuous")
      r.fail(key + ".controller_sample_period_s",
             "expected a positive number or \"continuous\", got \"" +
                 puma::printable(sp.get<std::string>()) + "\"");
    o.controller_timing = ControllerTiming::continuous;
  } else {
    o.controller_timing = ControllerTiming::sampled;
    o.sample_period_s = r.number_value(sp, key + ".controller_sample_period_s", 0.0, 10.0);
    if (!(o.sample_period_s > 0))
      r.fail(key + ".controller_sample_period_s", "expected a positive number or \"continuous\"");
  }
  o.log_interval_s = r.positive(j, key, "log_interval_s", kMaxTime_s);
  o.max_joint_speed_rad_s = r.positive(j, key, "max_joint_speed_rad_s", 1e6);
  o.max_penetration_m = r.positive(j, key, "max_penetration_m", kMaxLength_m);
  o.event_time_tolerance_s = r.positive(j, key, "event_time_tolerance_s", 1.0);
  // The work and memory limits (optional; SimulationOptions has the defaults). They are
  // themselves bounded: 1e12 steps is days of computing, 1e9 samples hundreds of GB.
  const auto limit = [&](const char* name, long& out, std::uint64_t lo, std::uint64_t hi) {
    if (!j.contains(name)) return;
    const std::uint64_t v = r.unsigned_integer(j, key, name);
    if (v < lo || v > hi)
      r.fail(key + "." + name, "expected an integer in [" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "], got " + std::to_string(v));
    out = static_cast<long>(v);
  };
  limit("max_steps", o.max_steps, 1, 1'000'000'000'000);
  limit("max_trace_samples", o.max_trace_samples, 2, 1'000'000'000);
  try {
    validate(o);
  } catch (const std::invalid_argument& e) {
    r.fail(key, e.what());
  }
  return o;
}

ojson array3(const Eigen::Vector3d& v, double scale = 1.0) {
  return ojson::array({v[0] * scale, v[1] * scale, v[2] * scale});
}

}  // namespace

// Keys that are each in range but together make the thesis' contact phase never happen: a
// guarded move too slow to cross the standoff, or a force ramp longer than the contact phase.
// Such a run would complete with no contact (or no full F^d) and look like a result.
void check_the_planned_contact_can_happen(const Reader& r, const Scenario& s) {
  const double T1 = s.task_kind() == TaskKind::planar
                        ? std::get<PlanarTaskParameters>(s.task).free_duration_s
                        : std::get<SphereTaskParameters>(s.task).approach_duration_s;
  const double contact_phase_s = s.simulation.end_time_s - T1;
  if (!(contact_phase_s > 0)) return;  // a free-motion run: nothing to reach
  const ContactTransition& ce = s.controller.contact_entry;
  const double standoff_m = s.environment.standoff_m;
  if (ce.rule == ContactEntry::sensed_touch && standoff_m > 0) {
    // The guarded move's desired point: s = v (t - T1 - 0.025 s) once its 0.05 s smooth
    // start is over (hybrid_controller.cpp, add_guarded_move).
    const double crossing_s = standoff_m / ce.approach_speed_m_s + 0.025;
    if (!(crossing_s < contact_phase_s))
      r.fail("controller.contact_entry.approach_speed_m_s",
             "at " + significant(ce.approach_speed_m_s, 10) + " m/s the guarded move needs " +
                 significant(crossing_s, 10) +
                 " s to cross environment.standoff_m = " + significant(standoff_m, 10) +
                 " m, longer than the " + significant(contact_phase_s, 10) +
                 " s from the planned contact to simulation.end_time_s: the contact would "
                 "never happen");
  }
  if (!(ce.force_ramp_s < contact_phase_s))
    r.fail("controller.contact_entry.force_ramp_s",
           "a ramp of " + significant(ce.force_ramp_s, 10) + " s does not end within the " +
               significant(contact_phase_s, 10) +
               " s from the planned contact to simulation.end_time_s: F^d would never be reached");
}

Scenario parse_scenario(std::string_view text, std::string_view origin) {
  const Reader r{std::string(origin)};
  const json root = io::parse_strict_json<ScenarioError>(text, std::string(origin));
  if (!root.is_object()) r.fail("(top level)", "expected a JSON object");
  r.only(root, "",
         {"format", "name", "description", "model", "tool_length_m", "model_error", "controller",
          "task", "environment", "simulation"});
  const std::string format = r.text(root, "", "format");
  if (format != kScenarioFormat)
    r.fail("format", "expected \"" + std::string(kScenarioFormat) + "\", got \"" + format + "\"");
  Scenario s;
  s.origin = std::string(origin);
  s.name = r.text(root, "", "name");
  if (s.name.empty()) r.fail("name", "expected a non-empty string");
  s.description = r.text(root, "", "description");
  if (root.contains("model")) {
    s.model_path = r.text(root, "", "model");
    if (s.model_path->empty())
      r.fail("model", "expected a non-empty path (omit the key for the embedded model)");
  }
  s.tool_length_m = r.number(root, "", "tool_length_m", 0.0, kMaxLength_m);
  s.model_error = read_model_error(r, root);

  // The task first: it fixes the dimension of the gain diagonals.
  const json& t = r.child(root, "", "task");
  r.object(t, "task");
  const std::string kind = r.text(t, "task", "kind");
  try {
    if (kind == "planar") {
      PlanarTaskParameters p = read_planar(r, t, "task");
      p.tool_length_m = s.tool_length_m;
      validate(p);
      s.task = p;
    } else if (kind == "sphere") {
      SphereTaskParameters p = read_sphere(r, t, "task");
      p.tool_length_m = s.tool_length_m;
      validate(p);
      s.task = p;
    } else {
      r.fail("task.kind", "expected \"planar\" or \"sphere\", got \"" + kind + "\"");
    }
  } catch (const std::invalid_argument& e) {
    r.fail("task", e.what());
  }
  s.controller = read_controller(r, root, s.task_dimension());
  s.environment = read_environment(r, root);
  s.simulation = read_simulation(r, root);
  check_the_planned_contact_can_happen(r, s);
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario(
      io::read_data_file<ScenarioError>(path, io::kMaxDataFileBytes, "scenario file"), path);
}

std::string scenario_to_json(const Scenario& s) {
  ojson root;
  root["format"] = std::string(kScenarioFormat);
  root["name"] = s.name;
  root["description"] = s.description;
  if (s.model_path) root["model"] = *s.model_path;
  root["tool_length_m"] = s.tool_length_m;

  ojson me;
  switch (s.model_error.kind) {
    case ModelErrorKind::none: me["kind"] = "none"; break;
    case ModelErrorKind::scaled:
      me["kind"] = "scaled";
      me["percent"] = s.model_error.percent;
      break;
    case ModelErrorKind::random_box:
      me["kind"] = "random_box";
      me["percent"] = s.model_error.percent;
      me["seed"] = s.model_error.seed;
      break;
  }
  root["model_error"] = me;

  ojson c;
  c["type"] = s.controller.type;
  c["friction_compensation"] = s.controller.friction_compensation;
  c["pseudo_inverse"] =
      std::string(kPseudoInverseNames[static_cast<std::size_t>(s.controller.pseudo_inverse)]);
  const ContactTransition& ce = s.controller.contact_entry;
  ojson entry;
  entry["rule"] = std::string(kContactEntryNames[static_cast<std::size_t>(ce.rule)]);
  if (ce.rule == ContactEntry::sensed_touch) {
    entry["approach_speed_m_s"] = ce.approach_speed_m_s;
    entry["touch_window_s"] = ce.touch_window_s;
  }
  entry["force_ramp_s"] = ce.force_ramp_s;
  c["contact_entry"] = entry;
  c["passive_damping"] =
      std::string(kPassiveDampingNames[static_cast<std::size_t>(s.controller.passive_damping)]);
  ojson g = ojson::object();
  const auto& gs = s.controller.gains;
  if (!gs.Kp.empty()) g["Kp"] = gs.Kp;
  if (!gs.Kv.empty()) g["Kv"] = gs.Kv;
  if (!gs.Lambda.empty()) g["Lambda"] = gs.Lambda;
  if (!gs.K_D.empty()) g["K_D"] = gs.K_D;
  g["K_f"] = gs.K_f;
  g["K_fv"] = gs.K_fv;
  g["K_fi"] = gs.K_fi;
  g["F_desired_N"] = gs.F_desired_N;
  c["gains"] = g;
  root["controller"] = c;

  ojson t;
  if (s.task_kind() == TaskKind::planar) {
    const auto& p = std::get<PlanarTaskParameters>(s.task);
    t["kind"] = "planar";
    t["centre_x_m"] = p.centre_x_m;
    t["centre_z_m"] = p.centre_z_m;
    t["radius_m"] = p.radius_m;
    t["plane_angle_deg"] = p.plane_angle_rad * kRadToDeg;
    t["free_duration_s"] = p.free_duration_s;
    t["free_acceleration_time_s"] = p.free_acceleration_time_s;
    t["contact_dwell_s"] = p.contact_dwell_s;
    t["sliding_duration_s"] = p.sliding_duration_s;
    t["sliding_acceleration_time_s"] = p.sliding_acceleration_time_s;
    t["sliding_end_r_m"] = p.sliding_end_r_m;
  } else {
    const auto& p = std::get<SphereTaskParameters>(s.task);
    t["kind"] = "sphere";
    t["sphere_centre_0_m"] = array3(p.sphere_centre_0_m);
    t["sphere_radius_m"] = p.sphere_radius_m;
    t["approach_start_0_m"] = array3(p.approach_start_0_m);
    t["approach_start_orientation_zyz_deg"] =
        array3(Eigen::Vector3d(p.approach_start_orientation.alpha_rad,
                               p.approach_start_orientation.beta_rad,
                               p.approach_start_orientation.gamma_rad),
               kRadToDeg);
    t["approach_duration_s"] = p.approach_duration_s;
    t["approach_acceleration_time_s"] = p.approach_acceleration_time_s;
    t["contact_dwell_s"] = p.contact_dwell_s;
    t["u_start_deg"] = p.u_start_rad * kRadToDeg;
    t["u_end_deg"] = p.u_end_rad * kRadToDeg;
    t["v_start_deg"] = p.v_start_rad * kRadToDeg;
    t["v_end_deg"] = p.v_end_rad * kRadToDeg;
    t["path_duration_s"] = p.path_duration_s;
    t["path_acceleration_time_s"] = p.path_acceleration_time_s;
    t["euler_margin_deg"] = p.euler_margin_rad * kRadToDeg;
  }
  root["task"] = t;

  ojson e;
  e["contact"] = std::string(kContactLawNames[static_cast<std::size_t>(s.environment.contact)]);
  e["dynamics"] = std::string(kDynamicsNames[static_cast<std::size_t>(s.environment.dynamics)]);
  e["sensor"] = std::string(kSensorNames[static_cast<std::size_t>(s.environment.sensor)]);
  e["M_e_kg"] = s.environment.mass_kg;
  e["B_e_N_s_m"] = s.environment.damping_N_s_m;
  ojson steps = ojson::array();
  for (const auto& st : s.environment.stiffness.steps)
    steps.push_back(ojson{{"time_s", st.time_s}, {"stiffness_N_m", st.stiffness_N_m}});
  e["k_e"] = ojson{{"initial_N_m", s.environment.stiffness.initial_N_m}, {"steps", steps}};
  e["disturbance"] = ojson{
      {"start_s", s.environment.disturbance.start_s},
      {"duration_s", s.environment.disturbance.duration_s},
      {"amplitude_N", s.environment.disturbance.amplitude_N},
      {"applied_to",
       std::string(
           kDisturbanceInputNames[static_cast<std::size_t>(s.environment.disturbance_input)])}};
  e["standoff_m"] = s.environment.standoff_m;
  root["environment"] = e;

  const auto& o = s.simulation;
  ojson sim;
  sim["integrator"] = std::string(kIntegratorNames[static_cast<std::size_t>(o.integrator)]);
  sim["step_s"] = o.step_s;
  sim["max_step_s"] = o.max_step_s;
  sim["absolute_tolerance"] = o.absolute_tolerance;
  sim["relative_tolerance"] = o.relative_tolerance;
  sim["end_time_s"] = o.end_time_s;
  if (o.controller_timing == ControllerTiming::continuous)
    sim["controller_sample_period_s"] = "continuous";
  else
    sim["controller_sample_period_s"] = o.sample_period_s;
  sim["log_interval_s"] = o.log_interval_s;
  sim["max_joint_speed_rad_s"] = o.max_joint_speed_rad_s;
  sim["max_penetration_m"] = o.max_penetration_m;
  sim["event_time_tolerance_s"] = o.event_time_tolerance_s;
  // Written only when raised or lowered, so that files without them stay as they were.
  if (o.max_steps != SimulationOptions::kDefaultMaxSteps) sim["max_steps"] = o.max_steps;
  if (o.max_trace_samples != SimulationOptions::kDefaultMaxTraceSamples)
    sim["max_trace_samples"] = o.max_trace_samples;
  root["simulation"] = sim;
  return root.dump(2) + "\n";
}

Scenario default_scenario(TaskKind kind, const std::string& controller_type) {
  Scenario s;
  s.controller.type = controller_type;
  // The thesis' "exact model" (case 1) knows the friction too; the model-error cases change
  // the inertial parameters only, so the ten experiment files keep this on (SPEC.md leaves
  // it to the scenario).
  s.controller.friction_compensation = true;
  const bool planar = kind == TaskKind::planar;
  const std::size_t n = planar ? 3 : 6;
  if (planar) {
    PlanarTaskParameters p;
    s.tool_length_m = p.tool_length_m;
    s.task = p;
    s.simulation.end_time_s = p.free_duration_s + p.contact_dwell_s + p.sliding_duration_s;
  } else {
    SphereTaskParameters p;
    s.tool_length_m = p.tool_length_m;
    s.task = p;
    s.simulation.end_time_s = p.approach_duration_s + p.contact_dwell_s + p.path_duration_s;
  }
  s.name = std::string(planar ? "planar" : "sphere") + "_" + controller_type + "_default";
  s.description = "Library defaults";
  // SPEC.md, Ch. 3: the gains as printed.
  if (controller_type == "passive_pid") {
    if (planar) {
      s.controller.gains.Lambda.assign(n, 100.0);
      s.controller.gains.K_D.assign(n, 500.0);
    } else {
      s.controller.gains.Lambda = {600, 600, 600, 300, 300, 300};
      s.controller.gains.K_D = {600, 600, 600, 300, 300, 300};
    }
  } else {
    s.controller.gains.Kp.assign(n, 25000.0);
    s.controller.gains.Kv.assign(n, 158.0);
  }
  s.environment.stiffness.initial_N_m = 2000;
  // (1.84) read literally (the environment mass stays with the tool once touched): with the
  // thesis' force gains a unilateral contact separates and chatters right after the touch
  // (proofs/hybrid_control.md).
  s.environment.contact = ContactLaw::bilateral;
  return s;
}

std::string origin_of(const Scenario& s) {
  return s.origin.empty() ? "scenario '" + s.name + "'" : s.origin;
}

Model scenario_model(const Scenario& s, const std::string& base_dir) {
  if (!s.model_path) return default_model();
  std::filesystem::path p(*s.model_path);
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
  try {
    return load_model_file(p.string());
  } catch (const ModelError& e) {  // the model file's message, prefixed with where it was named
    throw ModelError(origin_of(s) + ": key 'model': " + e.what());
  }
}

}  // namespace puma
