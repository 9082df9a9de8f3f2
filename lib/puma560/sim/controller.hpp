// The controller interface of the simulator: a map from what the robot's sensors give at
// time t (joint angles and rates, the measured contact force, the controller's own state)
// to the joint torques Gamma, plus the rate of the controller's internal state (e.g. the
// integral of the force error of the thesis' PID force loop, (3.24)), integrated with the
// plant. The thesis' DNL/PID (3.17)-(3.29) and Passive/PID (3.38)-(3.53) laws need exactly
// q, q_dot, the measured normal force and t.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "puma560/dynamics/inverse_dynamics.hpp"

namespace puma {

struct ControllerInput {
  double t_s = 0;
  JointVector q_rad = JointVector::Zero();  // all six joints (locked ones at their held value)
  JointVector qd_rad_s = JointVector::Zero();
  bool in_contact = false;
  // The force sensor of (1.85): k_e(t) delta, the normal force the tool exerts on the
  // environment (N, >= 0 pushes into the material); 0 out of contact. A function of the
  // state only (no algebraic loop through the torque).
  double measured_force_N = 0;
  // The same force as a wrench the tool exerts on the environment at E, frame 0:
  // (-measured_force_N n_out, 0), the F_e of inverse_dynamics.
  ToolWrench measured_wrench_0E = ToolWrench::Zero();
  Eigen::Vector3d outward_normal_0 =
      Eigen::Vector3d::UnitZ();  // at the tool's closest surface point
  double penetration_m = 0;      // delta of the tool point (negative: distance to the surface)
  double penetration_rate_m_s =
      0;  // delta_dot = -n . v_0E (k_e delta_dot is the measured force's rate)
  std::span<const double> state;  // the controller's internal state, size state_size()
};

// A controller is const: everything it remembers is in its state vector, so a simulation is
// a pure function of its inputs (deterministic, restartable inside a step).
class Controller {
 public:
  virtual ~Controller() = default;
  virtual int state_size() const { return 0; }
  virtual std::vector<double> initial_state() const {
    return std::vector<double>(static_cast<std::size_t>(state_size()), 0.0);
  }
  // Gamma [N m] for all six joints (torques of locked joints are ignored).
  virtual JointVector torque(const ControllerInput& in) const = 0;
  // d(state)/dt; `rate` has size state_size().
  virtual void state_rate(const ControllerInput& /*in*/, std::span<double> /*rate*/) const {}
  // The instants [s] at which the torque jumps in time for a continuous state (a reference's
  // acceleration switching, a planned mode change): the simulator ends a step on each, so
  // that no fixed step straddles a jump. Default: none.
  virtual std::vector<double> breakpoints() const { return {}; }
};

// A stateless controller from a function (tests, baselines).
class FunctionController final : public Controller {
 public:
  using Law = std::function<JointVector(const ControllerInput&)>;
  explicit FunctionController(Law law) : law_(std::move(law)) {}
  JointVector torque(const ControllerInput& in) const override { return law_(in); }

 private:
  Law law_;
};

}  // namespace puma
