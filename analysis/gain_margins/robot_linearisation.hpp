// The force loop of the full robot, linearised about a contact equilibrium: the implemented
// controller (lib/puma560/control/hybrid_controller) and the simulator's plant
// (lib/puma560/sim/plant) are differentiated by central differences, so the model analysed is the
// code, not a re-derivation of it (proofs/gain_margins.md section 3).
//
// The reference is frozen at a point of a thesis task (FrozenReference: the pose X^d(t0) and the
// compliance frame of t0, zero desired rates), the contact is bilateral (the thesis scenarios),
// and the equilibrium is solved for: q_dot = 0, q_dd = 0 and z' = F^d - k_e delta = 0. The
// environment's dynamics and sensor are the scenario's (sensor_reading.hpp): the rigid surface,
// the moving mass read as k_e delta, or the moving mass read by (1.85), whose acceleration-
// dependent reading is an input of the law that the assembly solves for (assemble_force_loop).
#pragma once

#include <memory>
#include <optional>

#include "linear_loop.hpp"
#include "puma560/control/hybrid_controller.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/sim/plant.hpp"
#include "sensor_reading.hpp"

namespace puma::gain_margins {

// X^d(t0) of a task reference held for ever (desired rates zero), in the mode and compliance
// frame of t0.
class FrozenReference final : public TaskReference {
 public:
  FrozenReference(std::shared_ptr<const TaskReference> base, double t0_s);
  ControlSpace space() const noexcept override { return space_; }
  ReferenceSample sample(double t_s) const override;

 private:
  ControlSpace space_;
  ReferenceSample sample_;
};

// One operating point: the plant, the controller on the frozen reference, and where to start.
struct OperatingSetup {
  SimulationModel plant;                               // truth + environment (k_e set)
  std::shared_ptr<const HybridController> controller;  // estimate, gains, frozen reference
  ForceLoopGains force;
  double t0_s = 0;                                // reference instant
  JointVector q_guess_rad = JointVector::Zero();  // IK of X^d(t0) on the scenario's branch
};

// From an experiment (make_experiment): the reference frozen at t0, the stiffness k_e
// (constant), the force gains, the controller's model `estimate` (the truth scaled for a model
// error) and the controller's options. The IK guess follows the reachability branch up to t0.
// position_gains: the experiment's when empty. Throws std::invalid_argument when t0 is not in
// the contact phase.
OperatingSetup make_operating_setup(
    const Experiment& e, double t0_s, double k_e_N_m, const ForceLoopGains& force,
    const DynamicModel& estimate,
    const std::optional<PositionLawGains>& position_gains = std::nullopt);

struct Equilibrium {
  bool converged = false;
  JointVector q_rad = JointVector::Zero();
  double z_N_s = 0;      // the force integral
  double residual = 0;   // max |q_dd| [rad/s^2] and |delta - F^d/k_e| / (F^d/k_e)
  double force_N = 0;    // k_e delta
  double bracket_N = 0;  // (3.28) at the equilibrium (0 with an exact model)
  int iterations = 0;
};
// Newton on (q_free, z) from the guess (q_dot = 0), central-difference Jacobian.
Equilibrium find_equilibrium(const OperatingSetup& s);

// What the controller sees at a state in contact (lib/puma560/sim's sensing, bilateral contact).
// The returned input's `state` points at z (the force integral [N s]): z must outlive it, so
// a temporary is refused at compile time (the deleted overload below).
ControllerInput sensed_input(const OperatingSetup& s, const JointVector& q, const JointVector& qd,
                             const double& z);
ControllerInput sensed_input(const OperatingSetup& s, const JointVector& q, const JointVector& qd,
                             const double&& z) = delete;

struct RobotLinearisation {
  ForceLoopModel loop;  // plant state (q_free, q_dot_free); controller as linear_loop.hpp
  Equilibrium equilibrium;
  SensorReading reading = SensorReading::moving_mass_penetration;  // the plant's (scenario's)
  Eigen::RowVectorXd reading_per_torque;  // D_F = dF_m/dtau [N/(N m)]: 0 unless (1.85) moving
  int n = 0;                              // free joints
  Eigen::MatrixXd A_free;                 // true joint-space inertia on the free joints
  Eigen::RowVectorXd J_n;                 // z_c row of J_c (n_in^T J_v) [m/rad]
  double Lambda_nn_kg = 0;     // 1 / (J_n A^-1 J_n^T): the operational-space mass along z_c
  double mobility_per_kg = 0;  // mu = (J_n N)(N^T A^-1 J_n^T), N the unit null vector of S J_c
                               // (control/force_mobility.hpp)
  double mobility_weighted_per_kg = 0;  // (J_n N)^2 / (N^T A N): with the inertia-weighted inverse
};
// Linearises about find_equilibrium(s). Throws std::runtime_error when it does not converge,
// std::domain_error (control/force_mobility.hpp) when S J_c is rank-deficient there.
RobotLinearisation linearise(const OperatingSetup& s);

// The position loop alone in free motion at the same pose (no environment, free-mode reference):
// the closed-loop matrix of (q_free, q_dot_free) with the controller continuous, and its ZOH
// discretisation (controller torque held) for T_s > 0.
struct PositionLoopLinearisation {
  Eigen::MatrixXd A_p, B_p, K;  // plant and controller gain, tau = K x
  Eigen::MatrixXd A_free;       // true inertia
  Eigen::MatrixXd closed_loop(double sample_period_s) const;  // 0: continuous
};
PositionLoopLinearisation linearise_position_loop(const Experiment& e, double t0_s,
                                                  const DynamicModel& estimate,
                                                  const JointVector& q_rad);

}  // namespace puma::gain_margins
