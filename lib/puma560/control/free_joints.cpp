#include "puma560/control/free_joints.hpp"

#include <stdexcept>

namespace puma {

JointIndices free_joints_of(ControlSpace space) {
  if (space == ControlSpace::planar) return JointIndices{{1, 2, 4}};
  return JointIndices{{0, 1, 2, 3, 4, 5}};
}

JointIndices joint_indices(const std::vector<int>& joints) {
  if (joints.size() > static_cast<std::size_t>(kDof))
    throw std::invalid_argument("free joints: more than six entries");
  JointIndices out(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (joints[k] < 0 || joints[k] >= kDof)
      throw std::invalid_argument("free joints: index out of range [0, 6)");
    out[static_cast<Eigen::Index>(k)] = joints[k];
  }
  return out;
}

bool fits_space(const std::vector<int>& joints, ControlSpace space) {
  const JointIndices expected = free_joints_of(space);
  if (joints.size() != static_cast<std::size_t>(expected.size())) return false;
  for (Eigen::Index k = 0; k < expected.size(); ++k)
    if (joints[static_cast<std::size_t>(k)] != expected[k]) return false;
  return true;
}

}  // namespace puma
