#include "puma560/environment/contact_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace puma {

double StiffnessSchedule::at(double t) const noexcept {
  double k = initial_N_m;
  for (const Step& s : steps) {
    if (t < s.time_s) break;
    k = s.stiffness_N_m;
  }
  return k;
}

void validate(const EnvironmentParameters& env) {
  validate(env.surface);
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("environment: " + what);
  };
  require(std::isfinite(env.mass_kg) && env.mass_kg >= 0, "mass_kg must be finite and >= 0");
  require(std::isfinite(env.damping_N_s_m) && env.damping_N_s_m >= 0,
          "damping_N_s_m must be finite and >= 0");
  require(std::isfinite(env.stiffness.initial_N_m) && env.stiffness.initial_N_m > 0,
          "stiffness must be finite and > 0");
  double last = -INFINITY;
  for (const auto& s : env.stiffness.steps) {
    require(std::isfinite(s.time_s) && s.time_s > last,
            "stiffness steps must be in increasing time");
    require(std::isfinite(s.stiffness_N_m) && s.stiffness_N_m > 0,
            "stiffness must be finite and > 0");
    last = s.time_s;
  }
  require(std::isfinite(env.disturbance.start_s) && std::isfinite(env.disturbance.duration_s) &&
              std::isfinite(env.disturbance.amplitude_N),
          "disturbance values must be finite");
  require(env.disturbance.duration_s >= 0, "disturbance duration_s must be >= 0");
  require(std::isfinite(env.standoff_m) && env.standoff_m >= 0,
          "standoff_m must be finite and >= 0");
  require(!(env.dynamics == EnvironmentDynamics::rigid_surface &&
            env.sensor == ForceSensor::interaction_force),
          "a rigid surface has no environment dynamics: its sensor reads the penetration");
}

double environment_disturbance_N(const EnvironmentParameters& env, double t) noexcept {
  return env.disturbance_input == DisturbanceInput::environment ? env.disturbance.at(t) : 0.0;
}

double sensor_disturbance_N(const EnvironmentParameters& env, double t) noexcept {
  return env.disturbance_input == DisturbanceInput::measured_force ? env.disturbance.at(t) : 0.0;
}

bool sensor_reads_acceleration(const EnvironmentParameters& env) noexcept {
  return env.dynamics == EnvironmentDynamics::mass_damper_spring &&
         env.sensor == ForceSensor::interaction_force && env.mass_kg > 0;
}

double contact_force_N(const EnvironmentParameters& env, double t,
                       const Penetration& pen) noexcept {
  const double spring = env.stiffness.at(t) * pen.delta_m + environment_disturbance_N(env, t);
  if (env.dynamics == EnvironmentDynamics::rigid_surface) return spring;  // §1.4
  // (1.84) solved for f.
  return env.mass_kg * pen.delta_ddot_m_s2 + env.damping_N_s_m * pen.delta_dot_m_s + spring;
}

bool is_in_contact(double delta_m, double force_N) noexcept { return delta_m > 0 && force_N >= 0; }

Eigen::Vector3d reaction_on_tool_0(double force_N, const Penetration& pen,
                                   bool in_contact) noexcept {
  return in_contact ? Eigen::Vector3d(force_N * pen.outward_normal_0) : Eigen::Vector3d::Zero();
}

}  // namespace puma
