// Forward kinematics of the planar reduced model, Annex D (D.1)-(D.3), with the tool point
// E at l6 along z6 as in §3.3 ((D.1)-(D.3) are printed for the wrist centre only).
#pragma once

#include <Eigen/Core>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/planar/planar_parameters.hpp"

namespace puma {

// (D.2)/(D.3): the wrist centre (x_w, z_w) in the arm plane [m].
Eigen::Vector2d planar_wrist_centre(const PlanarParameters& pp, const PlanarJoints& q_rad) noexcept;

// (D.3) moved to the tool point: X_E = (x_w + l6 sin phi, z_w + l6 cos phi, phi),
// phi = theta2 + theta3 + theta5 (not wrapped).
PlanarTask planar_forward_kinematics(const PlanarParameters& pp,
                                     const PlanarJoints& q_rad) noexcept;

// (D.1) with the tool: X_0E = [RotY(phi), (x_E, d2 + d3, z_E)] as a 3-D pose in frame 0.
Pose planar_pose_0E(const PlanarParameters& pp, const PlanarJoints& q_rad) noexcept;

// The 3-D pose of a planar task point (x_E, z_E, phi) in frame 0 (same convention).
Pose planar_task_pose_0E(const PlanarParameters& pp, const PlanarTask& X_E) noexcept;

}  // namespace puma
