// The random streams of lyapunov_check (splitmix.hpp) on the library's one splitmix64: the
// sequence of (seed, stream, index) is the one of the generator class it replaced.
#include <gtest/gtest.h>

#include "splitmix.hpp"

namespace puma::lyapunov {
namespace {

TEST(LyapunovStreams, AreTheSequencesOfTheFormerGenerator) {
  // Drawn from the former puma::lyapunov::SplitMix(11, 7, 3).
  SplitMix64 g = stream_generator(11, 7, 3);
  EXPECT_EQ(g.next(), 0x047aef371082d6c6ULL);
  EXPECT_EQ(g.next(), 0x4de4827e57095eaeULL);
  EXPECT_EQ(g.uniform(), 0x1.9212967645f7ep-2);
}

TEST(LyapunovStreams, NeighbouringIndicesAndStreamsDiffer) {
  EXPECT_NE(stream_generator(11, 7, 3).next(), stream_generator(11, 7, 4).next());
  EXPECT_NE(stream_generator(11, 7, 3).next(), stream_generator(11, 8, 3).next());
  EXPECT_NE(stream_generator(11, 7, 3).next(), stream_generator(12, 7, 3).next());
}

}  // namespace
}  // namespace puma::lyapunov
