// The joint-space inertia matrix A(q) of (1.79) by the composite-rigid-body algorithm
// (Featherstone, RBDA ch. 6), in frame 0, plus the reflected rotor inertias Jm G^2 on the
// diagonal when the model's option says so (AKB's explicit model, SPEC.md).
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/model/types.hpp"

namespace puma {

// A(q) [kg m^2], symmetric positive definite for physical parameters.
// Throws std::invalid_argument when q has a non-finite entry.
Matrix6 joint_space_inertia(const DynamicModel& dm, const JointVector& q_rad);

}  // namespace puma
