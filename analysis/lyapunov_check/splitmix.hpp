// Portable random streams: splitmix64 seeded by (seed, stream, index), so every random state
// is a function of those three numbers alone and results do not depend on --threads.
#pragma once

#include <cstdint>

namespace puma::lyapunov {

class SplitMix {
 public:
  SplitMix(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
      : s_(seed * 0x9E3779B97F4A7C15ULL ^ (stream + 1) * 0xBF58476D1CE4E5B9ULL ^
           (index + 1) * 0x94D049BB133111EBULL) {
    next();
    next();
  }
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t s_;
};

}  // namespace puma::lyapunov
