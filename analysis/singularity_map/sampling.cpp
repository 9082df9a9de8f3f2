#include "sampling.hpp"

#include <cstdio>

#include "parallel.hpp"

#include <fmt/format.h>

namespace puma::singularity_map {

SplitMix64 sample_rng(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept {
  return analysis::sample_generator(seed, static_cast<std::uint64_t>(stream), index);
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::string& progress_label) {
  constexpr std::size_t kChunk = 64;
  if (progress_label.empty()) {
    analysis::parallel_for(n, threads, body, kChunk);
    return;
  }
  int reported_tenth = 0;  // the calls are serialised by analysis::parallel_for
  analysis::parallel_for(n, threads, body, kChunk, [&](std::size_t done, std::size_t total) {
    const int tenth = static_cast<int>(10 * done / total);
    if (tenth <= reported_tenth) return;
    reported_tenth = tenth;
    fmt::print(stderr, "{}: {}% ({}/{})\n", progress_label, 10 * tenth, done, total);
  });
}

}  // namespace puma::singularity_map
