#include "puma560/planar/planar_parameters.hpp"

namespace puma {

PlanarParameters planar_parameters(const KinematicParameters& p) noexcept {
  PlanarParameters pp;
  pp.a2_m = p.a2_m;
  pp.a3_m = p.a3_m;
  pp.d4_m = p.d4_m;
  pp.tool_length_m = p.tool_length_m;
  pp.plane_y_m = p.shoulder_offset_m();
  for (int k = 0; k < 3; ++k) {
    pp.lower_limit_rad[k] = p.lower_limit_rad[kPlanarJointIndex[k]];
    pp.upper_limit_rad[k] = p.upper_limit_rad[kPlanarJointIndex[k]];
  }
  return pp;
}

JointVector embed_planar_joints(const PlanarJoints& q) noexcept {
  JointVector full = JointVector::Zero();
  for (int k = 0; k < 3; ++k) full[kPlanarJointIndex[k]] = q[k];
  return full;
}

PlanarJoints planar_joints_of(const JointVector& q) noexcept {
  return {q[kPlanarJointIndex[0]], q[kPlanarJointIndex[1]], q[kPlanarJointIndex[2]]};
}

}  // namespace puma
