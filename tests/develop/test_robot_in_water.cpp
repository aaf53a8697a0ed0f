// A grown robot in water (docs/model.md §2.7; docs/fluid.md): the paper's materials, the water
// preset, DtFrac 0.9, ten seconds without diverging.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "base/rng.h"
#include "develop/body.h"
#include "develop/grow.h"
#include "develop/random_robot.h"
#include "develop/robot_scene.h"
#include "physics/environment.h"
#include "physics/measure.h"
#include "physics/step.h"

namespace evovox::test {
namespace {

using physics::Vec3;

TEST(RobotInWater, RandomRobotInWaterRunsTenSecondsAtDtFrac09) {
  // The paper's materials (robot_scene of a grown robot), the water preset, DtFrac 0.9, muscles
  // actuated with phases from the voxel positions (a travelling wave), collisions on.
  Rng rng(20240611);
  develop::Grower grower;
  const develop::RandomRobot robot = develop::grow_random_valid(rng, grower);
  physics::SceneDef scene = develop::robot_scene(develop::make_robot(robot.growth.body, &robot.genome));
  physics::apply_environment(physics::environment_preset("water"), scene.settings);
  scene.settings.dt_frac = 0.9;
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  for (int i = 0; i < m.n_voxels; ++i)
    physics::set_phase(st, i, 2 * std::numbers::pi * (m.cell[i][0] + 0.5 * m.cell[i][1]) / 5.0);
  const Vec3 c0 = physics::centre_of_mass(m, st);
  const bool ok = physics::run_until(m, st, 10.0);
  EXPECT_TRUE(ok) << physics::to_string(st.divergence);
  const Vec3 c = physics::centre_of_mass(m, st);
  std::printf(
      "random robot (%d voxels) in water, 10 s: centre of mass moved (%.4f, %.4f, %.4f) m, "
      "largest strain %.3g\n",
      m.n_voxels, c.x - c0.x, c.y - c0.y, c.z - c0.z, physics::largest_link_strain(st));
  EXPECT_LT(length(c - c0), 1.0);
}

}  // namespace
}  // namespace evovox::test
