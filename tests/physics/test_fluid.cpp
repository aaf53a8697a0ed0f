// Under water (docs/model.md §2.7, 2.11; docs/fluid.md): buoyancy, two- and one-sided face drag, the
// drag limit, propulsion by a phase wave and energy. A grown robot in water: tests/develop; VXA
// water scenes and `evovox simulate`: tests/io.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "base/error.h"
#include "helpers.h"
#include "physics/environment.h"
#include "physics/measure.h"
#include "physics/stages.h"

namespace evovox::test {
namespace {

using physics::DragMode;
using physics::Vec3;

constexpr double kWater = 995.0;

// The water preset with everything else of the reference scenes off (no damping, no floor).
physics::Settings water(bool gravity = true) {
  physics::Settings s = reference_settings();
  physics::apply_environment(physics::environment_preset("water"), s);
  s.gravity = gravity;
  s.floor = false;
  return s;
}

// A lone voxel of `density` four voxels up, in `settings`.
physics::Model lone_voxel(double density, const physics::Settings& settings) {
  return physics::compile_model(physics::block_scene(1, 1, 1, material(1e7, density), settings, 4));
}

double vz(const physics::Model& m, const physics::State& st, int i = 0) { return st.lin_mom[i].z * m.inv_mass[i]; }

// ---------------------------------------------------------------------------------------------
// Presets (docs/model.md §3)

TEST(Fluid, EnvironmentPresets) {
  const physics::Environment ground = physics::environment_preset("ground");
  const physics::Environment sea = physics::environment_preset("water");
  EXPECT_EQ(ground.fluid_density, 1.2);
  EXPECT_EQ(ground.global_damping, 1.8e-5);
  EXPECT_EQ(sea.fluid_density, 995.0);
  EXPECT_EQ(sea.global_damping, 8.9e-4);
  for (const auto& env : {ground, sea}) {
    EXPECT_TRUE(env.fluid);
    EXPECT_EQ(env.drag_coefficient, 1.0);
    EXPECT_EQ(env.drag_mode, DragMode::TwoSided);
  }
  physics::Settings s;
  s.gravity = s.floor = false;
  physics::apply_environment(sea, s);
  EXPECT_TRUE(s.gravity && s.floor && s.fluid.enabled);
  EXPECT_EQ(s.fluid.density, 995.0);
  EXPECT_EQ(s.global_damping, 8.9e-4);
  EXPECT_THROW(physics::environment_preset("space"), InputError);
}

TEST(Fluid, PresetNamesReadBackToTheirPresets) {
  EXPECT_EQ(physics::preset_names(), (std::vector<std::string>{"ground", "water", "ice", "slope", "moon", "river"}));
  for (const std::string& name : physics::preset_names()) EXPECT_EQ(physics::environment_preset(name).name, name);
  try {
    physics::environment_preset("space", "--env");
    FAIL() << "space is not an environment";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--env: unknown environment 'space' (expected ground, water, ice, slope, moon or river)");
  }
}

// Each new preset is its base with the one key that makes it (docs/environments.md, "Presets").
TEST(Fluid, PresetsAreTheirBaseWithTheirKey) {
  const physics::Environment ground = physics::environment_preset("ground"),
                             water = physics::environment_preset("water");
  physics::Environment ice = ground, slope = ground, moon = ground, river = water;
  ice.name = "ice", ice.friction_scale = 0.1;
  slope.name = "slope", slope.floor_slope = 10.0;
  moon.name = "moon", moon.gravity_acc = 1.62, moon.fluid = false;
  river.name = "river", river.current = {-0.05, 0.0, 0.0};
  for (const physics::Environment& e : {ice, slope, moon, river})
    EXPECT_TRUE(physics::environment_preset(e.name) == e) << e.name;
}

// ---------------------------------------------------------------------------------------------
// Buoyancy and terminal speed

// A bone voxel (rho 2000) sinking in water: weight minus buoyancy (rho_s - rho_f) s^3 g against
// the drag of its two z faces, 2 * (1/2 rho_f C_D s^2 v^2). Global damping is off here: in the
// water preset it is of the same size as the drag at these speeds (docs/fluid.md).
double terminal_speed(DragMode mode, double density) {
  physics::Settings s = water();
  s.global_damping = 0.0;
  s.fluid.drag_mode = mode;
  const physics::Model m = lone_voxel(density, s);
  physics::State st = physics::make_state(m);
  EXPECT_TRUE(physics::run_until(m, st, 1.0));
  EXPECT_EQ(st.lin_mom[0].x, 0.0);
  EXPECT_EQ(st.lin_mom[0].y, 0.0);
  EXPECT_EQ(length(st.ang_mom[0]), 0.0);
  const double v = vz(m, st);
  physics::run_until(m, st, 1.1);
  EXPECT_NEAR(vz(m, st), v, 1e-9 * std::abs(v)) << "not yet terminal";
  return v;
}

TEST(Fluid, BoneVoxelSinksAtTheTwoSidedTerminalSpeed) {
  const double v = terminal_speed(DragMode::TwoSided, 2000.0);
  const double expected = std::sqrt((2000.0 - kWater) * kS * kG / (kWater * 1.0));  // 0.31473
  std::printf("two-sided terminal speed %.6f m/s, analytical %.6f m/s (%+.1e)\n", -v, expected, -v / expected - 1);
  EXPECT_LT(v, 0.0);
  EXPECT_NEAR(-v, expected, 0.01 * expected);
  EXPECT_NEAR(-v, expected, 1e-4 * expected);  // in fact much closer than the 1 % asked
}

TEST(Fluid, OneSidedTerminalSpeedIsThatOfOneFace) {
  const double v = terminal_speed(DragMode::OneSided, 2000.0);
  const double expected = std::sqrt(2.0 * (2000.0 - kWater) * kS * kG / (kWater * 1.0));
  std::printf("one-sided terminal speed %.6f m/s, analytical %.6f m/s (%+.1e)\n", -v, expected, -v / expected - 1);
  EXPECT_NEAR(-v, expected, 0.01 * expected);
  EXPECT_NEAR(-v, expected, 1e-4 * expected);
}

TEST(Fluid, FatVoxelRises) {
  const double v = terminal_speed(DragMode::TwoSided, 900.0);
  const double expected = std::sqrt((kWater - 900.0) * kS * kG / kWater);
  std::printf("fat voxel rises at %.6f m/s, analytical %.6f m/s (%+.1e)\n", v, expected, v / expected - 1);
  EXPECT_GT(v, 0.0);
  EXPECT_NEAR(v, expected, 0.01 * expected);
}

TEST(Fluid, VoxelOfTheFluidsDensityStaysPut) {
  // The full water preset (global damping on) and the floor far below.
  physics::Settings s = water();
  const physics::Model m = lone_voxel(kWater, s);
  physics::State st = physics::make_state(m);
  ASSERT_TRUE(physics::run_until(m, st, 1.0));
  const double drift = length(st.position[0] - m.initial_position[0]);
  std::printf("neutral voxel drift over 1 s: %.3e m\n", drift);
  EXPECT_LT(drift, 1e-6);
}

TEST(Fluid, BuoyancyFollowsTheCurrentVolume) {
  // A voxel heated by 10 degC with CTE 0.01 has b = 1.1 s: buoyancy rho_f b^3 g.
  physics::Settings s = water();
  s.temp_offset = 10.0;
  physics::Material mat = material(1e7, 2000.0);
  mat.cte = 0.01;
  const physics::Model m = physics::compile_model(physics::block_scene(1, 1, 1, mat, s));
  physics::State st = physics::make_state(m);
  st.force[0] = {};
  physics::stage_fluid(m, st);
  const double b = 1.1 * kS;
  EXPECT_NEAR(st.force[0].z, kWater * b * b * b * kG, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Face drag

Vec3 face_normal(int dir) {
  const double sign = dir % 2 == 0 ? 1.0 : -1.0;
  return {dir / 2 == 0 ? sign : 0.0, dir / 2 == 1 ? sign : 0.0, dir / 2 == 2 ? sign : 0.0};
}

// docs/model.md §2.7 face by face, written out independently of the stage: force and moment of every
// exposed face on its voxel.
void reference_drag(const physics::Model& m, const physics::State& st, std::vector<Vec3>& force,
                    std::vector<Vec3>& moment) {
  const auto& fl = m.settings.fluid;
  force.assign(m.n_voxels, Vec3{});
  moment.assign(m.n_voxels, Vec3{});
  for (size_t f = 0; f < m.exposed_face_voxel.size(); ++f) {
    const int i = m.exposed_face_voxel[f];
    const Vec3 n = rotate(st.orientation[i], face_normal(m.exposed_face_dir[f]));
    const Vec3 r = (0.5 * st.rest_size[i]) * n;
    const Vec3 v = m.inv_mass[i] * st.lin_mom[i], omega = m.inv_inertia[i] * st.ang_mom[i];
    const double w = dot(v + cross(omega, r), n);
    const double p = fl.drag_mode == DragMode::TwoSided ? std::abs(w) * w : std::max(w, 0.0) * w;
    const Vec3 F = (-0.5 * fl.density * fl.drag_coefficient * m.s * m.s * p) * n;
    force[i] += F;
    moment[i] += cross(r, F);
  }
}

// A rigidly moving 2x2x2 block (velocity v, spin omega about its centre, all voxels rotated by q),
// no gravity: the stage's forces per voxel and in total against the face sums.
void check_block_drag(DragMode mode, physics::Quat q, Vec3 v, Vec3 omega) {
  physics::Settings s = water(false);
  s.fluid.drag_mode = mode;
  s.fluid.drag_coefficient = 1.3;
  const physics::Model m = physics::compile_model(physics::block_scene(2, 2, 2, material(1e6, 1100), s));
  ASSERT_EQ(m.exposed_face_voxel.size(), 24u);
  physics::State st = physics::make_state(m);
  const Vec3 centre{0.5 * kS, 0.5 * kS, 0.5 * kS};
  for (int i = 0; i < m.n_voxels; ++i) {
    const Vec3 r = rotate(q, m.initial_position[i] - centre);
    st.position[i] = centre + r;
    st.orientation[i] = q;
    st.lin_mom[i] = m.mass[i] * (v + cross(omega, r));
    st.ang_mom[i] = m.inertia[i] * omega;
    st.force[i] = st.moment[i] = {};
  }
  physics::stage_fluid(m, st);
  std::vector<Vec3> ref_f, ref_m;
  reference_drag(m, st, ref_f, ref_m);
  Vec3 total{}, ref_total{};
  for (int i = 0; i < m.n_voxels; ++i) {
    EXPECT_LT(length(st.force[i] - ref_f[i]), 1e-12 * (1 + length(ref_f[i]))) << "voxel " << i;
    EXPECT_LT(length(ref_m[i]), 1e-18);  // a face-centre force along the normal has no torque
    EXPECT_EQ(length(st.moment[i]), 0.0);
    total += st.force[i];
    ref_total += ref_f[i];
  }
  EXPECT_LT(length(total - ref_total), 1e-12 * length(ref_total));
  EXPECT_GT(length(total), 0.0);
}

TEST(Fluid, DragOnATranslatingBlockIsTheSumOverItsExposedFaces) {
  const Vec3 v{0.3, -0.2, 0.1};
  for (DragMode mode : {DragMode::TwoSided, DragMode::OneSided}) {
    check_block_drag(mode, physics::Quat{}, v, {});
    check_block_drag(mode, normalized(physics::Quat{0.9, 0.2, -0.3, 0.25}), v, {});
  }
  // And in closed form, unrotated: the block's projected area 4 s^2 on each axis, front and back
  // (two-sided) or front only (one-sided).
  for (DragMode mode : {DragMode::TwoSided, DragMode::OneSided}) {
    physics::Settings s = water(false);
    s.fluid.drag_mode = mode;
    physics::SceneDef scene = physics::block_scene(2, 2, 2, material(1e6, 1100), s);
    for (auto& vox : scene.voxels) vox.velocity = {v.x, v.y, v.z};
    const physics::Model m = physics::compile_model(scene);
    physics::State st = physics::make_state(m);
    physics::stage_fluid(m, st);
    Vec3 total{};
    for (int i = 0; i < st.force.size(); ++i) total += st.force[i];
    const double faces = mode == DragMode::TwoSided ? 2.0 : 1.0;
    const double k = faces * 0.5 * kWater * 1.0 * 4 * kS * kS;
    EXPECT_NEAR(total.x, -k * std::abs(v.x) * v.x, 1e-15);
    EXPECT_NEAR(total.y, -k * std::abs(v.y) * v.y, 1e-15);
    EXPECT_NEAR(total.z, -k * std::abs(v.z) * v.z, 1e-15);
  }
}

TEST(Fluid, DragOnASpinningBlockIsTheSumOverItsExposedFaces) {
  for (DragMode mode : {DragMode::TwoSided, DragMode::OneSided})
    check_block_drag(mode, normalized(physics::Quat{0.7, -0.1, 0.5, 0.3}), {0.05, 0.1, -0.02}, {4.0, -7.0, 11.0});
}

TEST(Fluid, InteriorFacesHaveNoDrag) {
  // A 3x3x3 block: the centre voxel has no exposed face, and no drag however it moves.
  physics::SceneDef scene = physics::block_scene(3, 3, 3, material(1e6, 1100), water(false));
  scene.voxels[13].velocity = {1.0, 2.0, 3.0};
  const physics::Model m = physics::compile_model(scene);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(m.fluid_faces_pos[a][13] + m.fluid_faces_neg[a][13], 0.0) << "axis " << a;
  physics::State st = physics::make_state(m);
  physics::stage_fluid(m, st);
  EXPECT_EQ(length(st.force[13]), 0.0);
}

TEST(Fluid, DragNeverReversesTheNormalSpeed) {
  // An absurd drag coefficient: uncapped, one step of drag would reverse the speed many times
  // over. Capped, drag alone brings the normal speed to zero in one step and not past it.
  physics::Settings s = water(false);
  s.fluid.drag_coefficient = 1e9;
  for (DragMode mode : {DragMode::TwoSided, DragMode::OneSided}) {
    s.fluid.drag_mode = mode;
    physics::SceneDef scene = physics::block_scene(1, 1, 1, material(1e6, 1000), s);
    scene.voxels[0].velocity = {0.5, -0.25, 0.01};
    const physics::Model m = physics::compile_model(scene);
    physics::State st = physics::make_state(m);
    ASSERT_TRUE(physics::step(m, st));
    const Vec3 v = m.inv_mass[0] * st.lin_mom[0];
    EXPECT_GE(v.x, -1e-15);  // zero up to round-off, never reversed
    EXPECT_LE(v.y, 1e-15);
    EXPECT_GE(v.z, -1e-15);
    EXPECT_LT(length(v), 1e-12);
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(physics::step(m, st));
    EXPECT_LT(length(m.inv_mass[0] * st.lin_mom[0]), 1e-12);
  }
  // An ordinary drag is not touched by the limit.
  physics::Settings plain = water(false);
  physics::SceneDef scene = physics::block_scene(1, 1, 1, material(1e6, 1000), plain);
  scene.voxels[0].velocity = {0.0, 0.0, -2.0};
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  physics::stage_fluid(m, st);
  EXPECT_NEAR(st.force[0].z, 2 * 0.5 * kWater * kS * kS * 4.0, 1e-12);
}

TEST(Fluid, NoFluidLeavesTheForcesAlone) {
  physics::Settings s = water();
  s.fluid.enabled = false;
  physics::SceneDef scene = physics::block_scene(2, 2, 2, material(1e6, 1100), s);
  for (auto& v : scene.voxels) v.velocity = {1.0, 2.0, 3.0};
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  for (int i = 0; i < m.n_voxels; ++i) st.force[i] = {0.125 * i, -1.0, 2.0};
  const physics::Vec3Columns before = st.force;
  physics::stage_fluid(m, st);
  for (int i = 0; i < m.n_voxels; ++i) {
    EXPECT_EQ(st.force[i].x, before[i].x);
    EXPECT_EQ(st.force[i].y, before[i].y);
    EXPECT_EQ(st.force[i].z, before[i].z);
  }
}

// ---------------------------------------------------------------------------------------------
// Propulsion (docs/model.md §2.7): a 6x1x1 bar of soft muscle (the paper's: E 1e6, rho 1100, CTE 0.02,
// 7 degC at 50 Hz), no gravity, in the water preset (global damping on). Phase of voxel i:
// -lag * i, a wave running towards +x.

struct Swim {
  double start_drift;  // m, centre of mass x over the first 0.2 s (the start-up transient)
  double speed;        // m/s, mean over t in [0.5, 1] s, steady cycles
  double max_offset;   // m, largest |centre of mass - start| seen (any direction)
};

Swim swim(double lag, const physics::Settings& s) {
  physics::Material muscle = material(1e6, 1100);
  muscle.cte = 0.02;
  physics::SceneDef scene = physics::block_scene(6, 1, 1, muscle, s);
  for (auto& v : scene.voxels) v.amplitude = 7.0;
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  for (int i = 0; i < m.n_voxels; ++i) physics::set_phase(st, i, -lag * i);
  const Vec3 c0 = physics::centre_of_mass(m, st);
  Swim r{0, 0, 0};
  Vec3 c_half{};
  while (st.t < 1.0) {
    EXPECT_TRUE(physics::step(m, st));
    const Vec3 c = physics::centre_of_mass(m, st);
    r.max_offset = std::max(r.max_offset, length(c - c0));
    if (r.start_drift == 0 && st.t >= 0.2) r.start_drift = c.x - c0.x;
    if (c_half.x == 0 && st.t >= 0.5) c_half = c;
    if (st.t >= 1.0) r.speed = (c.x - c_half.x) / 0.5;
  }
  return r;
}

physics::Settings swim_settings() {
  physics::Settings s = water(false);
  s.bond_damping = 1.0;
  return s;
}

TEST(Fluid, BarWithMusclesInPhaseDoesNotSwim) {
  const Swim r = swim(0.0, swim_settings());
  // By symmetry the bar only breathes; what is left is round-off. 50 cycles in 1 s. With the
  // beams in float the forces on mirror voxels differ by their last bit, which the nonlinear drag
  // turns into a net push: the round-off is then ~1e-12 m (measured 1.04e-12; 8.7e-17 in double).
  std::printf("in-phase bar: largest centre-of-mass offset %.3e m, %.3e m per cycle\n", r.max_offset, r.speed * 0.02);
  EXPECT_LT(r.max_offset, sizeof(physics::Real) == 8 ? 1e-12 : 1e-11);
  EXPECT_LT(std::abs(r.speed) * 0.02, 1e-13);  // per cycle
}

TEST(Fluid, BarWithAPhaseWaveSwims) {
  // Half a wavelength along the bar (lag pi/6 per voxel).
  const Swim r = swim(std::numbers::pi / 6, swim_settings());
  std::printf("phase-wave bar: %.3e m in the first 0.2 s, then %.3e m/s (%.3e m per cycle)\n", r.start_drift, r.speed,
              r.speed * 0.02);
  EXPECT_GT(std::abs(r.speed), 1e-4);  // measured -3.1e-4 m/s (towards -x)
  EXPECT_LT(r.speed, 0.0);
  // One-sided drag: the faces only resist moving outwards; the bar swims faster.
  physics::Settings one = swim_settings();
  one.fluid.drag_mode = DragMode::OneSided;
  const Swim r1 = swim(std::numbers::pi / 6, one);
  std::printf("phase-wave bar, one-sided drag: %.3e m/s\n", r1.speed);
  EXPECT_GT(std::abs(r1.speed), 1e-4);
}

TEST(Fluid, GlobalDampingAloneCannotPropel) {
  // The water preset's global damping, no drag: neither in phase nor with a wave does the centre
  // of mass move (beyond round-off).
  physics::Settings s = swim_settings();
  s.fluid.enabled = false;
  ASSERT_GT(s.global_damping, 0.0);
  for (double lag : {0.0, std::numbers::pi / 6, std::numbers::pi / 3}) {
    const Swim r = swim(lag, s);
    std::printf("global damping only, lag %.3f: largest centre-of-mass offset %.3e m\n", lag, r.max_offset);
    EXPECT_LT(r.max_offset, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Energy and stability

TEST(Fluid, DragNeverAddsKineticEnergy) {
  // A 3x3x3 block released moving and spinning, in water without gravity, no actuation; the
  // paper's bond damping. Drag and damping only take energy out.
  physics::Settings s = water(false);
  s.bond_damping = 1.0;
  s.dt_frac = 0.9;
  physics::SceneDef scene = physics::block_scene(3, 3, 3, material(1e6, 1100), s);
  const Vec3 omega{3.0, -5.0, 8.0}, v{0.2, 0.1, -0.3};
  for (auto& vox : scene.voxels) {
    const Vec3 r{(vox.cell[0] - 1) * kS, (vox.cell[1] - 1) * kS, (vox.cell[2] - 1) * kS};
    const Vec3 u = v + cross(omega, r);
    vox.velocity = {u.x, u.y, u.z};
  }
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  // The initial angular momenta of the voxels (make_state starts them at zero) are part of the
  // rigid rotation.
  for (int i = 0; i < m.n_voxels; ++i) st.ang_mom[i] = m.inertia[i] * omega;
  double last = physics::kinetic_energy(m, st), worst = 0;
  const double e0 = last;
  while (st.t < 0.5) {
    ASSERT_TRUE(physics::step(m, st));
    const double e = physics::kinetic_energy(m, st);
    worst = std::max(worst, (e - last) / e0);
    last = e;
  }
  std::printf("kinetic energy %.4e J -> %.4e J; largest one-step rise %.3e of the start\n", e0, last, worst);
  EXPECT_LE(worst, 0.0);
  EXPECT_LT(last, 0.5 * e0);
}

}  // namespace
}  // namespace evovox::test
