// The coordinates the hybrid position/force laws of chapter 3 work in, evaluated at the
// robot's state against a reference sample (task_reference.hpp):
//   X      = (position rows of p_0E, orientation coordinates), frame 0:
//            planar  (x_E, z_E, phi)           phi = theta2 + theta3 + theta5, R_0E = RotY(phi)
//            spatial (x_E, y_E, z_E, alpha, beta, gamma)  Z-Y-Z Euler angles (1.15)
//   X_dot  = J q_dot with J the analytic Jacobian (1.67) restricted to the free joints
//            (planar: rows vx, vz, wy of J_0E; spatial: diag(I, E_zyz^-1) J_0E);
//   P      = the map from these base-frame coordinates to the control coordinates: the
//            compliance rotation on the position rows, identity on the orientation rows
//            (position in the compliance frame, orientation in the base frame: Fig. 3.20').
// The control coordinates of a base-frame quantity v are P v: for the planar task this is
// (3.30)-(3.37) (P constant, so J_c = P J (3.35), J_c_dot = P J_dot (3.37)); for the 3-D task
// the position rows are the base-frame errors projected on the moving compliance axes,
// which is (3.56)-(3.65) without the terms in dR_c0/dt applied to the absolute position
// (they depend on where frame 0 is and vanish from every error; proofs/hybrid_control.md).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

// Number of control coordinates: 3 (planar) or 6 (spatial).
int task_dimension(ControlSpace space) noexcept;
// The control coordinate of the force-controlled direction z_c: 1 (planar) or 2 (spatial).
int normal_coordinate(ControlSpace space) noexcept;

struct TaskCoordinates {
  ControlSpace space = ControlSpace::spatial;
  ControlMode mode = ControlMode::free_motion;
  int m = 0;             // control coordinates
  int n = 0;             // free joints
  int normal_row = 0;    // index of z_c
  TaskVector selection;  // diagonal of S (2.17): 1 position-controlled, 0 force-controlled
  TaskMatrix P, P_dot;   // base-frame coordinates -> control coordinates, and its rate

  TaskVector X, X_dot;             // actual, base-frame coordinates
  TaskVector Xd, Xd_dot, Xd_ddot;  // desired
  TaskVector e_X;                  // X^d - X (3.22); orientation differences in (-pi, pi]
  TaskVector e_X_dot;              // X_dot^d - X_dot
  TaskJacobian J;                  // m x n: X_dot = J q_dot (free joints)
  TaskJacobian J_dot;              // m x n, d/dt J along q_dot (only when requested)
  TaskVector J_dot_qdot;           // m
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>
      J_0E;  // geometric, tool point, frame 0, free joints
  Eigen::Vector3d inward_normal_0 = Eigen::Vector3d::UnitZ();  // z_c: the push direction
  double sin_beta = 1;  // spatial: sin of the actual Euler beta

  // The errors in the control coordinates: P e_X and P e_X_dot (position rows in the
  // compliance frame, orientation in the base frame).
  TaskVector e_c() const { return P * e_X; }
  TaskVector e_c_dot() const { return P * e_X_dot; }
};

// Throws std::domain_error when the spatial Euler representation is singular at the actual
// pose (|sin beta| <= min_sin_beta) or undefined in the reference sample, and
// std::invalid_argument on non-finite input or free joints that do not fit the space
// (planar: joints 2, 3, 5; spatial: all six).
TaskCoordinates task_coordinates(const KinematicParameters& kp, const std::vector<int>& free_joints,
                                 ControlSpace space, const ReferenceSample& ref,
                                 const JointVector& q_rad, const JointVector& qd_rad_s,
                                 bool with_J_dot, double min_sin_beta = 1e-6);
// The same with the fixed-capacity joint list (free_joints.hpp): allocates nothing.
TaskCoordinates task_coordinates(const KinematicParameters& kp, const JointIndices& free_joints,
                                 ControlSpace space, const ReferenceSample& ref,
                                 const JointVector& q_rad, const JointVector& qd_rad_s,
                                 bool with_J_dot, double min_sin_beta = 1e-6);

}  // namespace puma
