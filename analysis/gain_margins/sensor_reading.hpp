// What the force loop reads, as gain_margins analyses it: the three configurations of the
// environment and its sensor that lib/puma560/sim simulates
// (lib/puma560/environment/contact_model.hpp, SPEC.md "Force sensing", proofs/hybrid_control.md
// section 8.2, proofs/gain_margins.md section 1).
//  rigid_surface:            "dynamics": "rigid_surface": nothing moves, f = F_m = k_e delta (§1.4)
//  moving_mass_penetration:  "mass_damper_spring" + "penetration": the environment mass moves with
//                            the tool, the sensor reads k_e delta (the configuration before issue
//                            17)
//  moving_mass_interaction:  "mass_damper_spring" + "interaction_force": (1.85),
//                            F_m = f = M_e x_dd + B_e x_d + k_e x (acceleration-dependent)
#pragma once

#include <array>
#include <string>

#include "puma560/environment/contact_model.hpp"

namespace puma::gain_margins {

enum class SensorReading { rigid_surface, moving_mass_penetration, moving_mass_interaction };

inline constexpr std::array<SensorReading, 3> kAllSensorReadings = {
    SensorReading::rigid_surface, SensorReading::moving_mass_penetration,
    SensorReading::moving_mass_interaction};

// The reading lib/puma560/sim simulates for these parameters. (1.85) with M_e = 0 is simulated as
// the state-only reading k_e delta (lib's sensor_reads_acceleration is false, sensed_force_N falls
// back to measured_force_N), so it is classified as moving_mass_penetration: the analysis follows
// the simulator.
SensorReading reading_of(const EnvironmentParameters& env) noexcept;

// The parameters with the dynamics and sensor of `r` (everything else kept).
EnvironmentParameters with_reading(EnvironmentParameters env, SensorReading r) noexcept;

// "rigid_surface", "moving_mass_penetration", "moving_mass_interaction_force".
std::string to_string(SensorReading r);

}  // namespace puma::gain_margins
