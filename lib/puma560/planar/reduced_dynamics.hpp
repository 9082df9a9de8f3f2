// The planar subsystem of the 6-DOF dynamic model, as §3.3 defines it ("the chapter-1
// model with theta1 = theta4 = theta6 = 0"): rows and columns 2, 3, 5 of A, C and g at
// q = (0, theta2, theta3, 0, theta5, 0), q_dot = (0, qd2, qd3, 0, qd5, 0); and the torques
// joints 1, 4 and 6 need to stay at zero while the others move.
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/planar/planar_dynamics.hpp"

namespace puma {

// A, C (Christoffel-consistent), g of joints 2, 3, 5, taken from joint_space_inertia,
// coriolis_matrix and gravity_torque. Throws std::invalid_argument on non-finite input.
PlanarDynamicTerms reduced_dynamic_terms(const DynamicModel& dm, const PlanarJoints& q_rad,
                                         const PlanarJoints& qd_rad_s);

// Rows 1, 4, 6 of the 6-DOF inverse dynamics along the planar motion: the holding torques
// (brake or servo) that keep theta1 = theta4 = theta6 = 0. The thesis sets these torques to
// zero; they are not zero in general (joint 1 is coupled to the planar motion through the
// shoulder offset d2 + d3 and the out-of-plane COM offsets), so a simulation of the planar
// task must lock those joints rather than leave them torque-free.
// Throws std::invalid_argument on non-finite input.
Eigen::Vector3d locked_joint_torques(const DynamicModel& dm, const PlanarJoints& q_rad,
                                     const PlanarJoints& qd_rad_s, const PlanarJoints& qdd_rad_s2);

}  // namespace puma
