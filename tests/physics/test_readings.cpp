// The engine side of the readings of docs/readings.md: the viscous reading of the global damper
// (docs/fluid.md, "Viscous drag"), floor friction off, and the ambient air's buoyancy and drag.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.h"
#include "physics/environment.h"
#include "physics/measure.h"

namespace evovox::test {
namespace {

constexpr double kWaterViscosity = 8.9e-4;  // Pa s

// Only the medium: no gravity, floor or damping; `viscosity` and `density` as given.
physics::Settings medium(double density, double viscosity) {
  physics::Settings s = reference_settings();
  s.fluid.enabled = true;
  s.fluid.density = density;
  s.fluid.viscosity = viscosity;
  return s;
}

// Radius of the sphere of one voxel's volume.
double volume_radius() { return kS * std::cbrt(3.0 / (4.0 * std::numbers::pi)); }

TEST(ViscousDrag, ALoneVoxelFeelsTheStokesDragOfItsVolumeSphere) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1100), medium(0.0, kWaterViscosity), 4));
  const double r = volume_radius();
  EXPECT_DOUBLE_EQ(m.global_damp_lin[0], 6 * std::numbers::pi * kWaterViscosity * r);
  EXPECT_DOUBLE_EQ(m.global_damp_ang[0], 8 * std::numbers::pi * kWaterViscosity * r * r * r);
}

TEST(ViscousDrag, EachExposedFaceCarriesASixth) {
  // A 3x1x1 bar: the end voxels have 5 exposed faces, the middle one 4.
  const physics::Model m =
      physics::compile_model(physics::block_scene(3, 1, 1, material(1e6, 1100), medium(0.0, kWaterViscosity), 4));
  const double lone = 6 * std::numbers::pi * kWaterViscosity * volume_radius();
  EXPECT_DOUBLE_EQ(m.global_damp_lin[0], lone * 5 / 6);
  EXPECT_DOUBLE_EQ(m.global_damp_lin[1], lone * 4 / 6);
  EXPECT_DOUBLE_EQ(m.global_damp_lin[2], lone * 5 / 6);
}

TEST(ViscousDrag, NoneWithoutTheMedium) {
  physics::Settings s = medium(0.0, kWaterViscosity);
  s.fluid.enabled = false;
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1100), s, 4));
  EXPECT_EQ(m.global_damp_lin[0], 0.0);
  EXPECT_EQ(m.global_damp_ang[0], 0.0);
}

TEST(ViscousDrag, AVoxelCoastingInItSlowsExponentially) {
  // Linear drag c v alone: each semi-implicit step multiplies v by (1 - c dt / m).
  const physics::Model m =
      physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1100), medium(0.0, kWaterViscosity), 4));
  physics::State st = physics::make_state(m);
  const double v0 = 0.02;
  st.lin_mom[0] = {v0 * m.mass[0], 0, 0};
  const int steps = 20000;  // about 1 s: the drag's time constant m / c is 10 s
  for (int n = 0; n < steps; ++n) ASSERT_TRUE(physics::step(m, st));
  const double c = 6 * std::numbers::pi * kWaterViscosity * volume_radius();
  const double expected = v0 * std::pow(1 - c * m.dt / m.mass[0], steps);
  EXPECT_NEAR(st.lin_mom[0].x / m.mass[0], expected, 1e-10 * v0);
  EXPECT_LT(expected, 0.95 * v0);  // the test sees the drag
}

TEST(ViscousDrag, TheWaterPresetReadsItsNumberAsTheViscosity) {
  physics::Environment env = physics::environment_preset("water");
  physics::Settings s;
  physics::apply_environment(env, s);
  EXPECT_EQ(s.global_damping, 8.9e-4);
  EXPECT_EQ(s.fluid.viscosity, 0.0);
  env.global_damper = physics::GlobalDamper::Viscosity;
  physics::apply_environment(env, s);
  EXPECT_EQ(s.global_damping, 0.0);
  EXPECT_EQ(s.fluid.viscosity, 8.9e-4);
  env.global_damper = physics::GlobalDamper::Off;
  physics::apply_environment(env, s);
  EXPECT_EQ(s.global_damping, 0.0);
  EXPECT_EQ(s.fluid.viscosity, 0.0);
}

TEST(Friction, OffABlockSlidesOnAtItsSpeed) {
  // The 2x2x2 block of the slide test (test_floor.cpp), settled, then sent at 0.5 m/s: with the
  // friction on it stops after v^2 / (2 mu_k g) (2.5 cm); off, nothing horizontal acts on it.
  physics::Settings s = floor_settings();
  s.friction = false;
  const physics::Model m = physics::compile_model(physics::block_scene(2, 2, 2, floor_material(), s));
  physics::State st = physics::make_state(m);
  start_slide(m, st);
  const double x0 = physics::centre_of_mass(m, st).x, t0 = st.t;
  ASSERT_TRUE(physics::run_until(m, st, 0.5));
  EXPECT_NEAR(mean_vx(m, st), 0.5, 1e-9);
  EXPECT_NEAR(physics::centre_of_mass(m, st).x - x0, 0.5 * (st.t - t0), 1e-9);
}

TEST(AmbientAir, BuoyancyLightensAFallingVoxel) {
  // At rest the drag is zero, so the first step's velocity is (1 - rho_air / rho) g dt.
  for (const bool fluid : {true, false}) {
    physics::Settings s = reference_settings();
    physics::Environment air = physics::environment_preset("ground");
    air.fluid = fluid;
    air.global_damper = physics::GlobalDamper::Off;
    physics::apply_environment(air, s);
    s.floor = false;
    const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1000), s, 4));
    physics::State st = physics::make_state(m);
    ASSERT_TRUE(physics::step(m, st));
    const double lift = fluid ? 1.2 / 1000 : 0.0;
    EXPECT_NEAR(st.lin_mom[0].z / m.mass[0], -(1 - lift) * kG * m.dt, 1e-15);
  }
}

TEST(AmbientAir, DragSlowsAMovingVoxel) {
  // Two-sided face drag along x: both x faces, F = rho C_D s^2 v^2 (docs/fluid.md).
  physics::Settings s = reference_settings();
  physics::Environment air = physics::environment_preset("ground");
  air.global_damper = physics::GlobalDamper::Off;
  physics::apply_environment(air, s);
  s.gravity = s.floor = false;
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, material(1e6, 1000), s, 4));
  physics::State st = physics::make_state(m);
  const double v = 1.0;
  st.lin_mom[0] = {v * m.mass[0], 0, 0};
  ASSERT_TRUE(physics::step(m, st));
  const double force = 1.2 * 1.0 * kS * kS * v * v;
  EXPECT_NEAR(st.lin_mom[0].x / m.mass[0], v - force * m.dt / m.mass[0], 1e-15);
}

}  // namespace
}  // namespace evovox::test
