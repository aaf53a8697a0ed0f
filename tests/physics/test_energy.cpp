// Energy (docs/model.md §2.11): an undamped free body conserves energy to the integrator's order;
// with damping it never gains energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers.h"
#include "physics/measure.h"

namespace evovox::test {
namespace {

// A free 3x3x3 block spinning about z at 20 rad/s and stretched along x: large rotations,
// so the co-rotational frames are exercised along with every beam term.
physics::SceneDef spinning_block(double bond_damping, double dt_frac = 1.0) {
  physics::Settings s = reference_settings();
  s.bond_damping = bond_damping;
  s.dt_frac = dt_frac;
  physics::SceneDef scene = physics::block_scene(3, 3, 3, material(1e6, 1000), s);
  for (auto& v : scene.voxels) {
    const double x = (v.cell[0] - 1) * 0.01, y = (v.cell[1] - 1) * 0.01;
    v.velocity = {-20.0 * y + 0.2 * x / 0.01, 20.0 * x, 0.0};
  }
  return scene;
}

double total_energy(const physics::Model& m, const physics::State& st) {
  return physics::kinetic_energy(m, st) + physics::elastic_energy(m, st);
}

struct EnergyBand {
  double e0, band, first_half_mean, second_half_mean;
};

EnergyBand undamped_energy(double dt_frac) {
  const physics::Model m = physics::compile_model(spinning_block(0.0, dt_frac));
  physics::State st = physics::make_state(m);
  EnergyBand r{total_energy(m, st), 0, 0, 0};
  double lo = r.e0, hi = r.e0, sum[2] = {0, 0};
  int count[2] = {0, 0};
  while (st.t < 0.5) {
    EXPECT_TRUE(physics::step(m, st));
    const double e = total_energy(m, st);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    sum[st.t >= 0.25] += e;
    ++count[st.t >= 0.25];
  }
  r.band = (hi - lo) / r.e0;
  r.first_half_mean = sum[0] / count[0];
  r.second_half_mean = sum[1] / count[1];
  return r;
}

TEST(Energy, UndampedFreeBodyConservesEnergy) {
  // Semi-implicit Euler keeps a bounded energy error of order dt (at DtFrac 1 the stiffest mode
  // has omega dt = 1, so the band is several %), with no drift.
  const EnergyBand coarse = undamped_energy(1.0), fine = undamped_energy(0.25);
  EXPECT_LT(coarse.band, 0.15);
  EXPECT_LT(fine.band, 0.05);
  EXPECT_GT(coarse.band / fine.band, 3.0);  // first order: 4 for a 4x smaller step
  for (const EnergyBand& b : {coarse, fine})
    EXPECT_NEAR(b.second_half_mean, b.first_half_mean, 0.01 * b.e0);  // no drift
}

TEST(Energy, DampedBodyNeverGainsEnergy) {
  const physics::Model m = physics::compile_model(spinning_block(1.0));
  physics::State st = physics::make_state(m);
  const double e0 = total_energy(m, st);
  double last = e0;
  while (st.t < 0.3) {
    ASSERT_TRUE(physics::step(m, st));
    if (st.step % 20 == 0) {
      const double e = total_energy(m, st);
      EXPECT_LE(e, e0 * (1 + 1e-3)) << "t = " << st.t;
      last = e;
    }
  }
  // The spin (a rigid motion) is not damped by bond damping; the stretch vibration is.
  const double spin = 0.5 * 20.0 * 20.0 * [&] {
    double j = 0;
    for (int i = 0; i < m.n_voxels; ++i) {
      const double x = m.initial_position[i].x - 0.01, y = m.initial_position[i].y - 0.01;
      j += m.mass[i] * (x * x + y * y) + m.inertia[i];
    }
    return j;
  }();
  EXPECT_LT(last, e0);
  EXPECT_GT(last, 0.5 * spin);
}

// A 3x3x2 block released touching the floor and left for 60 s (1.3 M steps): it must come to rest
// and stay there, the long run that checks the float link stage (docs/engine.md, "Precision").
// Bounds: kinetic energy below 1e-15 J (all voxels below ~1e-7 m/s; measured 9e-22 J in float,
// 2e-31 J in double), no sideways creep beyond 1e-9 m and no sinking after 30 s beyond 1e-10 m
// (measured 2.5e-15 m in float, 0 in double).
TEST(Energy, SixtySecondSettleComesToRestAndStays) {
  const physics::Model m = physics::compile_model(physics::block_scene(3, 3, 2, floor_material(), floor_settings()));
  physics::State st = physics::make_state(m);
  const physics::Vec3 c0 = physics::centre_of_mass(m, st);
  ASSERT_TRUE(physics::run_until(m, st, 30.0));
  const physics::Vec3 c30 = physics::centre_of_mass(m, st);
  ASSERT_TRUE(physics::run_until(m, st, 60.0));
  const physics::Vec3 c60 = physics::centre_of_mass(m, st);
  std::printf("60 s settle: kinetic %.3e J, sideways %.3e m, z(60) - z(30) %.3e m\n", physics::kinetic_energy(m, st),
              std::hypot(c60.x - c0.x, c60.y - c0.y), c60.z - c30.z);
  EXPECT_LT(physics::kinetic_energy(m, st), 1e-15);
  EXPECT_LT(std::hypot(c60.x - c0.x, c60.y - c0.y), 1e-9);
  EXPECT_LT(std::abs(c60.z - c30.z), 1e-10);
}

}  // namespace
}  // namespace evovox::test
