#include "sensor_reading.hpp"

namespace puma::gain_margins {

SensorReading reading_of(const EnvironmentParameters& env) noexcept {
  if (env.dynamics == EnvironmentDynamics::rigid_surface) return SensorReading::rigid_surface;
  return sensor_reads_acceleration(env) ? SensorReading::moving_mass_interaction
                                        : SensorReading::moving_mass_penetration;
}

EnvironmentParameters with_reading(EnvironmentParameters env, SensorReading r) noexcept {
  switch (r) {
    case SensorReading::rigid_surface:
      env.dynamics = EnvironmentDynamics::rigid_surface;
      env.sensor = ForceSensor::penetration;
      break;
    case SensorReading::moving_mass_penetration:
      env.dynamics = EnvironmentDynamics::mass_damper_spring;
      env.sensor = ForceSensor::penetration;
      break;
    case SensorReading::moving_mass_interaction:
      env.dynamics = EnvironmentDynamics::mass_damper_spring;
      env.sensor = ForceSensor::interaction_force;
      break;
  }
  return env;
}

std::string to_string(SensorReading r) {
  switch (r) {
    case SensorReading::rigid_surface: return "rigid_surface";
    case SensorReading::moving_mass_penetration: return "moving_mass_penetration";
    case SensorReading::moving_mass_interaction: return "moving_mass_interaction_force";
  }
  return "unknown";
}

}  // namespace puma::gain_margins
