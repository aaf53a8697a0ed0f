// Floor contact and friction (docs/model.md §2.4, 2.11): a dropped voxel and a sliding block, against
// free-fall and Coulomb analytics and the Voxelyze reference series.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"
#include "physics/measure.h"

namespace evovox::test {
namespace {

physics::Model drop_model(double zeta_col) {
  physics::Settings s = reference_settings();
  s.gravity = true;
  s.floor = true;
  s.collision_damping = zeta_col;
  physics::SceneDef scene = physics::block_scene(1, 1, 1, material(1e6, 1000), s, 5);
  return physics::compile_model(scene);
}

struct DropTrace {
  std::vector<double> t, z, vz;
  double contact_t = -1, contact_v = 0;
};

DropTrace run_drop(const physics::Model& m) {
  physics::State st = physics::make_state(m);
  DropTrace tr;
  auto sample = [&](const physics::State& s) {
    tr.t.push_back(s.t);
    tr.z.push_back(s.position[0].z);
    tr.vz.push_back(s.lin_mom[0].z * m.inv_mass[0]);
    if (tr.contact_t < 0 && s.position[0].z <= 0) {
      tr.contact_t = s.t;
      tr.contact_v = -s.lin_mom[0].z * m.inv_mass[0];
    }
  };
  // Sample every step for the contact instant, keep the 0.1 ms rows for the series.
  std::vector<double> t_all, z_all, v_all;
  const double t0 = st.t;
  long next = 1;
  sample(st);
  DropTrace rows = tr;
  while (st.t - t0 < 0.6) {
    EXPECT_TRUE(physics::step(m, st));
    if (tr.contact_t < 0 && st.position[0].z <= 0) {
      tr.contact_t = st.t;
      tr.contact_v = -st.lin_mom[0].z * m.inv_mass[0];
    }
    if (st.t - t0 >= next * 1e-4) {
      sample(st);
      while (next * 1e-4 <= st.t - t0) ++next;
    }
  }
  return tr;
}

TEST(Drop, ContactTimeImpactSpeedAndRest) {
  const physics::Model m = drop_model(0.8);
  const DropTrace tr = run_drop(m);
  const double h = 0.05, mass = 1e-3;
  // The step that first reaches the floor is within one dt (5e-5 s) of the free-fall instant.
  EXPECT_NEAR(tr.contact_t, std::sqrt(2 * h / kG), 0.005 * std::sqrt(2 * h / kG));
  EXPECT_NEAR(tr.contact_v, std::sqrt(2 * kG * h), 0.005 * std::sqrt(2 * kG * h));
  const double rest = -mass * kG / (2 * 1e6 * 0.01);
  EXPECT_NEAR(tr.z.back(), rest, 1e-3 * std::abs(rest));
}

// Voxelyze's series: same dt and sampling rule. Before contact both integrate free fall
// identically; the contact lasts ~17 steps, so a one-step difference in the contact instant would
// shift the bounce by 5e-5 s and change z by ~5e-5 m. We allow 1e-3 of the 0.05 m drop height
// in z and 1 % of the impact speed in vz, which such a shift (or a wrong damping term) fails.
void compare_drop(const char* file, double zeta_col) {
  const DropTrace tr = run_drop(drop_model(zeta_col));
  const Table ref = read_reference(file);
  ASSERT_LE(ref.rows.size(), tr.t.size());
  for (size_t i = 0; i < ref.rows.size(); ++i) ASSERT_NEAR(ref.rows[i][0], tr.t[i], 6e-5) << "row " << i;
  EXPECT_LT(max_abs_difference(ref.column(1), tr.z), 1e-3 * 0.05) << file;
  EXPECT_LT(max_abs_difference(ref.column(2), tr.vz), 0.01 * 0.99) << file;
}

TEST(Drop, DampedMatchesVoxelyze) { compare_drop("drop_damped.csv", 0.8); }
TEST(Drop, ElasticMatchesVoxelyzeAndBouncesBack) {
  compare_drop("drop_elastic.csv", 0.0);
  const DropTrace tr = run_drop(drop_model(0.0));
  // Without collision damping the bounce returns to (nearly) the drop height: Voxelyze 1.0019.
  double apex = -1;
  for (size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] > tr.contact_t + 0.01 && tr.t[i] < tr.contact_t + 0.3) apex = std::max(apex, tr.z[i]);
  EXPECT_NEAR(apex, 0.05, 0.005 * 0.05);
}

// 2x2x2 block settled on the floor, then every voxel given 0.5 m/s along x and set slipping.
struct SlideTrace {
  std::vector<double> t, dx, vx;
};

SlideTrace run_slide() {
  const physics::Model m = physics::compile_model(physics::block_scene(2, 2, 2, floor_material(), floor_settings()));
  physics::State st = physics::make_state(m);
  start_slide(m, st);
  const double x0 = physics::centre_of_mass(m, st).x, t0 = st.t;
  SlideTrace tr;
  EXPECT_TRUE(run_sampled(m, st, 0.3, 1e-4, [&](const physics::State& state) {
    tr.t.push_back(state.t - t0);
    tr.dx.push_back(physics::centre_of_mass(m, state).x - x0);
    tr.vx.push_back(mean_vx(m, state));
  }));
  return tr;
}

TEST(Slide, StoppingDistanceAndVoxelyzeSeries) {
  const SlideTrace tr = run_slide();
  const double v = 0.5, analytic = v * v / (2 * 0.5 * kG);  // 0.0254929 m
  EXPECT_NEAR(tr.dx.back(), analytic, 0.01 * analytic);
  EXPECT_NEAR(tr.vx.back(), 0.0, 1e-6);
  // The stop is a friction-state change per voxel, so allow 0.5 % of the distance and 1 % of
  // the speed: a wrong kinetic coefficient or normal force (order 10 %) fails.
  const Table ref = read_reference("slide_block.csv");
  ASSERT_LE(ref.rows.size(), tr.t.size());
  EXPECT_LT(max_abs_difference(ref.column(1), tr.dx), 0.005 * analytic);
  EXPECT_LT(max_abs_difference(ref.column(2), tr.vx), 0.01 * v);
}

TEST(Floor, StaticFrictionHoldsBelowTheLimit) {
  // A resting voxel pushed sideways with less than mu_s N does not move; with more, it slides.
  physics::Settings s = reference_settings();
  s.gravity = true;
  s.floor = true;
  s.collision_damping = 0.8;
  physics::Material mat = material(1e6, 1000);
  mat.mu_static = 0.6;
  mat.mu_kinetic = 0.5;
  const physics::SceneDef resting = physics::block_scene(1, 1, 1, mat, s);
  const physics::Model settle = physics::compile_model(resting);
  for (double push : {0.5, 0.7}) {
    // Settle first (at t = 0 the normal force is still zero), then push: same topology, so
    // the settled state carries over to the pushed model.
    physics::SceneDef scene = resting;
    const double weight = 1e-3 * kG;
    scene.voxels[0].ext_force = {push * weight, 0, 0};
    const physics::Model m = physics::compile_model(scene);
    physics::State st = physics::make_state(settle);
    ASSERT_TRUE(physics::run_until(settle, st, 0.05));
    ASSERT_TRUE(st.stuck[0]);
    ASSERT_TRUE(physics::run_until(m, st, 0.15));
    if (push < 0.6) EXPECT_EQ(st.position[0].x, 0.0);
    else  // breaks loose. (Just above the limit the model's stick test re-sticks it within a
          // few steps, so it creeps rather than sliding at (push - mu_k) g, as in Voxelyze.)
      EXPECT_GT(st.position[0].x, 1e-6);
  }
}

}  // namespace
}  // namespace evovox::test
