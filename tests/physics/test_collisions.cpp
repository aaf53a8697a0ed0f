// Voxel-voxel contacts (docs/model.md §2.5): stacking, pushing, and self-contact beyond the hop limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "helpers.h"
#include "physics/measure.h"
#include "physics/stages.h"

namespace evovox::test {
namespace {

physics::Settings contact_settings() {
  physics::Settings s = reference_settings();
  s.gravity = true;
  s.floor = true;
  s.collisions = true;
  s.bond_damping = 1.0;
  s.collision_damping = 0.8;
  s.global_damping = 0.01;
  return s;
}

physics::Material rubber() {
  physics::Material m = material(1e6, 1000);
  m.mu_static = 0.6;
  m.mu_kinetic = 0.5;
  return m;
}

// Adds an a*b*c block of group g with its lowest cell at (x0, y0, z0).
void add_block(physics::SceneDef& scene, int x0, int y0, int z0, int a, int b, int c, int g) {
  for (int z = z0; z < z0 + c; ++z)
    for (int y = y0; y < y0 + b; ++y)
      for (int x = x0; x < x0 + a; ++x) {
        physics::VoxelDef v;
        v.cell = {x, y, z};
        v.group = g;
        scene.voxels.push_back(v);
      }
}

double min_distance_between_bodies(const physics::Model& m, const physics::State& st, int b1, int b2) {
  double best = INFINITY;
  for (int i = 0; i < m.n_voxels; ++i)
    for (int j = 0; j < m.n_voxels; ++j)
      if (m.body[i] == b1 && m.body[j] == b2) best = std::min(best, length(st.position[i] - st.position[j]));
  return best;
}

TEST(Collisions, DroppedBodiesComeToRestStacked) {
  physics::SceneDef scene;
  scene.settings = contact_settings();
  scene.materials = {rubber()};
  scene.lattice = {3, 3, 8};
  add_block(scene, 0, 0, 0, 3, 3, 2, 0);  // lower block on the floor
  add_block(scene, 0, 0, 5, 3, 3, 2, 1);  // upper block, 3 cells above, falls onto it
  const physics::Model m = physics::compile_model(scene);
  ASSERT_EQ(m.n_bodies, 2);
  physics::State st = physics::make_state(m);
  ASSERT_TRUE(physics::run_until(m, st, 1.0)) << physics::to_string(st.divergence);
  const auto com = physics::body_centres(m, st);
  // Resting on contact spheres (radius 0.625 s each): centres ~1.25 s apart, never closer than a
  // lattice pitch, and at rest.
  const double gap = min_distance_between_bodies(m, st, 0, 1);
  EXPECT_GT(gap, 1.0 * m.s);
  EXPECT_LT(gap, 1.3 * m.s);
  EXPECT_GT(com[1].z - com[0].z, 2.0 * m.s);
  EXPECT_LT(physics::kinetic_energy(m, st), 1e-9);
  EXPECT_GT(st.contact_rebuilds, 1);  // the falling block moved beyond the margin
}

TEST(Collisions, WithoutContactsTheBodiesInterpenetrate) {
  // The same scene with collisions off: the check above is not vacuous.
  physics::SceneDef scene;
  scene.settings = contact_settings();
  scene.settings.collisions = false;
  scene.materials = {rubber()};
  scene.lattice = {3, 3, 8};
  add_block(scene, 0, 0, 0, 3, 3, 2, 0);
  add_block(scene, 0, 0, 5, 3, 3, 2, 1);
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  ASSERT_TRUE(physics::run_until(m, st, 0.3));
  EXPECT_LT(min_distance_between_bodies(m, st, 0, 1), 0.9 * m.s);
}

TEST(Collisions, PushedBodyMovesARestingBlock) {
  physics::SceneDef scene;
  scene.settings = contact_settings();
  scene.materials = {rubber()};
  scene.settings.global_damping = 0.0;  // 0.01 would stop the pusher within ~2 cm
  scene.lattice = {12, 3, 3};
  add_block(scene, 0, 0, 0, 3, 3, 3, 0);  // pusher
  add_block(scene, 5, 0, 0, 3, 3, 3, 1);  // resting block, 2 cells away
  for (auto& v : scene.voxels)
    if (v.group == 0) v.velocity = {1.0, 0, 0};  // slides ~10 cm on its own before friction stops it
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  const auto before = physics::body_centres(m, st);
  ASSERT_TRUE(physics::run_until(m, st, 1.0)) << physics::to_string(st.divergence);
  const auto after = physics::body_centres(m, st);
  EXPECT_GT(after[1].x - before[1].x, 0.5 * m.s);  // the block was pushed along
  EXPECT_GT(min_distance_between_bodies(m, st, 0, 1), 0.9 * m.s);
}

// A U-shaped body whose arm tips are 16 link hops apart; one arm is thrown at the other.
physics::SceneDef folded_u(bool collisions) {
  physics::SceneDef scene;
  scene.settings = contact_settings();
  scene.settings.gravity = scene.settings.floor = false;
  scene.settings.collisions = collisions;
  scene.materials = {material(1e5, 1000)};  // floppy, so the arm reaches the other one
  scene.lattice = {3, 1, 8};
  add_block(scene, 0, 0, 0, 3, 1, 1, 0);  // base
  add_block(scene, 0, 0, 1, 1, 1, 7, 0);  // left arm
  add_block(scene, 2, 0, 1, 1, 1, 7, 0);  // right arm
  for (auto& v : scene.voxels)
    if (v.cell[0] == 2 && v.cell[2] >= 3) v.velocity = {-1.0, 0, 0};
  return scene;
}

double min_tip_gap(bool collisions) {
  const physics::Model m = physics::compile_model(folded_u(collisions));
  EXPECT_EQ(m.n_bodies, 1);
  physics::State st = physics::make_state(m);
  double gap = INFINITY;
  int left = -1, right = -1;
  for (int i = 0; i < m.n_voxels; ++i) {
    if (m.cell[i] == std::array<int, 3>{0, 0, 7}) left = i;
    if (m.cell[i] == std::array<int, 3>{2, 0, 7}) right = i;
  }
  while (st.t < 0.1) {
    EXPECT_TRUE(physics::step(m, st));
    gap = std::min(gap, length(st.position[left] - st.position[right]));
  }
  return gap;
}

TEST(Collisions, SelfContactBeyondTheHopLimitRepels) {
  EXPECT_LT(min_tip_gap(false), 0.5 * 0.01);  // without contacts the arms pass through
  EXPECT_GT(min_tip_gap(true), 0.8 * 0.01);   // with contacts the tips bounce apart
}

// Link hops from voxel a to every voxel, by breadth-first search over all links (-1: unreachable,
// another body).
std::vector<int> hops_from(const physics::Model& m, int a) {
  std::vector<int> hops(m.n_voxels, -1);
  std::vector<int> queue{a};
  hops[a] = 0;
  for (size_t i = 0; i < queue.size(); ++i)
    for (int l = 0; l < m.n_links(); ++l) {
      const int u = queue[i], n = m.link_neg[l], p = m.link_pos[l];
      const int o = n == u ? p : p == u ? n : -1;
      if (o >= 0 && hops[o] < 0) hops[o] = hops[u] + 1, queue.push_back(o);
    }
  return hops;
}

// Every pair of surface voxels nearer than the cutoff, but those of one body fewer than 6 hops
// apart, by brute force.
std::set<std::pair<int, int>> candidates_by_brute_force(const physics::Model& m, const physics::State& st) {
  const double cutoff = physics::contact_candidate_cutoff(m);
  std::set<std::pair<int, int>> pairs;
  for (int a : m.surface_voxels) {
    const std::vector<int> hops = hops_from(m, a);
    for (int b : m.surface_voxels) {
      const bool near_in_body = hops[b] >= 0 && hops[b] < 6;
      if (a < b && length(st.position[b] - st.position[a]) < cutoff && !near_in_body) pairs.insert({a, b});
    }
  }
  return pairs;
}

// One surface voxel F 47 km away, whose cell index overflows into the next field of its key (a
// diverging state), and two of different bodies, A and B, one cell apart in y, that sort after
// it: F's rows come after A's in key order, so the cursors F left behind must step back for A to
// find B.
void place_overflowing_voxel(const physics::Model& m, physics::State& st) {
  const double cell = physics::contact_candidate_cutoff(m);
  const int a = m.surface_voxels.front();
  const auto other = [&](auto differs) {
    return *std::find_if(m.surface_voxels.begin(), m.surface_voxels.end(), differs);
  };
  const int b = other([&](int v) { return m.body[v] != m.body[a]; });
  const int f = other([&](int v) { return v != a && v != b; });
  st.position[f] = physics::Vec3{(std::ldexp(1.0, 21) + 5.5) * cell, 1.5 * cell, 0.5 * cell};
  st.position[a] = physics::Vec3{1.5 * cell, 2.5 * cell, 0.5 * cell};
  st.position[b] = physics::Vec3{1.5 * cell, 3.5 * cell, 0.5 * cell};
}

// Three bodies: two blocks and a long bar that can touch itself.
physics::SceneDef three_bodies() {
  physics::SceneDef scene;
  scene.settings = contact_settings();
  scene.materials = {rubber()};
  scene.lattice = {12, 6, 6};
  add_block(scene, 0, 0, 0, 3, 3, 3, 0);
  add_block(scene, 3, 0, 1, 3, 2, 2, 1);
  add_block(scene, 0, 4, 0, 12, 1, 1, 2);
  return scene;
}

// The search (a sorted grid with a cursor per row of cells) finds exactly the brute-force pairs,
// each once, in shaken heaps of the three bodies.
TEST(Collisions, TheSearchFindsEveryPairNearerThanTheCutoff) {
  const physics::Model m = physics::compile_model(three_bodies());
  std::mt19937 rng(11);
  int found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Squeezed towards the middle, so that the bar's ends and the bodies come within reach.
    physics::State st = physics::make_state(m);
    const double squeeze = 0.3 + 0.02 * trial;
    std::uniform_real_distribution<double> jitter(-0.8 * m.s, 0.8 * m.s);
    for (int i = 0; i < m.n_voxels; ++i) {
      const physics::Vec3 x = st.position[i];
      st.position[i] = physics::Vec3{squeeze * x.x + jitter(rng), squeeze * x.y + jitter(rng), x.z + jitter(rng)};
    }
    if (trial % 4 == 3) place_overflowing_voxel(m, st);
    physics::stage_collisions(m, st);
    std::set<std::pair<int, int>> searched;
    for (int k = 0; k < st.n_pairs; ++k) {
      const auto [a, b] = std::minmax(st.pair_a[k], st.pair_b[k]);
      EXPECT_TRUE(searched.insert({a, b}).second) << "pair " << a << "-" << b << " found twice";
    }
    EXPECT_EQ(searched, candidates_by_brute_force(m, st)) << "trial " << trial;
    found += st.n_pairs;
  }
  EXPECT_GT(found, 40 * 20);  // the heaps are close: many pairs per trial
}

TEST(Collisions, NeighboursWithinFiveHopsAreExcluded) {
  physics::Settings s = contact_settings();
  const physics::Model m = physics::compile_model(physics::block_scene(8, 1, 1, rubber(), s));
  // Voxel 0 is near 1..5 (fewer than 6 hops), not 6 or 7.
  std::vector<int32_t> near;
  for (int b = 1; b < m.n_voxels; ++b)
    if (physics::near_in_body(m, 0, b)) near.push_back(b);
  EXPECT_EQ(near, (std::vector<int32_t>{1, 2, 3, 4, 5}));
}

// The hop test by lattice steps and exceptions agrees with a breadth-first search on every pair of
// surface voxels of one body: in the U, whose arms are 2 steps apart and up to 16 hops (the
// exceptions), and in the three bodies of the search test above.
TEST(Collisions, NearInBodyIsFewerThanSixHops) {
  for (const physics::SceneDef& scene : {folded_u(true), three_bodies()}) {
    const physics::Model m = physics::compile_model(scene);
    int near = 0, far = 0;
    for (int a : m.surface_voxels) {
      const std::vector<int> hops = hops_from(m, a);
      for (int b : m.surface_voxels)
        if (b != a && m.body[b] == m.body[a]) {
          EXPECT_EQ(physics::near_in_body(m, a, b), hops[b] < 6) << a << "-" << b << ", " << hops[b] << " hops";
          ++(hops[b] < 6 ? near : far);
        }
    }
    EXPECT_GT(near, 50);
    EXPECT_GT(far, 20);
  }
  const physics::Model u = physics::compile_model(folded_u(true));
  EXPECT_GT(u.hop_exceptions.size(), 20u);  // arm voxels 2 steps apart and 6 or more hops
}

}  // namespace
}  // namespace evovox::test
