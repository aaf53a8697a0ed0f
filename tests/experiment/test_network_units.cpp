// The crossover units of the network genome (docs/model.md §6 step 2) and of the CPPN genome
// partition them.
#include <gtest/gtest.h>

#include <vector>

#include "develop/cppn.h"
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

TEST(CppnUnits, OneUnitPerNodePartitionsTheCppnGenome) {
  const std::vector<evolve::Unit> any = cppn_units(UnitSet::Any);
  ASSERT_EQ(any.size(), 21u);  // 8 + 8 hidden nodes, 5 outputs
  std::vector<int> cover(develop::kCppnGeneCount, 0);
  for (const evolve::Unit& u : any) {
    for (int g = u.begin; g < u.end; ++g) ++cover[g];
  }
  for (int c : cover) EXPECT_EQ(c, 1);
  EXPECT_EQ(any[0], (evolve::Unit{0, 5}));
  EXPECT_EQ(any[8], (evolve::Unit{40, 49}));
  EXPECT_EQ(any[16], (evolve::Unit{112, 121}));
  EXPECT_EQ(any[20], (evolve::Unit{148, 157}));
  EXPECT_EQ(cppn_units(UnitSet::Hidden), std::vector<evolve::Unit>(any.begin(), any.begin() + 16));
  EXPECT_EQ(cppn_units(UnitSet::Output), std::vector<evolve::Unit>(any.begin() + 16, any.end()));
  EXPECT_EQ(cppn_units(UnitSet::Genome), (std::vector<evolve::Unit>{{0, 157}}));
}

}  // namespace
}  // namespace evovox::experiment
