// The growth rules of docs/model.md §4.3, on hand-built bodies with hand-set decisions, and whole
// growths of hand-set genomes.
#include <gtest/gtest.h>

#include <map>

#include "develop/grow.h"
#include "develop/random_robot.h"
#include "base/error.h"
#include "hand_genome.h"

namespace evovox::develop {
namespace {

using testing::constant_genome;
using Cells = std::vector<develop::RobotCell>;

// Decisions for the grower's voxels: `special` by cell, `other` for the rest; materials unchanged
// unless the decision names one.
std::vector<Decision> decisions(const Grower& grower, const std::map<std::array<int, 3>, Decision>& special,
                                Action other = Action::None) {
  std::vector<Decision> out;
  for (int index : grower.voxels()) {
    const std::array<int, 3> cell = grower.lattice().cell(index);
    auto it = special.find(cell);
    out.push_back(it != special.end() ? it->second : Decision{other, grower.lattice().material(index)});
  }
  return out;
}

Decision remove(int material = kFat) { return {Action::Remove, material}; }

TEST(Grow, RemovalThatWouldSplitTheBodyIsSkipped) {
  Grower g;
  g.reset({{4, 5, 5, kFat}, {5, 5, 5, kFat}, {6, 5, 5, kFat}});
  EXPECT_FALSE(g.apply(decisions(g, {{{5, 5, 5}, remove()}})));
  EXPECT_EQ(g.body().cells.size(), 3u);
}

TEST(Grow, RemovalThatKeepsTheBodyWholeIsApplied) {
  // A ring of 8 around (5,5,5): removing one keeps the rest connected the long way round.
  Grower g;
  Cells ring;
  for (int y = 4; y <= 6; ++y)
    for (int x = 4; x <= 6; ++x)
      if (x != 5 || y != 5) ring.push_back({x, y, 5, kFat});
  g.reset(ring);
  EXPECT_TRUE(g.apply(decisions(g, {{{5, 4, 5}, remove()}})));
  EXPECT_EQ(g.body().cells.size(), 7u);
  // Now (5,6,5)'s removal would split what is left into two arcs.
  EXPECT_FALSE(g.apply(decisions(g, {{{5, 6, 5}, remove()}})));
  EXPECT_EQ(g.body().cells.size(), 7u);
}

TEST(Grow, RemovalThatWouldEmptyTheBodyIsSkipped) {
  Grower g;
  g.reset();
  EXPECT_FALSE(g.apply(decisions(g, {}, Action::Remove)));
  EXPECT_EQ(g.body().cells, (Cells{{5, 5, 5, kFat}}));
}

TEST(Grow, RemovalsAreAppliedOneByOneInAscendingOrder) {
  // Three in a line, all removing: the first is a leaf, then the middle one is; the last stays.
  Grower g;
  g.reset({{4, 5, 5, kFat}, {5, 5, 5, kFat}, {6, 5, 5, kFat}});
  EXPECT_TRUE(g.apply(decisions(g, {}, Action::Remove)));
  EXPECT_EQ(g.body().cells, (Cells{{6, 5, 5, kFat}}));

  // A 2x2 square with a tail: removing A makes D the only link between C and B, so D stays.
  //   C D        y=6
  //   A B E      y=5
  g.reset({{5, 5, 5, kFat}, {6, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}, {7, 5, 5, kFat}});
  EXPECT_TRUE(g.apply(decisions(g, {{{5, 5, 5}, remove()}, {{6, 6, 5}, remove()}})));
  EXPECT_EQ(g.body().cells, (Cells{{6, 5, 5, kFat}, {7, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}}));
}

TEST(Grow, AdditionIntoAnOccupiedCellIsSkipped) {
  Grower g;
  g.reset({{4, 5, 5, kFat}, {5, 5, 5, kFat}});
  EXPECT_TRUE(g.apply(decisions(g, {}, Action::AddPosX)));
  EXPECT_EQ(g.body().cells, (Cells{{4, 5, 5, kFat}, {5, 5, 5, kFat}, {6, 5, 5, kFat}}));
}

TEST(Grow, AdditionIntoACellClaimedInTheSameStepIsSkipped) {
  //   C B      y=6     A adds +x and B adds -y, both into (5,5,5): A comes first (lower cell),
  //   A .      y=5     so the new voxel is A's (hard muscle), not B's (bone).
  Grower g;
  g.reset({{4, 5, 5, kFat}, {4, 6, 5, kFat}, {5, 6, 5, kFat}});
  EXPECT_TRUE(
      g.apply(decisions(g, {{{4, 5, 5}, {Action::AddPosX, kHardMuscle}}, {{5, 6, 5}, {Action::AddNegY, kBone}}})));
  EXPECT_EQ(g.body().cells, (Cells{{4, 5, 5, kHardMuscle}, {5, 5, 5, kHardMuscle}, {4, 6, 5, kFat}, {5, 6, 5, kBone}}));
}

TEST(Grow, AdditionOutsideTheDesignSpaceIsSkipped) {
  Grower g;
  const Cells corners = {{0, 0, 0, kFat}, {10, 10, 10, kFat}};
  const Action outward[] = {Action::AddNegX, Action::AddNegY, Action::AddNegZ};
  const Action outward_far[] = {Action::AddPosX, Action::AddPosY, Action::AddPosZ};
  for (int a = 0; a < 3; ++a) {
    g.reset(corners);
    EXPECT_FALSE(g.apply(decisions(g, {{{0, 0, 0}, {outward[a], kFat}}, {{10, 10, 10}, {outward_far[a], kFat}}})));
    EXPECT_EQ(g.body().cells, corners);
  }
}

TEST(Grow, AdditionMayRefillACellEmptiedInTheSameStep) {
  Grower g;
  g.reset({{4, 5, 5, kFat}, {5, 5, 5, kFat}, {6, 5, 5, kFat}});
  EXPECT_TRUE(g.apply(decisions(g, {{{4, 5, 5}, remove()}, {{5, 5, 5}, {Action::AddNegX, kBone}}})));
  EXPECT_EQ(g.body().cells, (Cells{{4, 5, 5, kBone}, {5, 5, 5, kBone}, {6, 5, 5, kFat}}));
}

TEST(Grow, MaterialsComeFirstAndNewVoxelsTakeTheParentsNewMaterial) {
  Grower g;
  g.reset();
  EXPECT_TRUE(g.apply(decisions(g, {{{5, 5, 5}, {Action::AddPosZ, kSoftMuscle}}})));
  EXPECT_EQ(g.body().cells, (Cells{{5, 5, 5, kSoftMuscle}, {5, 5, 6, kSoftMuscle}}));
  // A material change alone is a change.
  EXPECT_TRUE(g.apply(decisions(g, {{{5, 5, 6}, {Action::None, kBone}}})));
  EXPECT_FALSE(g.apply(decisions(g, {})));
}

TEST(Grow, TheCapHolds) {
  DevelopConfig config;
  config.max_voxels = 6;
  Grower g(config);
  // Four voxels of a 2x2 plate all add +z, with room for two more.
  g.reset({{5, 5, 5, kFat}, {6, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}});
  EXPECT_TRUE(g.apply(decisions(g, {}, Action::AddPosZ)));
  // The first two parents in ascending order add; the others hit the cap.
  EXPECT_EQ(
      g.body().cells,
      (Cells{{5, 5, 5, kFat}, {6, 5, 5, kFat}, {5, 6, 5, kFat}, {6, 6, 5, kFat}, {5, 5, 6, kFat}, {6, 5, 6, kFat}}));
  // A whole growth never passes it either.
  config.max_voxels = 3;
  const GrowthResult r = grow(constant_genome(0b100, 0b10), config);
  EXPECT_EQ(r.body.cells.size(), 3u);
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    config.max_voxels = 10;
    EXPECT_LE(grow(random_genome(seed), config).body.cells.size(), 10u);
  }
}

TEST(Grow, ALineGrowsToTheEdgeOfTheDesignSpace) {
  const GrowthResult r = grow(constant_genome(0b100, 0b11));  // always "+x", hard muscle
  Cells line;
  for (int x = 5; x <= 10; ++x) line.push_back({x, 5, 5, kHardMuscle});
  EXPECT_EQ(r.body.cells, line);
  EXPECT_EQ(r.settled_at, 5);                                    // five additions, then the edge
  const GrowthResult down = grow(constant_genome(0b110, 0b00));  // always "-z", fat
  EXPECT_EQ(down.body.cells.size(), 6u);
  EXPECT_EQ(down.body.cells.front().z, 0);
}

TEST(Grow, SettledAtAndTrace) {
  Grower g;
  const GrowthResult none = g.grow(constant_genome(0, 0), true);  // fat seed stays fat: no change
  EXPECT_EQ(none.settled_at, 0);
  EXPECT_EQ(none.sizes, std::vector<int>(100, 1));
  const GrowthResult muscle = g.grow(constant_genome(0, 0b11));  // the seed turns hard muscle
  EXPECT_EQ(muscle.settled_at, 1);
  EXPECT_TRUE(muscle.sizes.empty());
  const GrowthResult line = g.grow(constant_genome(0b001, 0), true);
  EXPECT_EQ(line.sizes[0], 2);
  EXPECT_EQ(line.sizes[4], 6);
  EXPECT_EQ(line.sizes[99], 6);
}

TEST(Grow, ZeroStepsLeaveTheSeed) {
  DevelopConfig config;
  config.steps = 0;
  EXPECT_EQ(grow(random_genome(1), config).body.cells, (Cells{{5, 5, 5, kFat}}));
}

TEST(Grow, SameGenomeSameBody) {
  Grower reused;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Genome genome = random_genome(seed);
    const GrowthResult a = reused.grow(genome);
    const GrowthResult b = grow(genome);
    EXPECT_EQ(a.body, b.body);
    EXPECT_EQ(a.settled_at, b.settled_at);
    EXPECT_EQ(body_hash(a.body), body_hash(b.body));
  }
}

TEST(Grow, RandomBodiesAreConnectedSortedAndInside) {
  Grower g;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Body body = g.grow(random_genome(seed)).body;
    ASSERT_FALSE(body.cells.empty());
    for (std::size_t i = 0; i < body.cells.size(); ++i) {
      const develop::RobotCell& c = body.cells[i];
      ASSERT_TRUE(c.x >= 0 && c.x < 11 && c.y >= 0 && c.y < 11 && c.z >= 0 && c.z < 11);
      ASSERT_TRUE(c.material >= 0 && c.material < 4);
      if (i > 0) {
        ASSERT_LT(develop::cell_order(body.cells[i - 1], {11, 11, 11}), develop::cell_order(c, {11, 11, 11}));
      }
    }
    ASSERT_NE(check_validity(body), Validity::Disconnected) << "seed " << seed;
  }
}

TEST(Grow, ConfigIsValidated) {
  DevelopConfig config;
  config.design_size = 10;
  EXPECT_THROW(Grower{config}, InputError);
  config = {};
  config.max_voxels = 0;
  EXPECT_THROW(Grower{config}, InputError);
  config = {};
  config.steps = -1;
  EXPECT_THROW(Grower{config}, InputError);
}

}  // namespace
}  // namespace evovox::develop
