// Portable random streams: the library's splitmix64 (puma560/internal/splitmix64.hpp) seeded by
// (seed, stream, index), so every random state is a function of those three numbers alone and
// results do not depend on --threads.
#pragma once

#include <cstdint>

#include "puma560/internal/splitmix64.hpp"

namespace puma::lyapunov {

// The generator of sample `index` of `stream`: the three numbers mixed by splitmix64's
// multipliers, then two draws discarded.
inline SplitMix64 stream_generator(std::uint64_t seed, std::uint64_t stream,
                                   std::uint64_t index) noexcept {
  SplitMix64 g{seed * kSplitMix64Increment ^ (stream + 1) * 0xBF58476D1CE4E5B9ULL ^
               (index + 1) * 0x94D049BB133111EBULL};
  g.next();
  g.next();
  return g;
}

}  // namespace puma::lyapunov
