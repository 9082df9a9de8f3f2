// Reproducible sampling for the workspace analysis: a counter-based generator (splitmix64
// seeded from (seed, stream, index)), so sample i is the same number on every platform and
// for any thread count; joint vectors uniform in a joint box; and a deterministic
// parallel-for whose results are stored by index.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma::workspace {

// splitmix64 (Steele, Lea & Flood 2014): portable, unlike std::uniform_real_distribution;
// the generator of the library (puma560/internal/splitmix64.hpp).
using SplitMix64 = puma::SplitMix64;

// Independent sample streams of one run (one per use, so adding a use moves no other sample).
enum class Stream : std::uint64_t {
  wrist = 1,
  tool = 2,
  arm_plane = 3,
  arm_plane_free = 4,
  wrist_free = 5,
  horizontal = 6,
  orientations = 7,
  dexterity = 8,
  sigma = 9,
  monte_carlo = 10,
  test = 100,
};

// The generator of sample `index` of `stream` in the run seeded by `seed`.
SplitMix64 sample_generator(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept;

// A box of joint angles (rad): the model's limits, or any sub-box of them.
struct JointBox {
  JointVector lower = JointVector::Zero();
  JointVector upper = JointVector::Zero();
};
JointBox joint_limit_box(const KinematicParameters& p);
// The model's limits with joints 1-3 free over the full circle [-pi, pi) (joints 4-6 kept).
JointBox free_arm_box(const KinematicParameters& p);

// q uniform in the box (each joint independently), from one generator.
JointVector uniform_joint_vector(const JointBox& box, SplitMix64& g) noexcept;

// analysis::parallel_for (analysis/common/parallel.hpp) over [begin, end): body(i) on `threads`
// threads, in contiguous chunks; body must write only to slot i of its outputs. Progress
// (done, total) is reported after each chunk, under a lock, from any thread. The exception of
// the smallest index is rethrown after all threads join.
void parallel_for(std::size_t begin, std::size_t end, int threads,
                  const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

// A rotation uniform on SO(3) (Shoemake's method) from one generator.
Eigen::Matrix3d uniform_rotation(SplitMix64& g) noexcept;

}  // namespace puma::workspace
