#include "parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace puma::analysis {

SplitMix64 sample_generator(std::uint64_t seed, std::uint64_t stream,
                            std::uint64_t index) noexcept {
  // Two rounds of mixing separate neighbouring (seed, stream, index) triples.
  SplitMix64 mix{seed};
  const std::uint64_t a = mix.next() ^ (stream * 0xd1b54a32d192ed03ull);
  SplitMix64 mix2{a + index * kSplitMix64Increment};
  return SplitMix64{mix2.next()};
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  std::size_t chunk, const ParallelProgress& progress) {
  const std::size_t kChunk = std::max<std::size_t>(chunk, 1);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards error, error_index, done and the progress calls
  std::exception_ptr error;
  std::size_t error_index = n;
  std::size_t done = 0;
  auto keep_error = [&](std::size_t i) {  // under the lock
    if (i < error_index) {
      error_index = i;
      error = std::current_exception();
    }
  };
  auto worker = [&]() {
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) {
        try {
          body(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(mutex);
          keep_error(i);
          break;
        }
      }
      if (!progress) continue;
      const std::lock_guard<std::mutex> lock(mutex);
      done += end - begin;
      try {
        progress(done, n);
      } catch (...) {
        keep_error(end - 1);
      }
    }
  };
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  const int k = static_cast<int>(
      std::clamp<std::size_t>(chunks, 1, static_cast<std::size_t>(std::max(1, threads))));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(k - 1));
  for (int t = 1; t < k; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace puma::analysis
