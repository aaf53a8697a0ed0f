// A robot that pushes the box (MODEL.md 5): f > 1 on the ground.
//
// tests/data/task/pusher.json is not hand-designed: it is the best ground robot of the quick
// experiment (configs/quick.toml, ground, run 0, generation 10), kept as a fixed body. It reaches
// the box and pushes it ~18 voxels in 2 s (f = 2.89); by 10 s it has passed it and travelled on
// (f = 0.09), which is why the check is at 2 s, the quick experiment's evaluation time.
#include <gtest/gtest.h>

#include "io/robot_json.h"
#include "physics/environment.h"
#include "task/evaluate.h"

namespace evovox::test {
namespace {

TEST(Pusher, ReachesAndMovesTheBoxOnTheGround) {
  const io::Robot robot = io::read_robot(std::string(EVOVOX_TEST_DATA) + "/task/pusher.json");
  task::TaskConfig cfg;
  cfg.duration = 2.0;
  const task::EvaluationResult r = task::evaluate(robot, physics::environment_preset("ground"), cfg);
  ASSERT_FALSE(r.diverged) << r.reason;
  EXPECT_GT(r.fitness, 1.0);
  EXPECT_GT(r.d_box, 5.0);  // voxel lengths: the box really moved, not just settled
  EXPECT_LT(r.d_robot, r.d_box);
}

}  // namespace
}  // namespace evovox::test
