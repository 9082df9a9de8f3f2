// splitmix64 (Steele, Lea & Flood, OOPSLA 2014; Vigna's splitmix64.c): the one random
// generator of the library, its programs and its tests. Tiny, portable and exactly specified:
// the same sequence on every platform, unlike the standard distributions. Internal (not
// installed): no public header includes it.
#pragma once

#include <cstdint>

namespace puma {

// The splitmix64 output function: a bijective mix of 64 bits (also a good hash of a counter).
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The increment of the splitmix64 state (2^64 / golden ratio, odd).
inline constexpr std::uint64_t kSplitMix64Increment = 0x9e3779b97f4a7c15ULL;

struct SplitMix64 {
  std::uint64_t state;
  constexpr std::uint64_t next() noexcept { return splitmix64_mix(state += kSplitMix64Increment); }
  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  constexpr double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
};

}  // namespace puma
