// The network, binarisation, the action table and the material codes, with hand-set weights.
#include <gtest/gtest.h>

#include "develop/grow.h"
#include "develop/network.h"
#include "hand_genome.h"

namespace evovox::develop {
namespace {

using testing::constant_genome;
using testing::zero_genome;

const NetworkInputs kSomeInputs = {0.3, -0.2, 0.4, 1.0, 0.1, 0.2};

TEST(Network, GenomeLayout) {
  EXPECT_EQ(kGenomeSize, 245);
  EXPECT_EQ(hidden_weight_index(0, kInT), 0);
  EXPECT_EQ(hidden_weight_index(19, kInBias), 139);
  EXPECT_EQ(output_weight_index(kOutXAdd, 0), 140);
  EXPECT_EQ(output_weight_index(kOutM2, kHidden), 244);
}

TEST(Network, HandComputedForwardPass) {
  Genome g = zero_genome();
  // hidden 0 = relu(0.5 t - 1.0 x + 0.25 bias) = relu(0.15 + 0.2 + 0.25) = 0.6
  g[hidden_weight_index(0, kInT)] = 0.5;
  g[hidden_weight_index(0, kInX)] = -1.0;
  g[hidden_weight_index(0, kInBias)] = 0.25;
  // hidden 1 = relu(-y) = relu(-0.4) = 0 (ReLU clips)
  g[hidden_weight_index(1, kInY)] = -1.0;
  // hidden 2 = relu(z + morphogen_muscle - morphogen_passive) = 0.9
  g[hidden_weight_index(2, kInZ)] = 1.0;
  g[hidden_weight_index(2, kInMuscle)] = 1.0;
  g[hidden_weight_index(2, kInPassive)] = -1.0;
  // xadd = relu(h0 + h1 - 0.1) = 0.5; yadd = relu(-h2) = 0; zadd = relu(0.5 h2 + 0.3 bias) = 0.75
  g[output_weight_index(kOutXAdd, 0)] = 1.0;
  g[output_weight_index(kOutXAdd, 1)] = 1.0;
  g[output_weight_index(kOutXAdd, kHidden)] = -0.1;
  g[output_weight_index(kOutYAdd, 2)] = -1.0;
  g[output_weight_index(kOutZAdd, 2)] = 0.5;
  g[output_weight_index(kOutZAdd, kHidden)] = 0.3;
  const NetworkOutputs out = evaluate(g, kSomeInputs);
  EXPECT_NEAR(out[kOutXAdd], 0.5, 1e-15);
  EXPECT_EQ(out[kOutYAdd], 0.0);
  EXPECT_NEAR(out[kOutZAdd], 0.75, 1e-15);
  EXPECT_EQ(out[kOutM1], 0.0);
  EXPECT_EQ(out[kOutM2], 0.0);
}

TEST(Network, BitIsSetOnlyAboveThreshold) {
  DevelopConfig config;
  NetworkOutputs out = {0.5, 0.5000001, 0.0, 0.0, 0.0};    // exactly 0.5 is not "above"
  EXPECT_EQ(decide(out, config).action, Action::AddPosY);  // bits 010
  config.threshold = 0.0;
  out = {0.1, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(decide(out, config).action, Action::AddPosX);  // bits 100
}

// Every row of docs/model.md §4.2's action table, forced by a constant genome.
TEST(Network, EveryActionTableRow) {
  const DevelopConfig config;
  const struct {
    int bits;
    Action action;
  } rows[] = {{0b000, Action::None},    {0b111, Action::Remove},  {0b100, Action::AddPosX}, {0b010, Action::AddPosY},
              {0b001, Action::AddPosZ}, {0b011, Action::AddNegX}, {0b101, Action::AddNegY}, {0b110, Action::AddNegZ}};
  for (const auto& row : rows) {
    const Decision d = decide(evaluate(constant_genome(row.bits, 0), kSomeInputs), config);
    EXPECT_EQ(d.action, row.action) << "bits " << row.bits;
  }
}

// Every material code (m1 = actuated, m2 = stiff), forced by a constant genome.
TEST(Network, EveryMaterialCode) {
  const DevelopConfig config;
  const int expected[4] = {kFat, kBone, kSoftMuscle, kHardMuscle};  // 00, 01, 10, 11
  for (int bits = 0; bits < 4; ++bits) {
    const Decision d = decide(evaluate(constant_genome(0, bits), kSomeInputs), config);
    EXPECT_EQ(d.material, expected[bits]) << "bits " << bits;
  }
}

// The same rows acting on a body: one step from the seed voxel (and a two-voxel body for removal).
TEST(Network, EveryActionTableRowGrows) {
  const struct {
    int bits;
    std::array<int, 3> added;  // the new cell, or the centre when nothing is added
  } rows[] = {{0b000, {5, 5, 5}}, {0b100, {6, 5, 5}}, {0b010, {5, 6, 5}}, {0b001, {5, 5, 6}},
              {0b011, {4, 5, 5}}, {0b101, {5, 4, 5}}, {0b110, {5, 5, 4}}};
  for (const auto& row : rows) {
    Grower grower;
    grower.reset();
    grower.step(constant_genome(row.bits, 0b11), 0);
    const Body body = grower.body();
    const bool adds = row.bits != 0;
    ASSERT_EQ(body.cells.size(), adds ? 2u : 1u) << "bits " << row.bits;
    bool found = false;
    for (const develop::RobotCell& c : body.cells) {
      found = found || (c.x == row.added[0] && c.y == row.added[1] && c.z == row.added[2]);
      EXPECT_EQ(c.material, kHardMuscle);
    }
    EXPECT_TRUE(found) << "bits " << row.bits;
  }
  // 111: of two voxels, the first (ascending cell order) is removed; the last is kept.
  Grower grower;
  grower.reset({{5, 5, 5, kFat}, {6, 5, 5, kFat}});
  grower.step(constant_genome(0b111, 0b01), 0);
  EXPECT_EQ(grower.body().cells, (std::vector<develop::RobotCell>{{6, 5, 5, kBone}}));
}

TEST(Network, ConfigurableTables) {
  DevelopConfig config;
  config.actions[0b000] = Action::AddPosX;
  config.material_bits[0b00] = kHardMuscle;
  const Decision d = decide(evaluate(constant_genome(0, 0), kSomeInputs), config);
  EXPECT_EQ(d.action, Action::AddPosX);
  EXPECT_EQ(d.material, kHardMuscle);
}

}  // namespace
}  // namespace evovox::develop
