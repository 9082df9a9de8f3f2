// The seeded, thread-count-independent sampling loop of the analysis programs: one splitmix64
// generator per sample, seeded from (seed, stream, index) alone, and a parallel loop whose
// body writes slot i of its outputs only, so results are the same for any --threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "puma560/kinematics/numeric_inverse_kinematics.hpp"

namespace puma::analysis {

// The generator of sample `index` of `stream` in the run seeded by `seed`.
SplitMix64 sample_generator(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept;

// body(i) for every i in [0, n) on `threads` threads (at least 1), in chunks of `chunk`
// indices (1 for work items as long as a whole simulation). The first exception of a body
// (by index) is rethrown once all threads have joined; no exception escapes a thread.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  std::size_t chunk = 16);

}  // namespace puma::analysis
