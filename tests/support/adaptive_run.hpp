// The run the adaptive-law tests share (test_adaptive_computed_torque.cpp,
// test_adaptive_slotine_li.cpp): the planar robot without friction, so that the plant is
// exactly Y chi, tracking the cosine reference of planar_cosine_reference.hpp from 0.05 rad
// off it; along the trace, what the controller saw and its parameter error, from which each
// test forms its own Lyapunov function.
#pragma once

#include <algorithm>
#include <vector>

#include "support/planar_cosine_reference.hpp"
#include "support/robot_with_tool.hpp"

#include "puma560/dynamics/regressor.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma::testing {

// The default robot with the 0.1 m tool and no friction: the plant is exactly Y chi.
inline DynamicModel frictionless_robot() {
  DynamicModel dm = robot_with_tool(0.1);
  dm.options.include_friction = false;
  return dm;
}

// `robot` in free space with joints 2, 3, 5 moving (thesis §3.3).
inline SimulationModel planar_plant(const DynamicModel& robot) {
  SimulationModel sm;
  sm.robot = robot;
  sm.free_joints = kPlanarFreeJoints;
  return sm;
}

struct AdaptiveTrace {
  SimulationResult result;
  std::vector<ControllerInput> inputs;     // t, q, q_dot of each trace sample
  std::vector<ParameterVector> chi_error;  // chi_hat - chi (chi: the plant's parameters)
  std::vector<double> e_max;               // max_i |q^d_i - q_i| (rad)
};

// Runs `controller` on `plant` for `t_end_s` from q(0) = planar_cosine_centre() with joint 2
// 0.05 rad off, RK4 at 0.5 ms, logged every 10 ms; the controller's state is chi_hat.
inline AdaptiveTrace run_adaptive(const SimulationModel& plant, const Controller& controller,
                                  const JointReference& reference, double t_end_s) {
  InitialState x0;
  x0.q_rad = planar_cosine_centre();
  x0.q_rad[1] += 0.05;
  const SimulationOptions o{.end_time_s = t_end_s, .step_s = 5e-4, .log_interval_s = 0.01};
  AdaptiveTrace out;
  out.result = simulate(plant, controller, x0, o);
  const ParameterVector chi = parameter_vector(plant.robot);
  for (const TraceSample& s : out.result.trace) {
    ControllerInput in;
    in.t_s = s.t_s;
    in.q_rad = s.q_rad;
    in.qd_rad_s = s.qd_rad_s;
    out.inputs.push_back(in);
    out.chi_error.push_back(Eigen::Map<const ParameterVector>(s.controller_state.data()) - chi);
    out.e_max.push_back((reference.sample(s.t_s).q_rad - s.q_rad).cwiseAbs().maxCoeff());
  }
  return out;
}

// The largest tracking error max_i |q^d_i - q_i| (rad) in the first second of a run and in its
// last second (t >= 5 s of a 6 s run): convergence means the second is a fraction of the first.
struct TrackingErrorSpan {
  double first_second_rad = 0, last_second_rad = 0;
};

inline TrackingErrorSpan first_and_last_second(const AdaptiveTrace& run) {
  TrackingErrorSpan e;
  for (std::size_t k = 0; k < run.e_max.size(); ++k) {
    const double t = run.result.trace[k].t_s;
    if (t <= 1.0) e.first_second_rad = std::max(e.first_second_rad, run.e_max[k]);
    if (t >= 5.0) e.last_second_rad = std::max(e.last_second_rad, run.e_max[k]);
  }
  return e;
}

// The largest increase of V between consecutive trace samples (0 when it never increases).
inline double worst_increase(const std::vector<double>& V) {
  double worst = 0;
  for (std::size_t k = 1; k < V.size(); ++k) worst = std::max(worst, V[k] - V[k - 1]);
  return worst;
}

}  // namespace puma::testing
