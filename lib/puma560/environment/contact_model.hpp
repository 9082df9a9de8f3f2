// The environment of the thesis (§1.4) along the surface normal, in one of its two readings
// (SPEC.md, "Force sensing"):
//  mass_damper_spring: (1.84) M_e delta_ddot + B_e delta_dot + k_e(t) delta = f - f^p(t),
//    the environment mass moving with the tool while in contact (x = delta);
//  rigid_surface: §1.4's "environnement rigide (ne se deplace pas)": no environment
//    dynamics, f = k_e(t) delta + f^p(t), the force "image d'un deplacement virtuel".
// delta is the penetration of the tool, f the force the tool exerts on the environment along
// the inward normal, f^p a disturbance force on the environment (a square pulse). The
// reaction on the tool is -f along the inward normal, i.e. +f n_out; the moment about the
// tool point is zero (point contact). What the force sensor reads is a separate choice
// (ForceSensor), and the disturbance may instead be added to the sensor's output
// (DisturbanceInput::measured_force, the thesis' "perturbations en sortie introduites dans
// la boucle de force").
#pragma once

#include <vector>

#include "puma560/environment/surface.hpp"

namespace puma {

// f^p(t): `amplitude_N` for t in [start_s, start_s + duration_s), else 0.
struct SquarePulse {
  double start_s = 0;
  double duration_s = 0;
  double amplitude_N = 0;
  double at(double t_s) const noexcept {
    return (t_s >= start_s && t_s < start_s + duration_s) ? amplitude_N : 0.0;
  }
};

// k_e(t), piecewise constant: `initial_N_m` before the first step, then each step's value
// from its time on (the thesis' case 3: 2000 -> 3000 at t = 5 s -> 2000 at t = 7 s).
struct StiffnessSchedule {
  struct Step {
    double time_s = 0;
    double stiffness_N_m = 0;
  };
  double initial_N_m = 2000;
  std::vector<Step> steps;  // in increasing time
  double at(double t_s) const noexcept;
};

// What happens when the force (1.84) would pull:
//  unilateral: the tool leaves the surface (contact ends when f would become negative);
//  bilateral:  the thesis' (1.84) read literally: once touched, the environment mass stays
//              attached to the tool (f may become negative; the contact never ends).
enum class ContactLaw { unilateral, bilateral };

// How the environment reacts (the two readings of §1.4).
enum class EnvironmentDynamics {
  mass_damper_spring,  // (1.84), the environment mass M_e moves with the tool once touched
  rigid_surface,       // f = k_e delta (+ f^p): no M_e, no B_e, nothing moves, no impact
};

// What the force sensor measures.
enum class ForceSensor {
  penetration,        // k_e(t) delta: the "virtual displacement" reading of §1.4
  interaction_force,  // (1.85) f_m = M_e x_dd + B_e x_d + k_e x: the force between tool and
                      // environment (depends on the acceleration: the simulator solves the
                      // loop through the controller's torque)
};

// Where the square pulse of the thesis' case 2 enters.
enum class DisturbanceInput {
  environment,     // f^p of (1.84), a force on the environment
  measured_force,  // added to the sensor's output: an output disturbance of the force loop
};

struct EnvironmentParameters {
  Surface surface = PlaneSurface{};
  ContactLaw contact = ContactLaw::unilateral;
  EnvironmentDynamics dynamics = EnvironmentDynamics::mass_damper_spring;
  ForceSensor sensor = ForceSensor::penetration;
  double mass_kg = 0.3;         // M_e (mass_damper_spring only)
  double damping_N_s_m = 1.0;   // B_e (mass_damper_spring only)
  StiffnessSchedule stiffness;  // k_e(t)
  SquarePulse disturbance;      // f^p(t) or the sensor's output disturbance d(t)
  DisturbanceInput disturbance_input = DisturbanceInput::environment;
  // Scenario geometry, applied by make_experiment (lib/puma560/experiment): the surface lies this
  // far beyond the planned contact point, along the inward normal, so that the planned free path
  // stays clear of it and the touch comes from outside. The plant reads `surface` only.
  double standoff_m = 0;
};

// f^p(t) on the environment, or 0 when the pulse is a sensor output disturbance.
double environment_disturbance_N(const EnvironmentParameters& env, double t_s) noexcept;
// d(t) added to the sensor's output, or 0 when the pulse acts on the environment.
double sensor_disturbance_N(const EnvironmentParameters& env, double t_s) noexcept;
// Whether the sensor reading depends on the tool's acceleration ((1.85) with a moving mass).
bool sensor_reads_acceleration(const EnvironmentParameters& env) noexcept;

// Throws std::invalid_argument naming the parameter: non-finite values, negative mass or
// damping, non-positive stiffness, steps out of order, negative pulse duration, bad surface.
void validate(const EnvironmentParameters& env);

// The contact force f (N, >= 0 pushes into the material) for a penetration state, from
// (1.84): f = M_e delta_ddot + B_e delta_dot + k_e delta + f^p (rigid_surface: k_e delta +
// f^p). Not clipped: a negative value means the contact would pull, i.e. releases (see
// is_in_contact).
double contact_force_N(const EnvironmentParameters& env, double t_s,
                       const Penetration& pen) noexcept;

// Unilateral contact: the tool is in contact when it penetrates (delta > 0) and the force
// it would exert is not pulling (f >= 0).
bool is_in_contact(double delta_m, double force_N) noexcept;

// The force the surface applies on the tool, frame 0 (N): +f n_out in contact, else 0.
Eigen::Vector3d reaction_on_tool_0(double force_N, const Penetration& pen,
                                   bool in_contact) noexcept;

}  // namespace puma
