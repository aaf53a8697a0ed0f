// The generator: fixed values for seed 1 and the range of below().
#include <gtest/gtest.h>

#include "base/rng.h"

namespace evovox {
namespace {

// The expected values below were computed from the published definitions of splitmix64 and
// xoshiro256** with exact integer arithmetic (an independent Python transcription, see
// docs/develop.md), not by running this code.
TEST(Rng, Splitmix64FromSeed1) {
  std::uint64_t state = 1;
  EXPECT_EQ(splitmix64(state), 0x910a2dec89025cc1ULL);
  EXPECT_EQ(splitmix64(state), 0xbeeb8da1658eec67ULL);
  EXPECT_EQ(splitmix64(state), 0xf893a2eefb32555eULL);
  EXPECT_EQ(splitmix64(state), 0x71c18690ee42c90bULL);
}

TEST(Rng, Seed1StateAndFirstOutputs) {
  Rng rng(1);
  EXPECT_EQ(rng.state()[0], 0x910a2dec89025cc1ULL);
  EXPECT_EQ(rng.state()[3], 0x71c18690ee42c90bULL);
  EXPECT_EQ(rng.next_u64(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(rng.next_u64(), 0x853b559647364ceaULL);
  EXPECT_EQ(rng.next_u64(), 0x92f89756082a4514ULL);
  EXPECT_EQ(rng.next_u64(), 0x642e1c7bc266a3a7ULL);
}

TEST(Rng, BelowIsInRangeAndCoversIt) {
  Rng rng(5);
  int seen[7] = {};
  for (int i = 0; i < 7000; ++i) {
    const std::uint64_t v = rng.below(7);
    ASSERT_LT(v, 7u);
    ++seen[v];
  }
  for (int count : seen) EXPECT_GT(count, 800);
}

}  // namespace
}  // namespace evovox
