// Validity (docs/model.md §4.5) and the bounded replacement of invalid random genomes.
#include <gtest/gtest.h>

#include "develop/random_robot.h"
#include "hand_genome.h"

namespace evovox::develop {
namespace {

TEST(Validity, Rules) {
  EXPECT_EQ(check_validity(Body{11, {}}), Validity::Empty);
  EXPECT_EQ(check_validity(Body{11, {{5, 5, 5, kFat}, {6, 5, 5, kBone}}}), Validity::NoMuscle);
  EXPECT_EQ(check_validity(Body{11, {{5, 5, 5, kSoftMuscle}}}), Validity::Valid);
  EXPECT_EQ(check_validity(Body{11, {{5, 5, 5, kHardMuscle}, {6, 5, 5, kBone}}}), Validity::Valid);
  // Touching only along an edge is not connected: links join faces.
  EXPECT_EQ(check_validity(Body{11, {{5, 5, 5, kHardMuscle}, {6, 6, 5, kBone}}}), Validity::Disconnected);
}

TEST(Validity, RandomValidRobotReplacesInvalidGenomes) {
  Grower grower;
  Rng rng(2);  // the first genome of seed 2 grows a body without muscle
  ASSERT_EQ(check_validity(grower.grow(random_genome(2)).body), Validity::NoMuscle);
  const RandomRobot robot = grow_random_valid(rng, grower);
  EXPECT_EQ(robot.attempts, 2);
  Rng again(2);
  random_genome(again);  // skip the invalid one
  EXPECT_EQ(robot.genome, random_genome(again));
  EXPECT_EQ(check_validity(robot.growth.body), Validity::Valid);
}

TEST(Validity, ReplacementLoopIsBoundedAndReported) {
  DevelopConfig config;
  config.threshold = 1e9;  // no output bit is ever set: every body is one fat voxel
  config.max_attempts = 25;
  Grower grower(config);
  Rng rng(1);
  try {
    grow_random_valid(rng, grower);
    FAIL() << "expected NoValidBody";
  } catch (const NoValidBody& e) {
    EXPECT_NE(std::string(e.what()).find("25"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evovox::develop
