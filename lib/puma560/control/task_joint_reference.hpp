// A joint reference from a Cartesian task reference: the joint-space structures of chapter 2
// (computed torque (2.21)-(2.22), decentralised PID (2.25), the adaptive laws (2.27)-(2.30),
// active stiffness (2.13)) need q^d(t), q_dot^d, q_dd^d, and the thesis' tasks are Cartesian.
// q^d(t) is the inverse kinematics of X^d(t) on the free joints (planar: joints 2, 3, 5 with
// the rows (x, z, rotation about y0); spatial: all six joints, all six rows), followed
// continuously from q_start: a grid every `grid_s` is built once by Newton continuation
// (each point from the previous one), and sample(t) runs Newton from the grid point at or
// before t to 1e-13 (so a sample is a function of t alone: deterministic, independent of
// the query order). Rates from the geometric Jacobian J_f (selected rows, free columns):
//   q_dot^d = J_f^-1 V^d,   q_dd^d = J_f^-1 (V_dot^d - (J_dot q_dot^d)_sel)     (1.72), (1.74)
#pragma once

#include <memory>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

class TaskJointReference final : public JointReference {
 public:
  // Throws std::invalid_argument (no reference, free joints that do not fit the space) and
  // std::domain_error when Newton does not converge (a singular or unreachable sample).
  TaskJointReference(KinematicParameters kinematics, std::vector<int> free_joints,
                     std::shared_ptr<const TaskReference> reference, const JointVector& q_start_rad,
                     double end_time_s, double grid_s = 1e-3);
  JointReferenceSample sample(double t_s) const override;

 private:
  JointVector solve(double t_s, const JointVector& q_guess) const;
  KinematicParameters kp_;
  JointIndices free_;                                    // the free joints
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, 6, 1> rows_;  // the twist rows they control
  std::shared_ptr<const TaskReference> reference_;
  double grid_s_;
  std::vector<JointVector> grid_;
};

}  // namespace puma
