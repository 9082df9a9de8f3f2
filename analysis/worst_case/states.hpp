// The states the worst-case search runs over: (a) samples of a thesis trajectory in joint
// space (q, q_d, q_dd followed from the task reference by Newton steps on the control
// coordinates, so they are the states an exact-model controller tracks), and (b) the
// joint-limit box with velocity and acceleration bounds.
#pragma once

#include <string>
#include <vector>

#include "puma560/control/task_reference.hpp"
#include "residual.hpp"

namespace puma::worst_case {

// Control-coordinate names per task: planar (x_c, z_c, phi), spatial (x_c, y_c, z_c, alpha, beta,
// gamma).
std::vector<std::string> direction_names(ControlSpace space);
// Whether direction i is an orientation (rad) rather than a position (m).
bool is_orientation(ControlSpace space, int i) noexcept;

// The state at (q, q_d, q_dd) against reference sample `ref`: P J of task_coordinates and the
// rows S keeps. Throws std::domain_error at an Euler singularity.
ArmState arm_state(const KinematicParameters& kp, const std::vector<int>& free_joints,
                   ControlSpace space, const ReferenceSample& ref, const JointVector& q,
                   const JointVector& qd, const JointVector& qdd);

// Samples t = 0, dt, 2 dt, ..., t_end of the reference: q by Newton steps on e_X from the
// previous sample (from q_start), q_d = J^-1 X_d^d, q_dd = J^-1 (X_dd^d - J_d q_d), all in
// the base-frame coordinates of task_coordinates. Throws std::runtime_error when a sample
// does not converge (1e-12).
std::vector<ArmState> trajectory_states(const KinematicParameters& kp,
                                        const std::vector<int>& free_joints,
                                        const TaskReference& reference, const JointVector& q_start,
                                        double t_end_s, double dt_s);

// The search box of the state (free joints only).
struct StateBox {
  Eigen::VectorXd q_lower, q_upper;  // joint limits of the model data [rad]
  Eigen::VectorXd qd_max, qdd_max;   // |q_d| <= qd_max, |q_dd| <= qdd_max
  double min_sin_beta =
      0.17364817766693033;  // spatial: |sin beta| >= sin 10 deg (as the scenarios)
  double min_sigma = 0.02;  // sigma_min(P J) >= this (as ReachabilityCriteria)
};

// Per free joint, the largest |q_d| and |q_dd| over the given states times `factor`.
void rate_bounds_from(const std::vector<ArmState>& states, const std::vector<int>& free_joints,
                      double factor, Eigen::VectorXd& qd_max, Eigen::VectorXd& qdd_max);

}  // namespace puma::worst_case
