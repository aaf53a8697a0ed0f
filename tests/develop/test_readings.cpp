// The growth readings of docs/readings.md (develop.morphogen_divisor, develop.bias_units,
// develop.materials, develop.removals): each changes what docs/model.md §4 says it does, and
// nothing else.
#include <gtest/gtest.h>

#include <map>

#include "develop/body.h"
#include "develop/grow.h"
#include "develop/network.h"
#include "hand_genome.h"

namespace evovox::develop {
namespace {

using Cells = std::vector<develop::RobotCell>;

DevelopConfig with(void (*set)(DevelopConfig&)) {
  DevelopConfig c;
  set(c);
  return c;
}

TEST(Readings, OccupiedDivisorGivesSharesOfTheOccupiedNeighbours) {
  Lattice l(11);
  const int c = l.index(5, 5, 5);
  l.set(c, kBone);
  l.set(l.index(6, 5, 5), kHardMuscle);  // face
  l.set(l.index(5, 4, 5), kSoftMuscle);  // face
  l.set(l.index(6, 6, 5), kHardMuscle);  // edge
  l.set(l.index(4, 4, 4), kBone);        // corner
  l.set(l.index(5, 5, 6), kFat);         // face
  const auto moore = l.morphogens(c, Neighbourhood::Moore26, MorphogenDivisor::Occupied);
  EXPECT_DOUBLE_EQ(moore[0], 3.0 / 5);
  EXPECT_DOUBLE_EQ(moore[1], 2.0 / 5);
  const auto face = l.morphogens(c, Neighbourhood::Face6, MorphogenDivisor::Occupied);
  EXPECT_DOUBLE_EQ(face[0], 2.0 / 3);
  EXPECT_DOUBLE_EQ(face[1], 1.0 / 3);
  // The default divides by the 26 cells whether occupied or not.
  const auto cells = l.morphogens(c, Neighbourhood::Moore26);
  EXPECT_DOUBLE_EQ(cells[0], 3.0 / 26);
  EXPECT_DOUBLE_EQ(cells[1], 2.0 / 26);
}

TEST(Readings, OccupiedDivisorOfALoneVoxelIsZero) {
  Lattice l(11);
  l.set(l.index(5, 5, 5), kFat);
  const auto m = l.morphogens(l.index(5, 5, 5), Neighbourhood::Moore26, MorphogenDivisor::Occupied);
  EXPECT_EQ(m[0], 0.0);
  EXPECT_EQ(m[1], 0.0);
}

TEST(Readings, GrowerPassesTheDivisorToTheInputs) {
  Grower g(with([](DevelopConfig& c) { c.morphogen_divisor = MorphogenDivisor::Occupied; }));
  g.reset({{5, 5, 5, kFat}, {6, 5, 5, kHardMuscle}, {4, 5, 5, kBone}, {5, 6, 5, kFat}});
  const NetworkInputs in = g.inputs(g.lattice().index(5, 5, 5), 0);
  EXPECT_DOUBLE_EQ(in[kInMuscle], 1.0 / 3);
  EXPECT_DOUBLE_EQ(in[kInPassive], 2.0 / 3);
}

// The genes a network's outputs depend on, at inputs where every unit is active: a gene counts if
// changing it changes some output.
int genes_in_use(bool output_bias) {
  Genome g;
  g.fill(0.1);
  const NetworkInputs in = {0.5, 0.2, 0.3, 0.4, 0.1, 0.2};
  const NetworkOutputs base = evaluate(g, in, output_bias);
  int used = 0;
  for (int i = 0; i < kGenomeSize; ++i) {
    Genome h = g;
    h[static_cast<std::size_t>(i)] += 0.25;
    used += evaluate(h, in, output_bias) != base ? 1 : 0;
  }
  return used;
}

TEST(Readings, BiasUnitsInputOnlyUses240Genes) {
  EXPECT_EQ(genes_in_use(true), 245);
  EXPECT_EQ(genes_in_use(false), 240);
}

TEST(Readings, BiasUnitsInputOnlyIsTheNetworkWithZeroOutputBiases) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Genome g = random_genome(rng);
    Genome zeroed = g;
    for (int o = 0; o < kOutputs; ++o) zeroed[output_weight_index(o, kHidden)] = 0.0;
    const NetworkInputs in = {rng.uniform(0, 1),  rng.uniform(-1, 1), rng.uniform(-1, 1),
                              rng.uniform(-1, 1), rng.uniform(0, 1),  rng.uniform(0, 1)};
    EXPECT_EQ(evaluate(g, in, false), evaluate(zeroed, in, true));
  }
  // And whole growths: the 240-gene reading grows what the zeroed genome grows by default.
  const DevelopConfig input_only = with([](DevelopConfig& c) { c.bias_units = BiasUnits::Input; });
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Genome zeroed = random_genome(seed);
    for (int o = 0; o < kOutputs; ++o) zeroed[output_weight_index(o, kHidden)] = 0.0;
    EXPECT_EQ(grow(random_genome(seed), input_only).body, grow(zeroed).body) << "seed " << seed;
  }
}

