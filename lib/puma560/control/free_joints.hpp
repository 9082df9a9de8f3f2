// The free joints of a control law (the joints it moves; the others stay locked at their
// held value) as a fixed-capacity index list, so that a control step selects rows and
// columns, x(free) and A(free, free), without the heap (issue 19):
//   planar task (§3.3): joints 2, 3, 5 (indices 1, 2, 4);   3-D task (§3.4): all six.
// Constructors keep taking std::vector<int> (construction may allocate); the step uses this.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/control/task_reference.hpp"
#include "puma560/model/model.hpp"

namespace puma {

using JointIndices = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kDof, 1>;

// The free joints of a control space: {1, 2, 4} (planar) or {0, ..., 5} (spatial).
JointIndices free_joints_of(ControlSpace space);

// The same list as a fixed-capacity one. Throws std::invalid_argument for more than six
// entries or an index outside [0, 6).
JointIndices joint_indices(const std::vector<int>& joints);

// Whether `joints` is exactly the list of `space` (what every task-space law requires).
bool fits_space(const std::vector<int>& joints, ControlSpace space);

}  // namespace puma
