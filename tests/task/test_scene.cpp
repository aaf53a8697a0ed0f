// Placement (docs/model.md §5): the robot's lowest layer on the floor, the design-space centre column at
// x = y = 0, the box 15 voxels along +x, resting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "helpers.h"
#include "base/error.h"
#include "physics/step.h"
#include "task/scene.h"
#include "task/simulation.h"

namespace evovox::task {
namespace {

using physics::Vec3;

TEST(Placement, LowestLayerOnTheFloorCentreColumnAtTheOrigin) {
  // A robot floating in the design space: cells x 3..6, y 5..7, z 4..6.
  const develop::Robot robot = testing::block_robot(develop::kBone, {3, 5, 4}, {6, 7, 6});
  const TaskModel t = compile_task(build_scene(robot, physics::environment_preset("ground"), TaskConfig{}));
  const physics::State st = physics::make_state(t.model);
  const double s = t.model.s;
  double zmin = 1e9, xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (int i : t.robot_voxels) {
    const Vec3 p = st.position[i] - t.origin;
    zmin = std::min(zmin, p.z);
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  EXPECT_EQ(zmin, 0.0);  // the floor is at -s/2: the bottom layer touches it
  // Design cell x = 5 is task x = 0: cells 3..6 are -2..1 voxels, y 5..7 are 0..2.
  EXPECT_NEAR(xmin, -2 * s, 1e-15);
  EXPECT_NEAR(xmax, 1 * s, 1e-15);
  EXPECT_NEAR(ymin, 0.0, 1e-15);
  EXPECT_NEAR(ymax, 2 * s, 1e-15);
  EXPECT_EQ(t.robot_voxels.size(), 36u);
}

TEST(Placement, TheBoxIsItsOwnBody15VoxelsAlongX) {
  const develop::Robot robot = testing::centre_cube(develop::kFat);
  const TaskScene scene = build_scene(robot, physics::environment_preset("ground"), TaskConfig{});
  EXPECT_TRUE(scene.def.settings.collisions);
  EXPECT_EQ(scene.def.materials.size(), 5u);  // the paper's four, then the box material
  const physics::Material& box = scene.def.materials[4];
  EXPECT_EQ(box.youngs_modulus, 1e7);
  EXPECT_EQ(box.density, 1100.0);
  EXPECT_EQ(box.mu_static, 0.6);
  EXPECT_EQ(box.mu_kinetic, 0.5);
  EXPECT_EQ(box.cte, 0.0);
  const TaskModel t = compile_task(scene);
  EXPECT_EQ(t.model.n_bodies, 2);
  ASSERT_EQ(t.box_voxels.size(), 1u);
  EXPECT_EQ(t.box_voxels[0].size(), 27u);
  for (int i : t.box_voxels[0]) {
    EXPECT_EQ(t.model.material[i], 4);
    EXPECT_EQ(t.model.amplitude[i], 0.0);
    EXPECT_NE(t.model.body[i], t.model.body[t.robot_voxels[0]]);
  }
  const physics::State st = physics::make_state(t.model);
  const Vec3 c = centre_of(t.model, st, t.box_voxels[0]) - t.origin;
  EXPECT_NEAR(c.x, 15 * t.model.s, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
  EXPECT_NEAR(c.z, 1 * t.model.s, 1e-12);  // bottom layer on the floor
}

TEST(Placement, TheBoxRestsAndAPassiveRobotStays) {
  const develop::Robot robot = testing::centre_cube(develop::kBone);
  for (const char* env : {"ground", "water"}) {
    TaskSimulation sim(robot, physics::environment_preset(env), testing::short_config(0.2));
    ASSERT_TRUE(sim.run()) << env;
    const EvaluationResult r = sim.result();
    EXPECT_LT(r.d_box, 0.01) << env;  // settles by less than 1 % of a voxel
    EXPECT_LT(physics::length(r.robot_end - r.robot_start) / sim.model().s, 0.01) << env;
    double speed = 0.0;
    for (int i : sim.task().box_voxels[0])
      speed = std::max(speed, physics::length(sim.state().lin_mom[i]) / sim.model().mass[i]);
    EXPECT_LT(speed, 1e-3) << env;  // m/s
  }
}

TEST(Placement, BoxesThatOverlapAreErrors) {
  const develop::Robot robot = testing::centre_cube(develop::kBone);
  TaskConfig config;
  config.boxes = {BoxSpec{{2.0, 0.0}}};  // cells 1..3 overlap the cube's x = 1
  EXPECT_THROW(build_scene(robot, physics::environment_preset("ground"), config), InputError);
  config.boxes = {BoxSpec{{15.0, 0.0}}, BoxSpec{{16.0, 1.0}}};
  try {
    build_scene(robot, physics::environment_preset("ground"), config);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box 1"), std::string::npos) << e.what();
  }
  config.boxes = {BoxSpec{{3.0, 0.0}}};  // touching is fine: cells 2..4 next to the cube's x = 1
  EXPECT_NO_THROW(build_scene(robot, physics::environment_preset("ground"), config));
}

TEST(Placement, BoxesAroundTheRobotAndSnapping) {
  const develop::Robot robot = testing::centre_cube(develop::kBone);
  TaskConfig config;
  config.boxes = {BoxSpec{{-15.0, 0.0}}, BoxSpec{{0.0, -15.0}}, BoxSpec{{10.4, 10.6}}};
  const TaskModel t = compile_task(build_scene(robot, physics::environment_preset("ground"), config));
  const physics::State st = physics::make_state(t.model);
  const double s = t.model.s;
  const Vec3 expect[3] = {{-15 * s, 0, s}, {0, -15 * s, s}, {10 * s, 11 * s, s}};  // snapped to cells
  for (int k = 0; k < 3; ++k) {
    const Vec3 c = centre_of(t.model, st, t.box_voxels[k]) - t.origin;
    EXPECT_NEAR(c.x, expect[k].x, 1e-12) << k;
    EXPECT_NEAR(c.y, expect[k].y, 1e-12) << k;
    EXPECT_NEAR(c.z, expect[k].z, 1e-12) << k;
  }
  EXPECT_EQ(t.model.n_bodies, 4);
}

TEST(Placement, AnEmptyRobotIsAnError) {
  develop::Robot robot = testing::centre_cube(develop::kBone);
  robot.cells.clear();
  EXPECT_THROW(build_scene(robot, physics::environment_preset("ground"), TaskConfig{}), InputError);
}

// The task's engine settings are the engine's own record (physics::SolverSettings): one default each.
TEST(EngineSettings, TheTaskDefaultsAreTheEngineDefaults) {
  const physics::SolverSettings task = TaskConfig{};
  const physics::SolverSettings engine = physics::Settings{};
  EXPECT_EQ(task, engine);
  EXPECT_EQ(task, physics::SolverSettings{});
}

TEST(EngineSettings, EverySettingOfTheTaskReachesTheScene) {
  TaskConfig config;
  config.dt_frac = 0.7;
  config.bond_damping = 0.3;
  config.collision_damping = 0.2;
  config.max_speed = 42.0;
  config.max_strain = 7.0;
  const TaskScene scene =
      build_scene(testing::centre_cube(develop::kBone), physics::environment_preset("ground"), config);
  const physics::SolverSettings& in_scene = scene.def.settings;
  EXPECT_EQ(in_scene, static_cast<const physics::SolverSettings&>(config));
}

}  // namespace
}  // namespace evovox::task
