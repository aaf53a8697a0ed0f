// Random genomes: fixed values for seed 1, determinism, ranges.
#include <algorithm>

#include <gtest/gtest.h>

#include "base/rng.h"
#include "develop/genome.h"

namespace evovox::develop {
namespace {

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

}  // namespace
}  // namespace evovox::develop
