// A robot's VXA export (develop::robot_scene, io::write_vxa) read back by the project's VXA reader:
// the same cells, materials and actuation.
#include <gtest/gtest.h>

#include <algorithm>

#include "develop/body.h"
#include "develop/grow.h"
#include "develop/robot_scene.h"
#include "support/sample_robot.h"
#include "io/vxa_read.h"
#include "io/vxa_write.h"
#include "support/temp_dir.h"

namespace evovox::develop {
namespace {

using test::sample_robot;

TEST(RobotVxa, ExportReadsBackToTheSameCells) {
  const test::TempDir dir;
  std::vector<develop::Robot> robots = {sample_robot()};
  for (std::uint64_t seed : {1, 3, 11}) {
    const Genome genome = random_genome(seed);
    robots.push_back(make_robot(grow(genome).body, &genome));
  }
  for (const develop::Robot& robot : robots) {
    RobotSceneOptions options;
    options.place_on_floor = false;  // keep design-space coordinates, to compare cells directly
    options.zero_passive_cte = true;
    const physics::SceneDef scene = robot_scene(robot, options);
    const std::string path = dir.file("robot.vxa");
    io::write_vxa(scene, path);
    std::vector<std::string> warnings;
    const physics::SceneDef back = io::read_vxa(path, {}, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    // The reader lists voxels in global index order x + X*y + X*Y*z, as robot cells are sorted.
    std::vector<develop::RobotCell> cells;
    for (const physics::VoxelDef& v : back.voxels) {
      const physics::Material& m = back.materials.at(v.material);
      int palette_index = -1;
      for (std::size_t p = 0; p < robot.palette.size(); ++p) {
        if (robot.palette[p].name == m.name) palette_index = static_cast<int>(p);
      }
      cells.push_back({v.cell[0], v.cell[1], v.cell[2], palette_index});
      EXPECT_EQ(v.amplitude, robot.palette.at(palette_index).actuated ? 7.0 : 0.0);
      EXPECT_EQ(m.youngs_modulus, robot.palette.at(palette_index).youngs_modulus);
      EXPECT_EQ(m.density, robot.palette.at(palette_index).density);
    }
    develop::sort_cells(cells, robot.design_space);
    EXPECT_EQ(cells, robot.cells);
    EXPECT_EQ(back.settings.temp_period, 0.02);
  }
  // The default placement moves the body down onto the floor, nothing else.
  const physics::SceneDef on_floor = robot_scene(robots[0]);
  io::write_vxa(on_floor, dir.file("floor.vxa"));
  const physics::SceneDef back = io::read_vxa(dir.file("floor.vxa"));
  ASSERT_EQ(back.voxels.size(), 4u);
  int lowest = 99;
  for (const auto& v : back.voxels) lowest = std::min(lowest, v.cell[2]);
  EXPECT_EQ(lowest, 0);
}

}  // namespace
}  // namespace evovox::develop
