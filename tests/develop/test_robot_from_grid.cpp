// Robots from grids of material codes (Python's Robot.from_array) and the validity of robots of
// any design-space shape.
#include <gtest/gtest.h>

#include "base/error.h"
#include "develop/body.h"
#include "develop/materials.h"
#include "develop/robot_from_grid.h"

namespace evovox::develop {
namespace {

std::string grid_error(const std::array<int, 3>& shape, const std::vector<int>& codes) {
  try {
    robot_from_grid(shape, codes, "grid");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotFromGrid, CellsAreTheNonEmptyCodesInRobotFileOrder) {
  // shape (2, 1, 2), C order: (0,0,0) (0,0,1) (1,0,0) (1,0,1)
  const Robot robot = robot_from_grid({2, 1, 2}, {kBone, kSoftMuscle, kHardMuscle, -1}, "grid", 0.02);
  EXPECT_EQ(robot.design_space, (std::array<int, 3>{2, 1, 2}));
  EXPECT_EQ(robot.voxel_size, 0.02);
  EXPECT_EQ(robot.palette, paper_palette());
  EXPECT_EQ(robot.cells, (std::vector<RobotCell>{{0, 0, 0, kBone}, {1, 0, 0, kHardMuscle}, {0, 0, 1, kSoftMuscle}}));
  EXPECT_TRUE(robot.genome.empty());
}

TEST(RobotFromGrid, UnknownCodesAndInvalidBodiesAreRefusedByName) {
  EXPECT_EQ(grid_error({1, 1, 2}, {0, 4}),
            "grid: materials[0, 0, 1]: material 4 is not a palette index (0..3) or -1 (empty)");
  EXPECT_EQ(grid_error({1, 1, 1}, {-1}),
            "grid: materials: the body is not valid: empty (docs/model.md §4.5: one face-connected body with a muscle "
            "voxel)");
  EXPECT_NE(grid_error({1, 1, 1}, {kFat}).find("not valid: no muscle voxel"), std::string::npos);
  EXPECT_NE(grid_error({3, 1, 1}, {0, -1, 0}).find("not valid: more than one body"), std::string::npos);
  EXPECT_EQ(grid_error({256, 1, 1}, {}), "grid: materials: expected 1 to 255 cells per side, got 256");
}

TEST(RobotValidity, AnyShapeAndPaletteTakeTheBodysRules) {
  Robot robot;
  robot.design_space = {5, 1, 1};
  robot.palette = paper_palette();
  robot.cells = {{0, 0, 0, kFat}, {1, 0, 0, kSoftMuscle}};
  EXPECT_EQ(check_validity(robot), Validity::Valid);
  robot.palette[kSoftMuscle].actuated = false;  // the palette says what a muscle is
  EXPECT_EQ(check_validity(robot), Validity::NoMuscle);
  robot.cells = {{0, 0, 0, kHardMuscle}, {4, 0, 0, kHardMuscle}};
  EXPECT_EQ(check_validity(robot), Validity::Disconnected);
}

}  // namespace
}  // namespace evovox::develop
