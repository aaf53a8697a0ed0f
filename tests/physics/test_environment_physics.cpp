// The environment's physics beyond the paper's two (docs/environments.md): gravity's magnitude, an
// inclined floor (gravity tilted in the floor's frame), a friction scale and a uniform current,
// each against its analytical result.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.h"
#include "physics/environment.h"
#include "physics/measure.h"

namespace evovox::test {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// A lone voxel of the static-friction test (E 1e6, rho 1000, mu_s 0.6, mu_k 0.5) resting on the
// floor, with collision damping 0.8 and the floor tilted by `slope` degrees.
physics::SceneDef incline_scene(double slope, double direction = 0) {
  physics::Settings s = reference_settings();
  s.gravity = s.floor = true;
  s.collision_damping = 0.8;
  s.floor_slope = slope;
  s.floor_slope_direction = direction;
  return physics::block_scene(1, 1, 1, floor_material(), s);
}

// Settled on the level floor first (at t = 0 the normal force is zero, so any slope would slide
// it), then carried over to the tilted model: the same topology, so the state fits.
physics::State settled_on_level_floor() {
  const physics::Model level = physics::compile_model(incline_scene(0));
  physics::State st = physics::make_state(level);
  EXPECT_TRUE(physics::run_until(level, st, 0.05));
  EXPECT_TRUE(st.stuck[0]);
  return st;
}

TEST(Environment, LevelDefaultsGiveTheGravityOfBefore) {
  // Bit for bit: today's results depend on gravity being exactly (0, 0, -9.80665).
  const physics::Vec3 g = physics::gravity_vector(physics::Settings{});
  EXPECT_EQ(g.z, -9.80665);
  EXPECT_EQ(g.x, 0.0);
  EXPECT_EQ(g.y, 0.0);
  EXPECT_FALSE(physics::compile_model(incline_scene(0)).gravity_tilted);
}

TEST(Environment, TiltedGravityPointsDownhillAgainstTheUphillAzimuth) {
  physics::Settings s;
  s.floor_slope = 30, s.floor_slope_direction = 90;  // uphill along +y
  const physics::Vec3 g = physics::gravity_vector(s);
  // Rounding only: sin, cos of exact-ish angles.
  EXPECT_NEAR(g.x, 0.0, 1e-12);
  EXPECT_NEAR(g.y, -kG * 0.5, 1e-12);
  EXPECT_NEAR(g.z, -kG * std::cos(30 * kDegree), 1e-12);
}

TEST(Environment, BlockOnAnInclineHoldsBelowTheFrictionAngle) {
  // tan 29 deg = 0.554 < mu_s = 0.6: static friction holds it exactly (the stuck state zeroes
  // the tangential motion, so the position does not change at all).
  const physics::Model m = physics::compile_model(incline_scene(29));
  physics::State st = settled_on_level_floor();
  const double x0 = st.position[0].x;
  ASSERT_TRUE(physics::run_until(m, st, 0.3));
  EXPECT_EQ(st.position[0].x, x0);
  EXPECT_TRUE(st.stuck[0]);
}

TEST(Environment, BlockOnAnInclineBreaksLooseAboveTheFrictionAngle) {
  // tan 33 deg = 0.649 > mu_s: the block at rest moves downhill (-x). From rest it creeps: the
  // model's stick test (docs/model.md §2.4) re-sticks a voxel whose first slipping step is slower
  // than 2 mu_k g cos(theta) dt, as in Voxelyze; the rate once sliding is the next test's.
  const physics::Model m = physics::compile_model(incline_scene(33));
  physics::State st = settled_on_level_floor();
  const double x0 = st.position[0].x;
  ASSERT_TRUE(physics::run_until(m, st, 0.3));
  EXPECT_LT(st.position[0].x, x0 - 1e-6);
}

// The downhill (-x) speed's rise per second between t1 and t2 after the tilt, for a block set
// sliding downhill at 0.1 m/s (as the slide reference starts, tests/physics/test_floor.cpp).
double downhill_acceleration(double slope, double t1, double t2) {
  const physics::Model m = physics::compile_model(incline_scene(slope));
  physics::State st = settled_on_level_floor();
  st.lin_mom[0] = {-0.1 * m.mass[0], st.lin_mom[0].y, st.lin_mom[0].z};
  st.stuck[0] = 0;
  const double t0 = st.t;
  EXPECT_TRUE(physics::run_until(m, st, t0 + t1));
  const double v1 = -st.lin_mom[0].x * m.inv_mass[0], at1 = st.t;
  EXPECT_TRUE(physics::run_until(m, st, t0 + t2));
  const double v2 = -st.lin_mom[0].x * m.inv_mass[0];
  return (v2 - v1) / (st.t - at1);
}

TEST(Environment, BlockSlidingDownAnInclineAcceleratesAtTheCoulombRate) {
  // a = g (sin theta - mu_k cos theta), at 33 and 40 deg. The contact spring settles to the new
  // normal force (m g cos theta) within a few ms (collision damping 0.8), so the rate is taken
  // from 0.05 s to 0.15 s; semi-implicit Euler is exact for a constant force, so what is left is
  // the floor spring's residual ringing: 1 % of a. A normal force of m g instead of
  // m g cos theta (a tilt not applied to the contact) would be 60 % off at 33 deg, 45 % at 40.
  for (double slope : {33.0, 40.0}) {
    const double theta = slope * kDegree;
    const double expected = kG * (std::sin(theta) - 0.5 * std::cos(theta));
    EXPECT_NEAR(downhill_acceleration(slope, 0.05, 0.15), expected, 0.01 * expected) << slope << " deg";
  }
}

TEST(Environment, BuoyancyActsAgainstTiltedGravity) {
  // A neutrally buoyant voxel (the water's density) in tilted water with no floor: gravity and
  // buoyancy cancel along every axis, so it stays at rest; buoyancy along z only would leave
  // g sin(30 deg) = 4.9 m/s^2 downhill. Tolerance: rounding of rho V g against m g, per step.
  physics::Settings s = reference_settings();
  physics::apply_environment(physics::environment_preset("water"), s);
  s.global_damping = 0, s.floor = false, s.floor_slope = 30;
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e7, 995.0), s, 4));
  physics::State st = physics::make_state(m);
  ASSERT_TRUE(physics::run_until(m, st, 0.2));
  const physics::Vec3 p = st.lin_mom[0];
  EXPECT_LT((std::abs(p.x) + std::abs(p.y) + std::abs(p.z)) * m.inv_mass[0], 1e-9);
}

