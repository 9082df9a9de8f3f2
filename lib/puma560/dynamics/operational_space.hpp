// Operational-space quantities at the tool (Khatib): the Cartesian inertia
// Lambda(q) = (J A^-1 J^T)^-1 and the dynamically consistent generalised inverse
// J_bar = A^-1 J^T Lambda, with J = J_0E (tool point, frame 0, rows v then omega).
#pragma once

#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

struct OperationalSpace {
  bool singular = false;  // sigma_min(J) below the tolerance: Lambda and J_bar left zero
  double sigma_min = 0;
  Matrix6 Lambda = Matrix6::Zero();
  Matrix6 J_bar = Matrix6::Zero();
};

OperationalSpace operational_space(const DynamicModel& dm, const JointVector& q_rad,
                                   double singular_sigma_tolerance = 1e-6);

}  // namespace puma
