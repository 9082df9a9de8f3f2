// The one parallel map of the analysis programs (analysis/common/parallel.hpp): every index once,
// results independent of the thread count, and its error policy (the exception of the smallest
// index, rethrown after every thread has joined; the other chunks still run).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "parallel.hpp"

namespace {

using puma::analysis::parallel_for;

// Slot i: a few draws of the generator of sample i (a stand-in for a sampled analysis).
std::vector<std::uint64_t> sampled(std::size_t n, int threads, std::size_t chunk) {
  std::vector<std::uint64_t> out(n);
  parallel_for(
      n, threads,
      [&](std::size_t i) {
        puma::SplitMix64 g = puma::analysis::sample_generator(42, 3, i);
        out[i] = g.next() ^ (g.next() >> 7);
      },
      chunk);
  return out;
}

TEST(ParallelFor, RunsEveryIndexExactlyOnceForOneToFourThreads) {
  for (int threads = 1; threads <= 4; ++threads) {
    for (std::size_t chunk : {1, 7, 16, 1000}) {
      std::vector<std::atomic<int>> runs(503);
      parallel_for(
          runs.size(), threads, [&](std::size_t i) { ++runs[i]; }, chunk);
      for (std::size_t i = 0; i < runs.size(); ++i)
        ASSERT_EQ(runs[i].load(), 1)
            << "index " << i << ", threads " << threads << ", chunk " << chunk;
    }
  }
}

TEST(ParallelFor, ResultsAreTheSameForOneToFourThreads) {
  const std::vector<std::uint64_t> one = sampled(1000, 1, 16);
  // Distinct samples: the slots hold the draws of their own index, not copies of one.
  EXPECT_NE(one[0], one[1]);
  EXPECT_NE(one[1], one[999]);
  for (int threads = 2; threads <= 4; ++threads) {
    for (std::size_t chunk : {1, 16, 64}) EXPECT_EQ(sampled(1000, threads, chunk), one);
  }
}

TEST(ParallelFor, NoIndexNoCall) {
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, ANonPositiveThreadCountRunsOnTheCallingThread) {
  std::vector<int> runs(40, 0);  // not atomic: one thread only
  parallel_for(
      runs.size(), 0, [&](std::size_t i) { ++runs[i]; }, 3);
  parallel_for(
      runs.size(), -2, [&](std::size_t i) { ++runs[i]; }, 3);
  for (int r : runs) EXPECT_EQ(r, 2);
}

TEST(ParallelFor, RethrowsTheExceptionOfTheSmallestIndexForOneToFourThreads) {
  for (int threads = 1; threads <= 4; ++threads) {
    // Indices 5, 300 and 901 throw. With several threads index 5 waits until the other two
    // have thrown, so the exception of the smallest index is the last one in time: a "first
    // in time" policy fails here, and so does one that stops the other chunks (the wait then
    // gives up after its bound and the runs below are missing).
    std::vector<std::atomic<int>> runs(1000);
    std::atomic<int> thrown{0};
    try {
      parallel_for(
          runs.size(), threads,
          [&](std::size_t i) {
            ++runs[i];
            if (i == 5 && threads > 1) {
              for (long spin = 0; thrown.load() < 2 && spin < 100000000; ++spin)
                std::this_thread::yield();
            }
            if (i == 901 || i == 300 || i == 5) {
              ++thrown;
              throw std::domain_error(std::to_string(i));
            }
          },
          10);
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::domain_error& e) {
      EXPECT_EQ(std::string(e.what()), "5") << "threads " << threads;
    }
    EXPECT_EQ(thrown.load(), 3) << "threads " << threads;
    // The rest of each failing chunk is skipped; every other index has run once.
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const bool skipped = (i > 5 && i < 10) || (i > 300 && i < 310) || (i > 901 && i < 910);
      ASSERT_EQ(runs[i].load(), skipped ? 0 : 1) << "index " << i << ", threads " << threads;
    }
  }
}

TEST(ParallelFor, KeepsTheTypeOfANonStandardException) {
  struct NotAStdException {
    int index;
  };
  for (int threads = 1; threads <= 4; ++threads) {
    try {
      parallel_for(
          64, threads,
          [](std::size_t i) {
            if (i % 9 == 4) throw NotAStdException{static_cast<int>(i)};
          },
          1);
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const NotAStdException& e) {
      EXPECT_EQ(e.index, 4);
    }
  }
}

TEST(ParallelFor, ProgressCountsUpToNUnderOneLock) {
  for (int threads = 1; threads <= 4; ++threads) {
    std::vector<std::size_t> seen;  // not synchronised: parallel_for serialises the calls
    parallel_for(
        100, threads, [](std::size_t) {}, 7,
        [&](std::size_t done, std::size_t n) {
          EXPECT_EQ(n, 100u);
          seen.push_back(done);
        });
    ASSERT_EQ(seen.size(), 15u);  // ceil(100 / 7) chunks
    for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_LT(seen[k - 1], seen[k]);
    EXPECT_EQ(seen.back(), 100u);
  }
}

TEST(ParallelFor, AnExceptionOfTheProgressCallbackIsRethrown) {
  EXPECT_THROW(parallel_for(
                   10, 2, [](std::size_t) {}, 5,
                   [](std::size_t done, std::size_t) {
                     if (done == 10) throw std::runtime_error("progress");
                   }),
               std::runtime_error);
}

}  // namespace
