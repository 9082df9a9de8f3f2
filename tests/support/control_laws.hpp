// Every control law of lib/puma560/control, built once on the thesis' two tasks, with seeded
// robot states near the task's path: the fixture of the allocation test
// (tests/allocation/test_controller_allocations.cpp) and of the control-step benchmark
// (tools/bench/bench_control.cpp), so both see the same laws, options and states.
//   hybrid laws: built by make_experiment from the scenario files (scenarios/ and
//     scenarios/variants/), one per code path (DNL / Passive, Euclidean / inertia-weighted
//     inverse, joint / position-direction damping, sensed-touch / clock entry);
//   chapter-2 structures and adaptive laws: built here on the same task (the joint-space laws
//     follow the task's inverse kinematics, TaskJointReference), with plausible gains (the
//     fixture measures cost and allocation, not behaviour).
// A probe is a state in one phase of the task: free motion (mid-approach), the transition
// ramp just after the touch, and settled contact (in contact, F near F^d).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "puma560/sim/controller.hpp"

namespace puma::testing {

enum class ProbePhase { free_motion, transition, contact };
const char* to_string(ProbePhase p) noexcept;

// One robot state, with the controller state it is evaluated with. The input's state span
// points into `controller_state`: use input() (a copy rebound to this probe's vector).
struct ControlProbe {
  ProbePhase phase = ProbePhase::free_motion;
  ControllerInput in;
  std::vector<double> controller_state;
  ControllerInput input() const {
    ControllerInput out = in;
    out.state = controller_state;
    return out;
  }
};

struct ControlLaw {
  std::string name;  // e.g. "hybrid_dnl/planar", "raibert_craig_pinv/sphere"
  bool spatial = false;
  std::shared_ptr<const Controller> controller;
};

// The laws on both tasks (planar, then sphere), in a fixed order.
const std::vector<ControlLaw>& control_laws();

// `count` seeded probes for `law`, cycling through the three phases (free, transition,
// contact), each near the task's path at a time of that phase: q = q^d(t) + U(+-5 mrad),
// q_dot = q_dot^d(t) + U(+-0.05 rad/s) on the free joints; in contact the sensor reads
// F = F^d + U(+-2 N) along the inward normal.
std::vector<ControlProbe> control_probes(const ControlLaw& law, int count, unsigned seed);

}  // namespace puma::testing
