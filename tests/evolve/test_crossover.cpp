// Unit-wise BLX-α (docs/model.md §6 step 2): genes stay in [-1, 1] and in the BLX interval; only the
// chosen unit changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "develop/genome.h"  // the genome size of the tests
#include "base/rng.h"
#include "evolve/afp.h"
#include "evolve/crossover.h"

namespace evovox::evolve {
namespace {

TEST(Crossover, UniformUnitsCoverTheGenes) {
  EXPECT_EQ(uniform_units(8, 3), (std::vector<Unit>{{0, 3}, {3, 6}, {6, 8}}));
}

TEST(Crossover, BlxGenesStayInTheIntersectedInterval) {
  Rng rng(11);
  for (double alpha : {0.0, 0.5, 2.0}) {
    double lowest = 1, highest = -1;
    for (int i = 0; i < 20000; ++i) {
      const double x1 = rng.uniform(-1, 1), x2 = rng.uniform(-1, 1);
      const double lo = std::min(x1, x2), hi = std::max(x1, x2), spread = alpha * (hi - lo);
      const double child = blx_gene(x1, x2, alpha, -1.0, 1.0, rng);
      ASSERT_GE(child, std::max(-1.0, lo - spread)) << x1 << " " << x2;
      ASSERT_LE(child, std::min(1.0, hi + spread)) << x1 << " " << x2;
      lowest = std::min(lowest, child);
      highest = std::max(highest, child);
    }
    if (alpha > 0) {
      // The interval reaches past the parents: the whole [-1, 1] range is used.
      EXPECT_LT(lowest, -0.99);
      EXPECT_GT(highest, 0.99);
    }
  }
  // Parents at the bounds: the extension is cut at [-1, 1].
  for (int i = 0; i < 1000; ++i) {
    const double c = blx_gene(-1.0, 1.0, 0.5, -1.0, 1.0, rng);
    EXPECT_GE(c, -1.0);
    EXPECT_LE(c, 1.0);
  }
  EXPECT_EQ(blx_gene(0.25, 0.25, 0.5, -1.0, 1.0, rng), 0.25);  // equal parents: their value
}

TEST(Crossover, BlxSpreadsAroundTheParents) {
  // x1 = -0.1, x2 = 0.1, alpha 0.5: uniform in [-0.2, 0.2]; the mean is near 0 and both tails used.
  Rng rng(5);
  double sum = 0;
  int outside = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double c = blx_gene(-0.1, 0.1, 0.5, -1.0, 1.0, rng);
    sum += c;
    outside += c < -0.1 || c > 0.1;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(static_cast<double>(outside) / n, 0.5, 0.02);  // half of [-0.2, 0.2] lies outside [lo, hi]
}

TEST(Crossover, OnlyTheChosenUnitChanges) {
  Rng rng(3);
  const Genes p1 = random_genes(develop::kGenomeSize, -1, 1, rng);
  const Genes p2 = random_genes(develop::kGenomeSize, -1, 1, rng);
  const Unit unit{161, 182};  // output unit 1 of the network genome
  const Genes child = blx_unit(p1, p2, unit, 0.5, -1.0, 1.0, rng);
  for (int g = 0; g < develop::kGenomeSize; ++g) {
    if (g < unit.begin || g >= unit.end) {
      EXPECT_EQ(child[g], p1[g]) << g;
    } else {
      const double lo = std::min(p1[g], p2[g]), hi = std::max(p1[g], p2[g]);
      EXPECT_GE(child[g], std::max(-1.0, lo - 0.5 * (hi - lo)));
      EXPECT_LE(child[g], std::min(1.0, hi + 0.5 * (hi - lo)));
      EXPECT_NE(child[g], p1[g]);
    }
  }
}

}  // namespace
}  // namespace evovox::evolve
