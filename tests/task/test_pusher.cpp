// A robot that reaches the box and pushes it (MODEL.md 5) on the ground.
//
// tests/data/task/pusher.json is not hand-designed: it is the best ground robot of the quick
// experiment (configs/quick.toml, ground, run 0, generation 10), kept as a fixed body. In the
// Release build it pushes the box 18 voxels in 2 s and ends with f = 2.89; in the -O1 sanitizer
// build (other rounding) it pushes it 9.4 voxels and ends 20 voxels away (f = 0.49): after the
// contact the trajectory is chaotic, so only the push itself is asserted, not f > 1.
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
  EXPECT_GT(r.d_box, 5.0);  // voxel lengths: pushed, not just settled (alone it moves < 0.01)
  EXPECT_GT(r.fitness, 1.0 / 16.0);  // better than a robot that never moves
}

}  // namespace
}  // namespace evovox::test
