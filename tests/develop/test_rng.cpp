// The generator and random genomes: fixed values for seed 1, determinism, ranges.
#include <gtest/gtest.h>

#include "develop/genome.h"
#include "develop/rng.h"

namespace evovox::develop {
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

TEST(Rng, GenomeOfSeed1) {
  // weight = -1 + 2 * (next_u64() >> 11) * 2^-53, exactly representable.
  const Genome g = random_genome(1);
  EXPECT_EQ(g[0], 0x1.9f957b687e388p-2);   //  0.40584366631770097
  EXPECT_EQ(g[1], 0x1.4ed56591cd920p-5);   //  0.04087323987771385
  EXPECT_EQ(g[2], 0x1.2f89756082a40p-3);   //  0.148211400039445
  EXPECT_EQ(g[3], -0x1.bd1e3843d9960p-3);  // -0.2173427959161911
}

TEST(Rng, SameSeedSameGenomeEveryRun) {
  EXPECT_EQ(random_genome(42), random_genome(42));
  EXPECT_NE(random_genome(42), random_genome(43));
  Rng a(7), b(7);
  EXPECT_EQ(random_genome(a), random_genome(b));
  EXPECT_NE(random_genome(a), random_genome(7));  // the second genome of a stream differs
}

TEST(Rng, GenomeWeightsInRange) {
  Rng rng(3);
  double lo = 1, hi = -1;
  for (int i = 0; i < 200; ++i) {
    for (double w : random_genome(rng)) {
      lo = std::min(lo, w);
      hi = std::max(hi, w);
      ASSERT_GE(w, -1.0);
      ASSERT_LT(w, 1.0);
    }
  }
  EXPECT_LT(lo, -0.999);
  EXPECT_GT(hi, 0.999);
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
}  // namespace evovox::develop
