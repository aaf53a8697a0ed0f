// A robot that reaches the box and pushes it (docs/model.md §5) on the ground within the paper's 10 s.
//
// tests/data/task/pusher.json is a hand-made body: a "fork" lying on the floor, a bar of three
// bone voxels across y (cells x = 3, y = 4..6) with two hard-muscle tines toward the box (x = 4,
// y = 4 and 6). The tines' +x faces point at the box, so both pulse with phase ≈ 0, in step; the
// body is mirror-symmetric about y = 5, so it does not turn, and it shuffles along +x into the box
// and keeps pushing it. It was picked from a family of such mirror-symmetric bodies for keeping
// f > 1 when the run is perturbed (dt_frac 0.80-0.95, phase interval 0.5-2 ms, bond damping 0.9:
// f 6.2-6.7 in every case), so the test does not hang on one chaotic trajectory: in the default
// scenario it ends with D_box ≈ 22.6, D_robot ≈ 2.7 voxels, f ≈ 6.4.
#include <gtest/gtest.h>

#include "io/robot_json.h"
#include "physics/environment.h"
#include "task/evaluate.h"

namespace evovox::test {
namespace {

task::EvaluationResult push(double dt_frac) {
  const develop::Robot robot = io::read_robot(std::string(EVOVOX_TEST_DATA) + "/task/pusher.json");
  task::TaskConfig cfg;  // the paper's task: one box 15 voxels along +x, 10 s
  cfg.dt_frac = dt_frac;
  return task::evaluate(robot, physics::environment_preset("ground"), cfg);
}

TEST(Pusher, ReachesAndMovesTheBoxOnTheGroundWithinTenSeconds) {
  const task::EvaluationResult r = push(task::TaskConfig{}.dt_frac);
  ASSERT_FALSE(r.diverged) << r.reason;
  EXPECT_GT(r.fitness, 1.0);  // the box moved farther than the robot ended from it
  EXPECT_GT(r.d_box, 10.0);   // voxel lengths (alone the box settles by < 0.01)
  EXPECT_LT(r.d_robot, 4.0);  // still against the box: 1.5 (half the box) + the robot's half length
}

TEST(Pusher, PushesJustAsWellWithAnotherTimeStep) {
  const task::EvaluationResult r = push(0.8);
  ASSERT_FALSE(r.diverged) << r.reason;
  EXPECT_GT(r.fitness, 1.0);
}

}  // namespace
}  // namespace evovox::test
