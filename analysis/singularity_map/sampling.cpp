#include "sampling.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <fmt/format.h>

namespace puma::singularity_map {

SplitMix64 sample_rng(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept {
  // Two rounds of mixing separate neighbouring (seed, stream, index) triples.
  SplitMix64 mix{seed};  // an aggregate: braces (clang 14 has no C++20 paren aggregate init)
  const std::uint64_t a = mix.next() ^ (static_cast<std::uint64_t>(stream) * 0xd1b54a32d192ed03ull);
  SplitMix64 mix2{a + index * 0x9e3779b97f4a7c15ull};
  return SplitMix64{mix2.next()};
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::string& progress_label) {
  constexpr std::size_t kChunk = 64;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<int> reported_tenth{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      try {
        for (std::size_t i = begin; i < end; ++i) body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(n);
        return;
      }
      const std::size_t d = done.fetch_add(end - begin) + (end - begin);
      if (progress_label.empty()) continue;
      const int tenth = static_cast<int>(10 * d / n);
      int seen = reported_tenth.load();
      while (tenth > seen && !reported_tenth.compare_exchange_weak(seen, tenth)) {
      }
      if (tenth > seen) fmt::print(stderr, "{}: {}% ({}/{})\n", progress_label, 10 * tenth, d, n);
    }
  };
  const int k = std::max(1, std::min<int>(threads, static_cast<int>((n + kChunk - 1) / kChunk)));
  std::vector<std::thread> pool;
  for (int t = 1; t < k; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace puma::singularity_map
