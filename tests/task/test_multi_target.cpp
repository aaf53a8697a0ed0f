// The multi-target test (paper Fig. 12): a schedule of targets; the target index switches at the
// right times and the phases follow it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.h"
#include "task/scene.h"
#include "task/simulation.h"

namespace evovox::task {
namespace {

using physics::Vec3;

// A bone cube with one muscle voxel at task cell (1, 0, 1): its only exposed face is +x.
develop::Robot cube_with_one_muscle() {
  develop::Robot robot = testing::centre_cube(develop::kBone);
  for (develop::RobotCell& c : robot.cells)
    if (c.x == 6 && c.y == 5 && c.z == 1) c.material = develop::kHardMuscle;
  return robot;
}

double phase_of(const TaskSimulation& sim, int voxel) {
  return std::atan2(sim.state().phase_sin[voxel], sim.state().phase_cos[voxel]);
}

// The phase of sensing entry k toward box `box` (-1: none) in the simulation's current state.
double phase_toward(const TaskSimulation& sim, int k, int box) {
  if (box < 0) return 0.0;
  const Vec3 centre = centre_of(sim.model(), sim.state(), sim.task().box_voxels[box]);
  return voxel_phase(sim.state(), sim.task().sensing, k, centre);
}

TEST(MultiTarget, TargetSwitchesOnScheduleAndPhasesFollow) {
  // One muscle voxel alone (it has no links, so it only bounces: its directions stay put).
  const develop::Robot robot = testing::block_robot(develop::kHardMuscle, {5, 5, 0}, {5, 5, 0});
  TaskConfig config;
  config.boxes = {BoxSpec{{15, 0}}, BoxSpec{{15, 15}}, BoxSpec{{15, -6}}};
  config.targets = {{0.0, 0}, {0.01, 1}, {0.02, -1}, {0.03, 2}, {0.04, 0}};
  config.duration = 0.05;
  config.phase_update_interval = 0.0;  // every step, so the phases are those of the current state
  TaskSimulation sim(robot, physics::environment_preset("ground"), config);
  ASSERT_EQ(sim.task().sensing.voxel.size(), 1u);
  const int muscle = sim.task().sensing.voxel[0];
  ASSERT_EQ(sim.task().sensing.face_begin[1], 6);  // every face exposed

  // From the voxel at (0, 0, 0) to each box centre, one voxel up: the closest face is +x (or +y).
  const double at_start[4] = {0.0, std::atan2(1.0, 15.0), std::acos(15.0 / std::sqrt(451.0)),
                              std::acos(15.0 / std::sqrt(262.0))};  // none, box 0, 1, 2
  EXPECT_EQ(sim.target(), 0);
  for (int box = 0; box < 3; ++box) EXPECT_NEAR(phase_toward(sim, 0, box), at_start[box + 1], 1e-9) << box;
  EXPECT_NEAR(phase_of(sim, muscle), at_start[1], 1e-9);

  const struct {
    double t;
    int target;
  } checks[] = {{0.005, 0}, {0.015, 1}, {0.025, -1}, {0.035, 2}, {0.045, 0}};
  for (const auto& c : checks) {
    ASSERT_TRUE(sim.advance_to(c.t));
    EXPECT_EQ(sim.target(), c.target) << "t = " << c.t;
    EXPECT_EQ(target_at(config, sim.t()), c.target);
    // The phase is the one toward the current target (one step ago), and the geometry's.
    const double phase = phase_of(sim, muscle);
    EXPECT_NEAR(phase, phase_toward(sim, 0, c.target), 1e-3) << "t = " << c.t;
    EXPECT_NEAR(phase, at_start[c.target + 1], 0.01) << "t = " << c.t;
  }
}

TEST(MultiTarget, SwitchAtTheFirstStepAtOrAfterItsTime) {
  TaskConfig config;
  config.boxes = {BoxSpec{{15, 0}}, BoxSpec{{15, 15}}};
  config.targets = {{0.0, 0}, {0.0123, 1}};
  config.duration = 0.02;
  config.phase_update_interval = 1.0;  // only the switch triggers an update after t = 0
  TaskSimulation sim(cube_with_one_muscle(), physics::environment_preset("ground"), config);
  const int muscle = sim.task().sensing.voxel[0];
  const double dt = sim.model().dt;
  EXPECT_EQ(sim.phase_updates(), 1);  // t = 0
  EXPECT_NEAR(phase_of(sim, muscle), 0.0, 1e-9);
  ASSERT_TRUE(sim.advance_to(0.0123));
  const double t_switch = sim.t();
  EXPECT_GE(t_switch, 0.0123);
  EXPECT_LT(t_switch - dt, 0.0123);
  EXPECT_EQ(sim.target(), 0);  // applied before the next step
  EXPECT_EQ(sim.phase_updates(), 1);
  EXPECT_NEAR(phase_of(sim, muscle), 0.0, 1e-9);  // not recomputed since t = 0
  const double expected = phase_toward(sim, 0, 1);
  ASSERT_TRUE(sim.advance_to(t_switch + 0.5 * dt));  // one step
  EXPECT_EQ(sim.target(), 1);
  EXPECT_EQ(sim.phase_updates(), 2);
  EXPECT_NEAR(phase_of(sim, muscle), expected, 1e-12);
  EXPECT_GT(expected, 0.5);
  ASSERT_TRUE(sim.run());
  EXPECT_EQ(sim.phase_updates(), 2);
  // The fitness scores the target at the end.
  EXPECT_EQ(sim.result().scored_box, 1);
}

TEST(MultiTarget, NoTargetBeforeTheFirstEntry) {
  TaskConfig config;
  config.targets = {{0.01, 0}};
  config.duration = 0.015;
  TaskSimulation sim(cube_with_one_muscle(), physics::environment_preset("ground"), config);
  ASSERT_TRUE(sim.advance_to(0.005));
  EXPECT_EQ(sim.target(), -1);
  ASSERT_TRUE(sim.run());
  EXPECT_EQ(sim.target(), 0);
}

TEST(MultiTarget, ThePapersScene) {
  const TaskConfig c = multi_target_config();
  ASSERT_EQ(c.boxes.size(), 5u);
  ASSERT_EQ(c.targets.size(), 5u);
  EXPECT_EQ(c.duration, 90.0);
  EXPECT_EQ(c.boxes[0].centre, (std::array<double, 2>{15, 0}));
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.targets[k].box, k);
    EXPECT_EQ(c.targets[k].t_start, k == 0 ? 0.0 : 10.0 + 20.0 * (k - 1));
    EXPECT_NEAR(std::hypot(c.boxes[k].centre[0], c.boxes[k].centre[1]), 15.0, 0.5);
    // Counter-clockwise: the angles increase.
    if (k > 0) {
      const double a0 = std::atan2(c.boxes[k - 1].centre[1], c.boxes[k - 1].centre[0]);
      double a1 = std::atan2(c.boxes[k].centre[1], c.boxes[k].centre[0]);
      if (a1 < a0) a1 += 2 * std::numbers::pi;
      EXPECT_NEAR(a1 - a0, 2 * std::numbers::pi / 5, 0.1);
    }
  }
  EXPECT_EQ(target_at(c, 9.99), 0);
  EXPECT_EQ(target_at(c, 10.0), 1);
  EXPECT_EQ(target_at(c, 29.9), 1);
  EXPECT_EQ(target_at(c, 30.0), 2);
  EXPECT_EQ(target_at(c, 89.0), 4);
  // The scene builds around a full-size robot: nothing overlaps.
  const develop::Robot robot = testing::block_robot(develop::kHardMuscle, {0, 0, 0}, {10, 10, 1});
  const TaskModel t = compile_task(build_scene(robot, physics::environment_preset("ground"), c));
  EXPECT_EQ(t.model.n_bodies, 6);
}

}  // namespace
}  // namespace evovox::task
