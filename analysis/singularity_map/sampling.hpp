// Seeded sampling that gives the same numbers on every platform and for any thread count:
// the splitmix64 generator, one generator per sample seeded from (seed, stream, index),
// and a parallel loop whose results are stored by index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma::singularity_map {

// splitmix64 (Steele, Lea & Flood, OOPSLA 2014), the generator of the library
// (puma560/internal/splitmix64.hpp): portable and exactly specified, unlike the standard
// distributions. uniform() is in [0, 1), uniform(lo, hi) in [lo, hi).
using SplitMix64 = puma::SplitMix64;

// Named streams, so the checks draw independent numbers from one --seed.
enum class Stream : std::uint64_t { determinant = 1, label_constancy = 2, cuspidality = 3 };

// The generator of sample `index` of `stream`: depends on nothing else.
SplitMix64 sample_rng(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept;

// analysis::parallel_for (analysis/common/parallel.hpp) in chunks of 64: body(i) for every i
// in [0, n) on `threads` threads (at least 1). The body must write its result to slot i only.
// Prints "label: 40% (i/n)" lines on stderr at every tenth when `progress_label` is not empty.
// Rethrows the exception of the smallest index once every thread has joined.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::string& progress_label = "");

}  // namespace puma::singularity_map
