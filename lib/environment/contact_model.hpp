// The mass-damper-spring environment of (1.84)-(1.85) along the surface normal, unilateral:
//   M_e delta_ddot + B_e delta_dot + k_e(t) delta = f - f^p(t)
// where delta is the penetration of the tool (the surface moves with the tool while in
// contact, so x = delta), f the force the tool exerts on the environment along the inward
// normal, f^p a disturbance force (a square pulse, SPEC.md). In contact the force sensor
// measures f, the reaction on the tool is -f along the inward normal, i.e. +f n_out; the
// moment about the tool point is zero (point contact).
#pragma once

#include <vector>

#include "environment/surface.hpp"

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

struct EnvironmentParameters {
  Surface surface = PlaneSurface{};
  ContactLaw contact = ContactLaw::unilateral;
  double mass_kg = 0.3;         // M_e
  double damping_N_s_m = 1.0;   // B_e
  StiffnessSchedule stiffness;  // k_e(t)
  SquarePulse disturbance;      // f^p(t)
};

// Throws std::invalid_argument naming the parameter: non-finite values, negative mass or
// damping, non-positive stiffness, steps out of order, negative pulse duration, bad surface.
void validate(const EnvironmentParameters& env);

// The contact force f (N, >= 0 pushes into the material) for a penetration state, from
// (1.84): f = M_e delta_ddot + B_e delta_dot + k_e delta + f^p. Not clipped: a negative value
// means the contact would pull, i.e. releases (see is_in_contact).
double contact_force_N(const EnvironmentParameters& env, double t_s,
                       const Penetration& pen) noexcept;

// Unilateral contact: the tool is in contact when it penetrates (delta > 0) and the force
// it would exert is not pulling (f >= 0).
bool is_in_contact(double delta_m, double force_N) noexcept;

// The force the surface applies on the tool, frame 0 (N): +f n_out in contact, else 0.
Eigen::Vector3d reaction_on_tool_0(double force_N, const Penetration& pen,
                                   bool in_contact) noexcept;

}  // namespace puma
