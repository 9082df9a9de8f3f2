// Seeded sampling that gives the same numbers on every platform and for any thread count:
// the splitmix64 generator, one generator per sample seeded from (seed, stream, index),
// and a parallel loop whose results are stored by index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace puma::singularity_map {

// splitmix64 (Steele, Lea & Flood, OOPSLA 2014): a 64-bit counter passed through a fixed
// mixing function. Portable and exactly specified, unlike the standard distributions.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) noexcept : state_(state) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1): the top 53 bits as a double.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

// Named streams, so the checks draw independent numbers from one --seed.
enum class Stream : std::uint64_t { determinant = 1, label_constancy = 2, cuspidality = 3 };

// The generator of sample `index` of `stream`: depends on nothing else.
SplitMix64 sample_rng(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept;

// Runs body(i) for every i in [0, n) on `threads` threads (at least 1). The body must
// write its result to slot i only. Prints "label: 40% (i/n)" lines on stderr at every
// tenth when `progress_label` is not empty. Rethrows the first exception of a body.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::string& progress_label = "");

}  // namespace puma::singularity_map
