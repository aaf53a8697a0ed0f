// Network inputs: time, positions normalised at the design-space corners, morphogens of
// hand-built neighbourhoods.
#include <gtest/gtest.h>

#include "develop/grow.h"
#include "develop/lattice.h"

namespace evovox::develop {
namespace {

TEST(Inputs, PositionsAtTheCornersAndCentre) {
  Grower grower;
  grower.reset({{0, 0, 0, kFat}, {10, 10, 10, kFat}, {5, 5, 5, kFat}, {10, 0, 5, kFat}});
  const Lattice& l = grower.lattice();
  NetworkInputs in = grower.inputs(l.index(0, 0, 0), 0);
  EXPECT_EQ(in[kInX], -1.0);
  EXPECT_EQ(in[kInY], -1.0);
  EXPECT_EQ(in[kInZ], -1.0);
  in = grower.inputs(l.index(10, 10, 10), 0);
  EXPECT_EQ(in[kInX], 1.0);
  EXPECT_EQ(in[kInY], 1.0);
  EXPECT_EQ(in[kInZ], 1.0);
  in = grower.inputs(l.index(5, 5, 5), 0);
  EXPECT_EQ(in[kInX], 0.0);
  EXPECT_EQ(in[kInZ], 0.0);
  in = grower.inputs(l.index(10, 0, 5), 0);
  EXPECT_EQ(in[kInX], 1.0);
  EXPECT_EQ(in[kInY], -1.0);
  EXPECT_EQ(in[kInZ], 0.0);
}

TEST(Inputs, PositionsOfEveryCoordinate) {
  const DevelopConfig config;
  for (int i = 0; i < 11; ++i) EXPECT_DOUBLE_EQ(position_input(i, config), (i - 5) / 5.0);
  DevelopConfig unit;
  unit.position_input = PositionInput::Unit;
  EXPECT_EQ(position_input(0, unit), 0.0);
  EXPECT_EQ(position_input(10, unit), 1.0);
  EXPECT_DOUBLE_EQ(position_input(3, unit), 0.3);
  DevelopConfig small;
  small.design_size = 5;
  EXPECT_EQ(position_input(0, small), -1.0);
  EXPECT_EQ(position_input(2, small), 0.0);
  EXPECT_EQ(position_input(4, small), 1.0);
}

TEST(Inputs, TimeRisesFromZero) {
  Grower grower;
  grower.reset();
  const int centre = grower.lattice().index(5, 5, 5);
  EXPECT_EQ(grower.inputs(centre, 0)[kInT], 0.0);
  EXPECT_DOUBLE_EQ(grower.inputs(centre, 50)[kInT], 0.5);
  EXPECT_DOUBLE_EQ(grower.inputs(centre, 99)[kInT], 0.99);
}

TEST(Inputs, MorphogensOfAHandBuiltNeighbourhood) {
  Lattice l(11);
  const int c = l.index(5, 5, 5);
  l.set(c, kBone);                       // the voxel itself never counts
  l.set(l.index(6, 5, 5), kHardMuscle);  // face
  l.set(l.index(5, 4, 5), kSoftMuscle);  // face
  l.set(l.index(6, 6, 5), kHardMuscle);  // edge
  l.set(l.index(4, 4, 4), kBone);        // corner
  l.set(l.index(5, 5, 6), kFat);         // face
  l.set(l.index(7, 5, 5), kHardMuscle);  // two cells away: outside the neighbourhood
  auto m = l.morphogens(c, Neighbourhood::Moore26);
  EXPECT_DOUBLE_EQ(m[0], 3.0 / 26);
  EXPECT_DOUBLE_EQ(m[1], 2.0 / 26);
  m = l.morphogens(c, Neighbourhood::Face6);
  EXPECT_DOUBLE_EQ(m[0], 2.0 / 6);
  EXPECT_DOUBLE_EQ(m[1], 1.0 / 6);
}

TEST(Inputs, MorphogensOfAFullNeighbourhood) {
  Lattice l(11);
  for (int z = 4; z <= 6; ++z)
    for (int y = 4; y <= 6; ++y)
      for (int x = 4; x <= 6; ++x) l.set(l.index(x, y, z), x == 4 ? kFat : kSoftMuscle);
  const auto m = l.morphogens(l.index(5, 5, 5), Neighbourhood::Moore26);
  EXPECT_DOUBLE_EQ(m[0], 17.0 / 26);  // 18 soft-muscle cells but the voxel itself
  EXPECT_DOUBLE_EQ(m[1], 9.0 / 26);
}

TEST(Inputs, MorphogensAtACornerCountOutsideAsEmpty) {
  Lattice l(11);
  const int c = l.index(0, 0, 0);
  l.set(c, kFat);
  l.set(l.index(1, 0, 0), kHardMuscle);
  l.set(l.index(1, 1, 1), kBone);
  const auto m = l.morphogens(c, Neighbourhood::Moore26);
  EXPECT_DOUBLE_EQ(m[0], 1.0 / 26);  // still divided by 26, not by the 7 cells inside
  EXPECT_DOUBLE_EQ(m[1], 1.0 / 26);
}

TEST(Inputs, GrowerUsesTheMorphogensOfTheStartOfTheStep) {
  Grower grower;
  grower.reset({{5, 5, 5, kFat}, {6, 5, 5, kHardMuscle}, {4, 5, 5, kBone}});
  const NetworkInputs in = grower.inputs(grower.lattice().index(5, 5, 5), 3);
  EXPECT_DOUBLE_EQ(in[kInMuscle], 1.0 / 26);
  EXPECT_DOUBLE_EQ(in[kInPassive], 1.0 / 26);
  EXPECT_DOUBLE_EQ(in[kInT], 0.03);
}

}  // namespace
}  // namespace evovox::develop
