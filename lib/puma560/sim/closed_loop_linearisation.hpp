// The closed loop plant + controller linearised about a state: the Jacobian of the rates of
// z = (q_free, q_dot_free, controller state) by central differences, and its eigenvalues.
// The contact mode is held fixed (in contact: the environment moves with the tool, x = delta,
// as in the bilateral reading of (1.84)); the reference is sampled at the fixed time t_s,
// so the result is the linearisation of a time-invariant loop (a hold reference).
// Used to explain an instability by the eigenvalues of the loop (the Raibert-Craig J^-1 case)
// and by the tests of the chapter-2 structures.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/sim/controller.hpp"
#include "puma560/sim/plant.hpp"

namespace puma {

struct ClosedLoopLinearisation {
  Eigen::MatrixXd A;  // d z_dot / d z, size 2 n_free + controller state
  Eigen::VectorXcd eigenvalues;
  double max_real_part = 0;  // > 0: the equilibrium is unstable
  Eigen::VectorXd rates;     // z_dot at the state itself (0 at an equilibrium)
};

// The rates z_dot of the closed loop at (q, q_dot, controller state), contact mode fixed.
Eigen::VectorXd closed_loop_rates(const SimulationModel& sm, const Controller& controller,
                                  double t_s, const JointVector& q_rad, const JointVector& qd_rad_s,
                                  const std::vector<double>& controller_state, bool in_contact);

// Central differences with relative step `step` on every component of z.
ClosedLoopLinearisation linearise_closed_loop(const SimulationModel& sm,
                                              const Controller& controller, double t_s,
                                              const JointVector& q_rad, const JointVector& qd_rad_s,
                                              const std::vector<double>& controller_state,
                                              bool in_contact, double step = 1e-6);

}  // namespace puma
