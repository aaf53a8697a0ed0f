// Thermal expansion (docs/model.md §2.6, 2.11): a 4x1x1 bar heated by 10 degC, free and on the floor.
#include <gtest/gtest.h>

#include "helpers.h"

namespace evovox::test {
namespace {

struct BarTrace {
  std::vector<double> t, c2c, outer;
};

// Heated at t = 0 (after `settle` seconds at 0 degC): the heated model has the same topology, so
// the settled state carries over to it.
BarTrace run_bar(bool on_floor, double settle) {
  physics::Settings s = reference_settings();
  s.bond_damping = 1.0;
  s.gravity = s.floor = on_floor;
  s.collision_damping = on_floor ? 0.8 : 0.0;
  physics::Material mat = material(1e6, 1000);
  mat.cte = 0.01;
  mat.mu_static = 0.6;
  mat.mu_kinetic = 0.5;
  const physics::Model cold = physics::compile_model(physics::block_scene(4, 1, 1, mat, s));
  s.temp_offset = 10.0;
  const physics::Model hot = physics::compile_model(physics::block_scene(4, 1, 1, mat, s));
  physics::State st = physics::make_state(cold);
  EXPECT_TRUE(physics::run_until(cold, st, settle));
  const double t0 = st.t, hot_size = 0.01 * (1 + 0.01 * 10.0);
  BarTrace tr;
  EXPECT_TRUE(run_sampled(hot, st, 0.3, 1e-4, [&](const physics::State& state) {
    const double c2c = state.position[3].x - state.position[0].x;
    tr.t.push_back(state.t - t0);
    tr.c2c.push_back(c2c);
    tr.outer.push_back(c2c + hot_size);  // plus half of each heated end voxel
  }));
  return tr;
}

void check_bar(const BarTrace& tr, const char* file) {
  const double strain = tr.c2c.back() / 0.03 - 1.0;
  EXPECT_NEAR(strain, 0.1, 1e-4 * 0.1) << file;  // docs/model.md §2.11: within 0.01 %
  // The expansion transient (a damped axial oscillation, ~0.66 mm swing): the same equations at
  // the same dt give the same curve; 1 % of the swing allows float-vs-double differences.
  const Table ref = read_reference(file);
  ASSERT_LE(ref.rows.size(), tr.t.size());
  EXPECT_LT(max_abs_difference(ref.column(1), tr.c2c), 0.01 * 0.003) << file;
  EXPECT_LT(max_abs_difference(ref.column(2), tr.outer), 0.01 * 0.003) << file;
}

TEST(Thermal, FreeBarStrainAndVoxelyzeSeries) { check_bar(run_bar(false, 0.0), "heated_bar_free.csv"); }
TEST(Thermal, BarOnFloorStrainAndVoxelyzeSeries) { check_bar(run_bar(true, 0.1), "heated_bar_floor.csv"); }

}  // namespace
}  // namespace evovox::test
