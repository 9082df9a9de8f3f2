// The seeded, thread-count-independent sampling loop of the analysis programs: one splitmix64
// generator per sample, seeded from (seed, stream, index) alone, and a parallel loop whose
// body writes slot i of its outputs only, so results are the same for any --threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "puma560/internal/splitmix64.hpp"

namespace puma::analysis {

// The generator of sample `index` of `stream` in the run seeded by `seed`.
SplitMix64 sample_generator(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept;

// progress(done, n) after each chunk: `done` indices finished so far (increasing from call to
// call, n at the last call of a run without exceptions).
using ParallelProgress = std::function<void(std::size_t done, std::size_t n)>;

// body(i) for every i in [0, n) on `threads` threads (at least 1, at most one per chunk), in
// chunks of `chunk` consecutive indices (1 for work items as long as a whole simulation). The
// one thread pool of the analysis programs: a body must write slot i of its outputs only, and
// a reduction runs after it, in index order, so results do not depend on `threads`.
// Error policy: an exception ends its chunk (the later indices of that chunk are skipped); every
// other chunk still runs; once all threads have joined, the exception of the smallest index is
// rethrown. No exception escapes a thread. `progress`, when given, is called under a lock (it
// needs no synchronisation of its own) from any of the threads.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  std::size_t chunk = 16, const ParallelProgress& progress = {});

}  // namespace puma::analysis
