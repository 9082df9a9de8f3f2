// What both benchmark files share: the seeded states (how many, their seed, the tool) and the
// timed loop that cycles through them, so that no benchmark sees one input only.
#pragma once

#include <cstdint>

#include <benchmark/benchmark.h>

namespace puma_bench {

inline constexpr int kStates = 1024;  // a power of two: the index wraps with a mask
inline constexpr std::uint64_t kSeed = 560;
inline constexpr double kToolLength_m = 0.1;

inline int next(int i) { return (i + 1) & (kStates - 1); }

// Times `call(i)`, i cycling through the states; what it returns is kept from the optimiser.
template <class Call>
void time_cycled(benchmark::State& state, Call call) {
  int i = 0;
  for ([[maybe_unused]] auto _ : state) {
    auto result = call(i);
    benchmark::DoNotOptimize(result);
    i = next(i);
  }
}

// Times a KDL solver the same way: `solve(i)` writes into an output the caller owns (its
// data at `output`) and returns KDL's status; both are kept, and the memory is clobbered so
// that the write is not elided.
template <class Solve>
void time_cycled_kdl(benchmark::State& state, const void* output, Solve solve) {
  int i = 0;
  for ([[maybe_unused]] auto _ : state) {
    int rc = solve(i);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(output);
    benchmark::ClobberMemory();
    i = next(i);
  }
}

}  // namespace puma_bench
