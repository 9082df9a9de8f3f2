// First- and second-order kinematics, (1.60)-(1.73): the geometric Jacobian by the column
// formula (1.70) (written for modified-DH frames, see proofs/errata.md), moved to the tool
// point by (1.68), expressed in the base or the tool frame; the analytic Jacobian of the
// Z-Y-Z Euler angles (1.62)-(1.67); and J_dot, J_dot q_dot (1.72).
// Rows are ordered (vx vy vz wx wy wz); columns are joints 1..6.
#pragma once

#include <Eigen/Core>

#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/types.hpp"

namespace puma {

// The point whose linear velocity the Jacobian gives.
enum class JacobianPoint { wrist, tool };  // origin of frame 6 (= 4, 5), or of frame E
// The frame both halves of the twist are expressed in.
enum class JacobianFrame { base, tool };  // frame 0, or frame E

// J such that [v_P; omega] = J q_dot, with P the chosen point, expressed in the chosen
// frame. J_0W is (wrist, base); J_0E (tool, base) is (1.68) applied to it.
Matrix6 geometric_jacobian(const KinematicParameters& p, const JointVector& q_rad,
                           JacobianPoint point = JacobianPoint::tool,
                           JacobianFrame frame = JacobianFrame::base) noexcept;

// d/dt of the base-frame geometric Jacobian at the chosen point, along q_dot.
Matrix6 geometric_jacobian_derivative(const KinematicParameters& p, const JointVector& q_rad,
                                      const JointVector& qdot_rad_s,
                                      JacobianPoint point = JacobianPoint::tool) noexcept;

// J_dot q_dot of (1.72), base frame: the acceleration of the point (and the angular
// acceleration) at zero joint acceleration.
Vector6 jdot_qdot(const KinematicParameters& p, const JointVector& q_rad,
                  const JointVector& qdot_rad_s,
                  JacobianPoint point = JacobianPoint::tool) noexcept;

// The analytic Jacobian (1.67): X_dot = [P_dot; (alpha, beta, gamma)_dot] = J_a q_dot,
// J_a = diag(I, E_zyz^-1) J_0E. Undefined where sin(beta) = 0 (a representation
// singularity of the Euler angles, not of the robot).
struct AnalyticJacobian {
  bool singular = false;  // sin(beta) <= kEulerSingularSinBeta: J is left zero
  EulerZyz angles;        // orientation of frame E, (1.15)-(1.17)
  Matrix6 J = Matrix6::Zero();
};
AnalyticJacobian analytic_jacobian(const KinematicParameters& p, const JointVector& q_rad) noexcept;

}  // namespace puma
