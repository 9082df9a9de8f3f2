// The parts every model-based law of this folder keeps: the estimated model it computes with,
// the free joints it moves (the others stay locked) and the reference it follows, joint-space
// (JointReference) or task-space (TaskReference). Each law checks its free joints its own way
// (a task-space law against its space) and then fills free_, the same list for the step.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "puma560/control/free_joints.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

template <class Reference>
class ModelBasedController : public Controller {
  static_assert(std::is_same_v<Reference, JointReference> ||
                std::is_same_v<Reference, TaskReference>);

 protected:
  // Throws std::invalid_argument "<law>: no joint reference" (or "no task reference") for a
  // null reference.
  ModelBasedController(DynamicModel estimate, std::vector<int> free_joints,
                       std::shared_ptr<const Reference> reference, std::string_view law)
      : estimate_(std::move(estimate)),
        free_joints_(std::move(free_joints)),
        reference_(std::move(reference)) {
    constexpr std::string_view kind = std::is_same_v<Reference, JointReference> ? "joint" : "task";
    if (!reference_) {
      throw std::invalid_argument(std::string(law) + ": no " + std::string(kind) + " reference");
    }
  }

  DynamicModel estimate_;
  std::vector<int> free_joints_;
  JointIndices free_;  // free_joints_ for the step (no heap), filled by the law
  std::shared_ptr<const Reference> reference_;
};

}  // namespace puma
