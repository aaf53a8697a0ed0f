// The crossover units of the network genome (docs/model.md §6 step 2) partition it.
#include <gtest/gtest.h>

#include <vector>

#include "develop/genome.h"
#include "experiment/network_units.h"

namespace evovox::experiment {
namespace {

TEST(NetworkUnits, PartitionTheGenome) {
  const std::vector<evolve::Unit> any = network_units(UnitSet::Any);
  ASSERT_EQ(any.size(), 25u);
  std::vector<int> cover(develop::kGenomeSize, 0);
  for (const evolve::Unit& u : any) {
    for (int g = u.begin; g < u.end; ++g) ++cover[g];
  }
  for (int c : cover) EXPECT_EQ(c, 1);
  EXPECT_EQ(any[0], (evolve::Unit{0, 7}));
  EXPECT_EQ(any[19], (evolve::Unit{133, 140}));
  EXPECT_EQ(any[20], (evolve::Unit{140, 161}));
  EXPECT_EQ(any[24], (evolve::Unit{224, 245}));
  EXPECT_EQ(network_units(UnitSet::Hidden).size(), 20u);
  EXPECT_EQ(network_units(UnitSet::Output).size(), 5u);
  EXPECT_EQ(network_units(UnitSet::Output)[0], (evolve::Unit{140, 161}));
  EXPECT_EQ(network_units(UnitSet::Genome), (std::vector<evolve::Unit>{{0, 245}}));
}

}  // namespace
}  // namespace evovox::experiment
