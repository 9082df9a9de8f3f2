// The one splitmix64 (lib/puma560/internal/splitmix64.hpp): the published sequence, its
// uniform draws, and the mix function the seeding schemes of the programs use.
#include <gtest/gtest.h>

#include "puma560/internal/splitmix64.hpp"

namespace puma {
namespace {

TEST(SplitMix64, IsThePublishedSequence) {
  // Reference values of splitmix64 seeded with 0 (Vigna's splitmix64.c).
  SplitMix64 g{0};
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(g.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(g.next(), 0x06c45d188009454fULL);
  EXPECT_EQ(g.state, 3 * kSplitMix64Increment);
}

TEST(SplitMix64, NextIsTheMixOfTheAdvancedState) {
  SplitMix64 g{12345};
  for (int i = 1; i <= 5; ++i)
    EXPECT_EQ(g.next(),
              splitmix64_mix(12345 + static_cast<std::uint64_t>(i) * kSplitMix64Increment));
  EXPECT_EQ(splitmix64_mix(0), 0u);
}

TEST(SplitMix64, UniformDrawsAreTheTop53BitsInTheHalfOpenInterval) {
  SplitMix64 g{7}, h{7};
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t bits = h.next() >> 11;
    const double x = g.uniform();
    ASSERT_EQ(x, static_cast<double>(bits) * 0x1.0p-53);
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
  }
  SplitMix64 a{9}, b{9};
  for (int i = 0; i < 100; ++i) {
    const double u = b.uniform();
    ASSERT_EQ(a.uniform(-2.0, 3.0), -2.0 + 5.0 * u);
  }
}

}  // namespace
}  // namespace puma
