// The closed form of det J and its three singular factors (thesis §1.3.3.1, corrected:
// see proofs/errata.md). det J does not depend on the tool length l6 (the tool shift
// (1.68) is unimodular) nor on the frame the Jacobian is expressed in.
#pragma once

#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma {

struct SingularFactors {
  double wrist = 0;       // s5: joints 4 and 6 aligned
  double elbow_m = 0;     // d4 c3 - a3 s3: arm stretched or folded
  double shoulder_m = 0;  // d4 s23 + a2 c2 + a3 c23 (= 1Px): the wrist centre on the cylinder
                          // of radius |d2 + d3| about z0 (its x1 component is zero)
};

SingularFactors singular_factors(const KinematicParameters& p, const JointVector& q_rad) noexcept;

// det J = a2 * elbow * shoulder * wrist, checked against the determinant of the
// geometric Jacobian in tests/unit/test_singularities.cpp.
double jacobian_determinant(const KinematicParameters& p, const JointVector& q_rad) noexcept;

}  // namespace puma
