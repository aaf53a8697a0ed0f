// The contact search with a non-finite position (a diverging state, reported by the step's checks
// after this stage): the grid cell of inf or nan is clamped, not cast, so that UBSan finds no
// signed overflow in cx - 1 (issue 18, item 10; the sanitizer build runs this test).
#include <gtest/gtest.h>

#include <limits>

#include "helpers.h"
#include "physics/stages.h"

namespace evovox::test {
namespace {

TEST(CollisionsNonFinite, AnInfiniteOrNanPositionIsSearchedWithoutOverflow) {
  physics::SceneDef scene;
  scene.settings = reference_settings();
  scene.settings.collisions = true;
  scene.materials = {material(1e6, 1000)};
  scene.lattice = {3, 1, 1};
  for (int x = 0; x < 3; x += 2) {
    physics::VoxelDef v;
    v.cell = {x, 0, 0};
    v.group = x;  // two bodies, so that the pair is a contact candidate
    scene.voxels.push_back(v);
  }
  const physics::Model model = physics::compile_model(scene);
  for (const double bad :
       {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), -1e300}) {
    physics::State st = physics::make_state(model);
    st.position.x()[0] = bad;
    physics::stage_collisions(model, st);
    EXPECT_GE(st.n_pairs, 0);
  }
}

}  // namespace
}  // namespace evovox::test
