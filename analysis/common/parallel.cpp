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
  SplitMix64 mix2{a + index * 0x9e3779b97f4a7c15ull};
  return SplitMix64{mix2.next()};
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  std::size_t chunk) {
  const std::size_t kChunk = std::max<std::size_t>(chunk, 1);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::size_t error_index = n;
  auto worker = [&]() {
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) {
        try {
          body(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          if (i < error_index) {
            error_index = i;
            error = std::current_exception();
          }
          break;
        }
      }
    }
  };
  const int k = std::max(1, std::min<int>(threads, static_cast<int>((n + kChunk - 1) / kChunk)));
  std::vector<std::thread> pool;
  for (int t = 1; t < k; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace puma::analysis
