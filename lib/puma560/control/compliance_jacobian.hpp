// The Jacobian of small displacements of the tool frame E expressed in a compliance frame c
// (rows of R_c0 = the axes of c in frame 0): dX_c = J_c dq of (2.10), for the free joints.
//   planar (joints 2, 3, 5): rows (x_c . dp, z_c . dp, d phi), phi the rotation about y0;
//   spatial (all joints):    rows (R_c0 dp, R_c0 d theta), d theta the small rotation of E.
// Used by the stiffness (2.8)-(2.13) and impedance (2.14)-(2.16) laws, whose K_c, B, Lambda
// are diagonal in c.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

// m x n (m = 3 planar, 6 spatial). Fixed capacity: allocates nothing.
TaskJacobian compliance_jacobian(const KinematicParameters& kp, ControlSpace space,
                                 const Eigen::Matrix3d& R_c0, const JointVector& q_rad);

// The small displacement of E from pose X to pose X^d, in the same coordinates:
// planar (x_c . (p^d - p), z_c . (p^d - p), phi^d - phi); spatial (R_c0 (p^d - p),
// R_c0 rotvec(R^d R^T)).
TaskVector compliance_displacement(ControlSpace space, const Eigen::Matrix3d& R_c0,
                                   const Pose& X_0E, const Pose& Xd_0E);

}  // namespace puma