TEST(Readings, MaterialsWhenAddedNeverChange) {
  Grower g(with([](DevelopConfig& c) { c.materials = MaterialUpdate::WhenAdded; }));
  g.reset({{5, 5, 5, kFat}, {6, 5, 5, kBone}});
  // Both voxels name hard muscle; the second also adds at +x: only the new voxel is hard muscle.
  const std::vector<Decision> d = {{Action::None, kHardMuscle}, {Action::AddPosX, kHardMuscle}};
  EXPECT_TRUE(g.apply(d));
  EXPECT_EQ(g.body().cells, (Cells{{5, 5, 5, kFat}, {6, 5, 5, kBone}, {7, 5, 5, kHardMuscle}}));
}

TEST(Readings, MaterialsWhenAddedHoldThroughWholeGrowths) {
  // Every voxel keeps the material it has when it first appears (the seed: after step 0), in
  // every growth step of 30 random genomes; by default some voxel changes.
  for (MaterialUpdate mode : {MaterialUpdate::WhenAdded, MaterialUpdate::EveryStep}) {
    Grower g(with(mode == MaterialUpdate::WhenAdded ? +[](DevelopConfig& c) { c.materials = MaterialUpdate::WhenAdded; }
                                                    : +[](DevelopConfig&) {}));
    int changes = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      const Genome genome = random_genome(seed);
      g.reset();
      std::map<int, int> first;  // lattice index -> material when first seen
      for (int n = 0; n < g.config().steps; ++n) {
        g.step(genome, n);
        for (int index : g.voxels()) {
          const auto [it, added] = first.emplace(index, g.lattice().material(index));
          changes += !added && it->second != g.lattice().material(index) ? 1 : 0;
        }
      }
    }
    if (mode == MaterialUpdate::WhenAdded) {
      EXPECT_EQ(changes, 0);
    } else {
      EXPECT_GT(changes, 0);
    }
  }
}

// A 2x2 square; A and D (diagonal) remove themselves.
//   C D    y=6
//   A B    y=5
const Cells kSquare = {{5, 5, 5, kFat}, {6, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}};
const std::vector<Decision> kDiagonalRemovals = {
    {Action::Remove, kFat}, {Action::None, kFat}, {Action::None, kFat}, {Action::Remove, kFat}};

TEST(Readings, RemovalsOneByOneSkipTheOneThatWouldSplit) {
  Grower g;
  g.reset(kSquare);
  EXPECT_TRUE(g.apply(kDiagonalRemovals));
  EXPECT_EQ(g.body().cells, (Cells{{6, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}}));
  EXPECT_FALSE(g.split());
}

TEST(Readings, RemovalsTogetherSplitTheBody) {
  Grower g(with([](DevelopConfig& c) { c.removals = Removals::Together; }));
  g.reset(kSquare);
  EXPECT_TRUE(g.apply(kDiagonalRemovals));
  EXPECT_EQ(g.body().cells, (Cells{{6, 5, 5, kFat}, {5, 6, 5, kFat}}));
  EXPECT_TRUE(g.split());
  EXPECT_EQ(check_validity(g.body()), Validity::Disconnected);
}

TEST(Readings, RemovalsTogetherNeverEmptyTheBody) {
  Grower g(with([](DevelopConfig& c) { c.removals = Removals::Together; }));
  g.reset(kSquare);
  EXPECT_FALSE(g.apply(std::vector<Decision>(4, Decision{Action::Remove, kFat})));
  EXPECT_EQ(g.body().cells, kSquare);
}

TEST(Readings, ASplitEndsTheGrowthAndTheBodyIsInvalid) {
  const DevelopConfig together = with([](DevelopConfig& c) { c.removals = Removals::Together; });
  Grower g(together);
  int splits = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const GrowthResult r = g.grow(random_genome(seed), true);
    if (r.split_at == 0) {
      EXPECT_NE(check_validity(r.body), Validity::Disconnected) << "seed " << seed;
      continue;
    }
    ++splits;
    EXPECT_EQ(check_validity(r.body), Validity::Disconnected) << "seed " << seed;
    EXPECT_EQ(r.sizes.size(), static_cast<std::size_t>(r.split_at));  // no step after the split
    // Checked one by one, the same genome grows one body.
    EXPECT_NE(check_validity(grow(random_genome(seed)).body), Validity::Disconnected) << "seed " << seed;
  }
  EXPECT_GT(splits, 0);
}

}  // namespace
}  // namespace evovox::develop
