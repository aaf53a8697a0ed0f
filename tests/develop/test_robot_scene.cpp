// A robot as a physics scene (its VXA export read back: tests/io/robot_vxa_test.cpp).
#include <gtest/gtest.h>

#include "develop/body.h"
#include "develop/grow.h"
#include "develop/robot_scene.h"
#include "support/sample_robot.h"
#include "base/error.h"

namespace evovox::develop {
namespace {

using test::sample_robot;

TEST(RobotScene, MaterialsVoxelsAndActuation) {
  const develop::Robot robot = sample_robot();
  const physics::SceneDef scene = robot_scene(robot);
  ASSERT_EQ(scene.materials.size(), 4u);
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(scene.materials[m].name, robot.palette[m].name);
    EXPECT_EQ(scene.materials[m].youngs_modulus, robot.palette[m].youngs_modulus);
    EXPECT_EQ(scene.materials[m].density, robot.palette[m].density);
    EXPECT_EQ(scene.materials[m].cte, 0.02);
    EXPECT_EQ(scene.materials[m].mu_static, 0.6);
    EXPECT_EQ(scene.materials[m].mu_kinetic, 0.5);
    EXPECT_EQ(scene.materials[m].rgba, robot.palette[m].rgba);
  }
  EXPECT_EQ(scene.lattice, (std::array<int, 3>{11, 11, 11}));
  EXPECT_EQ(scene.settings.voxel_size, 0.01);
  EXPECT_EQ(scene.settings.temp_period, 0.02);
  ASSERT_EQ(scene.voxels.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const develop::RobotCell& c = robot.cells[i];
    const physics::VoxelDef& v = scene.voxels[i];
    EXPECT_EQ(v.cell, (std::array<int, 3>{c.x, c.y, c.z - 3}));  // lowest layer on the floor
    EXPECT_EQ(v.material, c.material);
    EXPECT_EQ(v.amplitude, is_muscle(c.material) ? 7.0 : 0.0);
    EXPECT_EQ(v.phase, 0.0);
  }
  RobotSceneOptions keep;
  keep.place_on_floor = false;
  EXPECT_EQ(robot_scene(robot, keep).voxels[0].cell, (std::array<int, 3>{5, 5, 3}));
  keep.zero_passive_cte = true;
  const physics::SceneDef exported = robot_scene(robot, keep);
  EXPECT_EQ(exported.materials[kHardMuscle].cte, 0.02);
  EXPECT_EQ(exported.materials[kBone].cte, 0.0);
}

TEST(RobotScene, OnePeriodPerScene) {
  develop::Robot robot = sample_robot();
  robot.palette[kSoftMuscle].period = 0.03;
  EXPECT_THROW(robot_scene(robot), InputError);
}

}  // namespace
}  // namespace evovox::develop