// The first step at which a voxel dropped from 5 voxels up reaches the floor, under `g` m/s^2
// set through an environment (the key's path into the engine).
double time_to_floor(double g) {
  physics::Environment env = physics::environment_preset("ground");
  env.fluid = false, env.global_damping = 0, env.gravity_acc = g;
  physics::Settings s = reference_settings();
  physics::apply_environment(env, s);
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1000), s, 5));
  physics::State st = physics::make_state(m);
  while (st.position[0].z > 0 && st.t < 2) EXPECT_TRUE(physics::step(m, st));
  return st.t;
}

TEST(Environment, FallTimeScalesAsOneOverTheRootOfGravity) {
  // t = sqrt(2 h / g), h = 0.05 m. The step that first reaches the floor is within one dt of the
  // free-fall instant (dt ~ 5e-5 s against t = 0.1 s on Earth), so 0.5 % on t and 1 % on the
  // ratio; the moon's 1.62 m/s^2 gives a ratio of 2.46, a magnitude ignored would give 1.
  const double earth = time_to_floor(kG), moon = time_to_floor(1.62);
  EXPECT_NEAR(earth, std::sqrt(2 * 0.05 / kG), 0.005 * earth);
  EXPECT_NEAR(moon, std::sqrt(2 * 0.05 / 1.62), 0.005 * moon);
  EXPECT_NEAR(moon / earth, std::sqrt(kG / 1.62), 0.01 * std::sqrt(kG / 1.62));
}

// How far (m) a settled 2x2x2 block of the task's box material (E 1e7, rho 1100, mu_s 0.6,
// mu_k 0.5) moves in 0.2 s under a push of 0.3 of its weight, with friction scaled by `scale`.
double pushed_box_travel(double scale) {
  physics::Settings s = floor_settings();
  s.friction_scale = scale;
  physics::Material box = material(1e7, 1100);
  box.mu_static = 0.6, box.mu_kinetic = 0.5;
  const physics::SceneDef resting = physics::block_scene(2, 2, 2, box, s);
  physics::SceneDef pushed = resting;
  for (physics::VoxelDef& v : pushed.voxels) v.ext_force = {0.3 * 1100 * kS * kS * kS * kG, 0, 0};
  const physics::Model settle = physics::compile_model(resting), m = physics::compile_model(pushed);
  physics::State st = physics::make_state(settle);
  EXPECT_TRUE(physics::run_until(settle, st, 0.05));
  const double x0 = physics::centre_of_mass(m, st).x;
  EXPECT_TRUE(physics::run_until(m, st, st.t + 0.2));
  return physics::centre_of_mass(m, st).x - x0;
}

TEST(Environment, FrictionScaleOfATenthLetsAPushMoveTheBox) {
  // At scale 1 the push (0.3 m g) is below mu_s m g = 0.6 m g: the block only shears elastically
  // (under a micrometre). At 0.1 it is above 0.06 m g and the block slides at
  // (0.3 - 0.05) g = 2.45 m/s^2: 0.049 m in 0.2 s; 10 % covers the start of the slide.
  EXPECT_LT(std::abs(pushed_box_travel(1.0)), 1e-6);
  const double slide = 0.5 * (0.3 - 0.05) * kG * 0.2 * 0.2;
  EXPECT_NEAR(pushed_box_travel(0.1), slide, 0.1 * slide);
}

TEST(Environment, NeutrallyBuoyantVoxelApproachesTheCurrentByTheQuadraticDragLaw) {
  // w = u - v obeys m dw/dt = -k c w^2 (k = rho C_D s^2 / 2, c = 2 faces across x, two-sided),
  // so w(t) = w0 / (1 + k c w0 t / m), with global damping off and gravity balanced by buoyancy.
  // Here k c w0 / m = 5 /s; explicit integration errs by about dt k c w0 / m (~1e-4) of w0, so
  // 1e-3 of w0; a linear law (w0 e^{-5t}) would be 0.0083 against 0.0003 at 1 s.
  physics::Settings s = reference_settings();
  physics::Environment river = physics::environment_preset("water");
  river.global_damping = 0, river.current = {0.05, 0, 0};
  physics::apply_environment(river, s);
  s.floor = false;
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e7, 995.0), s, 4));
  physics::State st = physics::make_state(m);
  const double w0 = 0.05, rate = 0.5 * 995.0 * 1.0 * kS * kS * 2 * w0 / m.mass[0];
  for (double t : {0.2, 0.5, 1.0}) {
    ASSERT_TRUE(physics::run_until(m, st, t));
    const double w = w0 - st.lin_mom[0].x * m.inv_mass[0];
    EXPECT_NEAR(w, w0 / (1 + rate * st.t), 1e-3 * w0) << "t = " << st.t;
  }
  EXPECT_NEAR(st.lin_mom[0].y, 0.0, 1e-15);
}

}  // namespace
}  // namespace evovox::test
