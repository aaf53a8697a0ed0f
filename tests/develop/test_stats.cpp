// Bodies of 1,000 random genomes, with loose bounds (the full figures are in docs/develop.md,
// from `evovox develop --stats 1000`).
#include <gtest/gtest.h>

#include "develop/stats.h"

namespace evovox::develop {
namespace {

TEST(RandomGenomes, SizesMaterialsAndInvalidShare) {
  const RandomGenomeStats s = random_genome_stats(1, 1000);
  ASSERT_EQ(s.genomes(), 1000);
  // Sizes: mostly small (a voxel adds at most one voxel per step, and neighbours tend to act
  // alike), but a spread from the lone seed to a few hundred.
  EXPECT_EQ(s.size_quantile(0.0), 1);
  EXPECT_GE(s.size_quantile(0.5), 2);
  EXPECT_LE(s.size_quantile(0.5), 30);
  EXPECT_GE(s.mean_size(), 5);
  EXPECT_LE(s.mean_size(), 60);
  EXPECT_GE(s.size_quantile(1.0), 100);
  EXPECT_LE(s.size_quantile(1.0), 1331);
  // Every material appears in a sizeable share of voxels.
  long total = 0;
  for (long v : s.voxels_per_material) total += v;
  for (int m = 0; m < 4; ++m) {
    const double share = static_cast<double>(s.voxels_per_material[m]) / total;
    EXPECT_GT(share, 0.05) << material_name(m);
    EXPECT_LT(share, 0.6) << material_name(m);
  }
  // About half the bodies have no muscle; none is ever split (removals keep bodies whole).
  EXPECT_GT(s.invalid_share(), 0.3);
  EXPECT_LT(s.invalid_share(), 0.7);
  EXPECT_EQ(s.disconnected, 0);
  EXPECT_FALSE(format_stats(s).empty());
}

}  // namespace
}  // namespace evovox::develop
