// Compiling a scene into a Model, the link kinematics, divergence and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include "base/error.h"
#include "helpers.h"
#include "physics/beam.h"
#include "physics/link_frame.h"
#include "physics/measure.h"

namespace evovox::test {
namespace {

TEST(Model, LinksAreGroupedByAxis) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(2, 3, 4, material(1e6, 1000), reference_settings()));
  EXPECT_EQ(m.n_voxels, 24);
  EXPECT_EQ(m.axis_begin[1] - m.axis_begin[0], 1 * 3 * 4);  // x-links
  EXPECT_EQ(m.axis_begin[2] - m.axis_begin[1], 2 * 2 * 4);  // y-links
  EXPECT_EQ(m.axis_begin[3] - m.axis_begin[2], 2 * 3 * 3);  // z-links
  for (int a = 0; a < 3; ++a)
    for (int l = m.axis_begin[a]; l < m.axis_begin[a + 1]; ++l) {
      auto c = m.cell[m.link_neg[l]];
      ++c[a];
      EXPECT_EQ(c, m.cell[m.link_pos[l]]);
    }
}

TEST(Model, SurfacesBodiesAndModulus) {
  physics::SceneDef scene = physics::block_scene(3, 3, 3, material(1e7, 1000), reference_settings());
  scene.materials.push_back(material(1e6, 1000));
  scene.voxels[1].material = 1;
  physics::VoxelDef lone;
  lone.cell = {0, 0, 5};
  scene.voxels.push_back(lone);
  scene.lattice = {3, 3, 6};
  const physics::Model m = physics::compile_model(scene);
  EXPECT_EQ(m.n_bodies, 2);
  EXPECT_EQ(m.body_label, (std::vector<int>{0, 45}));
  EXPECT_EQ(m.surface_voxels.size(), 27u);  // 26 of the cube + the lone voxel
  EXPECT_FALSE(m.is_surface[13]);           // the cube's centre
  EXPECT_EQ(m.exposed_face_voxel.size(), 6u * 9 + 6);
  // Springs in series: 2 E1 E2 / (E1 + E2) between voxel 0 (1e7) and voxel 1 (1e6).
  const int l = m.voxel_link[6 * 0 + physics::PosX];
  EXPECT_NEAR(physics::link_modulus_of(m, l), 2e13 / 1.1e7, 1e-3);
  // The link stage's copy is that number rounded to its precision (physics/real.h).
  EXPECT_EQ(m.link_modulus[l], static_cast<physics::Real>(2e13 / 1.1e7));
}

TEST(Model, GroupsKeepTouchingBodiesApart) {
  physics::SceneDef scene = physics::block_scene(2, 1, 1, material(1e6, 1000), reference_settings());
  scene.voxels[1].group = 1;
  const physics::Model m = physics::compile_model(scene);
  EXPECT_EQ(m.n_links(), 0);
  EXPECT_EQ(m.n_bodies, 2);
}

TEST(Model, RejectsBadScenes) {
  physics::SceneDef scene = physics::block_scene(2, 1, 1, material(1e6, 1000), reference_settings());
  auto message = [](const physics::SceneDef& s) {
    try {
      physics::compile_model(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  physics::SceneDef bad = scene;
  bad.materials[0].poisson_ratio = 0.3;
  EXPECT_NE(message(bad).find("Poisson ratio must be 0"), std::string::npos);
  bad = scene;
  bad.voxels[1].material = 4;
  EXPECT_NE(message(bad).find("beyond the palette"), std::string::npos);
  bad = scene;
  bad.voxels[1].cell = {0, 0, 0};
  EXPECT_NE(message(bad).find("share the cell"), std::string::npos);
  bad = scene;
  bad.voxels[1].cell = {5, 0, 0};
  EXPECT_NE(message(bad).find("outside the lattice"), std::string::npos);
  bad = scene;
  bad.materials[0].density = 0;
  EXPECT_NE(message(bad).find("density"), std::string::npos);
  bad = scene;
  bad.voxels.clear();
  EXPECT_NE(message(bad).find("no voxels"), std::string::npos);
}

TEST(Model, TimeStepFollowsTheStiffestLink) {
  // blob110's materials: the stiff-stiff link (E 1e7, m 2e-3 kg) sets dt = 2.251e-5 s.
  physics::SceneDef scene = physics::block_scene(2, 1, 1, material(1e7, 2000), reference_settings());
  scene.materials.push_back(material(1e6, 900));
  scene.voxels.push_back({});
  scene.voxels.back().cell = {2, 0, 0};
  scene.voxels.back().material = 1;
  scene.lattice = {3, 1, 1};
  EXPECT_NEAR(physics::compile_model(scene).dt, 2.2508e-5, 1e-9);
  scene.settings.dt_frac = 0.5;
  EXPECT_NEAR(physics::compile_model(scene).dt, 0.5 * 2.2508e-5, 1e-9);
}

// The axis of link l (links are grouped by axis: Model::axis_begin).

// Positions and orientations of a rigidly rotated lattice.
void rotate_rigidly(const physics::Model& m, physics::State& st, physics::Quat q) {
  for (int i = 0; i < m.n_voxels; ++i) {
    st.position[i] = physics::rotate(q, m.initial_position[i]);
    st.orientation[i] = q;
  }
}

TEST(Links, RigidRotationGivesNoForceInEitherMode) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(2, 2, 2, material(1e6, 1000), reference_settings()));
  const physics::Quat q = physics::from_rotation_vector({0.7, -1.1, 0.4});
  for (physics::Flag mode : {1, 0}) {
    for (int l = 0; l < m.n_links(); ++l) {
      physics::State st = physics::make_state(m);
      rotate_rigidly(m, st, q);
      const int axis = link_axis(m, l);
      physics::Flag current = mode;
      const physics::Vec3 offset = physics::Vec3(st.position[m.link_pos[l]]) - st.position[m.link_neg[l]];
      const physics::LinkFrame<double> f = physics::link_frame<double>(axis, offset, q, q, 0.01, current);
      EXPECT_LT(length(f.u), 1e-15);
      EXPECT_LT(length(f.theta1) + length(f.theta2), 1e-12);
    }
  }
}

TEST(Links, BendingAndTwistSigns) {
  // A pos voxel displaced +y relative to an x-link pulls the neg voxel toward +y, and a twist
  // of the pos voxel about the axis twists the neg voxel the same way.
  physics::Settings s = reference_settings();
  const physics::Model m = physics::compile_model(physics::block_scene(2, 1, 1, material(1e6, 1000), s));
  physics::State st = physics::make_state(m);
  st.position[1].y += 1e-4;
  st.orientation[1] = physics::from_rotation_vector({0.01, 0, 0});
  physics::step(m, st);
  EXPECT_GT(physics::face_force(m, st, 0, physics::PosX).y, 0);
  EXPECT_LT(physics::face_force(m, st, 1, physics::NegX).y, 0);
  EXPECT_GT(physics::face_moment(m, st, 0, physics::PosX).x, 0);
  EXPECT_LT(physics::face_moment(m, st, 1, physics::NegX).x, 0);
}

TEST(Links, LargeStretchSwitchesModeWithHysteresis) {
  physics::Settings s = reference_settings();
  const physics::Model m = physics::compile_model(physics::block_scene(2, 1, 1, material(1e6, 1000), s));
  physics::State st = physics::make_state(m);
  physics::Flag mode = 1;
  auto frame_at = [&](double length_factor) {
    return physics::link_frame<double>(0, {0.01 * length_factor, 0, 0}, {}, {}, 0.01, mode);
  };
  frame_at(1.55);  // extension 0.55: between the enter (0.5) and leave (0.6) thresholds
  EXPECT_EQ(mode, 1);
  frame_at(1.65);
  EXPECT_EQ(mode, 0);
  frame_at(1.55);
  EXPECT_EQ(mode, 0);
  frame_at(1.45);
  EXPECT_EQ(mode, 1);
  // A sideways offset beyond the turn threshold uses the large-angle frame: u along the link.
  frame_at(1.0);
  const physics::LinkFrame<double> f = physics::link_frame<double>(0, {0.01, 0.001, 0}, {}, {}, 0.01, mode);
  EXPECT_EQ(mode, 0);
  EXPECT_NEAR(f.u.x, std::hypot(0.01, 0.001) - 0.01, 1e-15);
  EXPECT_NEAR(f.theta1.z, -std::atan2(0.001, 0.01), 1e-12);  // q_a turns d back onto +x
  (void)st;
}

// Links on each path of the link stage after one step (links_against_the_double_frame): the
// vectorised small-angle passes (stays small), the vectorised large-angle pass (stays large,
// turned less than the rotation series covers, ~0.2 rad), and the scalar path (switches mode, or
// stays large turned beyond that: past 0.25 rad; those in between are not counted).
struct LinkPaths {
  int stays_small = 0, stays_large = 0, switches = 0, beyond = 0;
};

// m's initial state with each voxel displaced by up to `shift` of the pitch and turned by up to
// `turn` rad about each axis, and each link's previous mode random (small-angle with probability
// `small_share`), returned in was_small.
physics::State perturbed_state(const physics::Model& m, double shift, double turn,
                               std::vector<physics::Flag>& was_small, double small_share = 0.8) {
  physics::State st = physics::make_state(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset_of(-shift * m.s, shift * m.s), turn_of(-turn, turn), coin(0, 1);
  for (int i = 0; i < m.n_voxels; ++i) {
    st.position[i] = physics::Vec3(st.position[i]) + physics::Vec3{offset_of(rng), offset_of(rng), offset_of(rng)};
    st.orientation[i] = physics::from_rotation_vector({turn_of(rng), turn_of(rng), turn_of(rng)});
  }
  was_small.assign(m.n_links(), 0);
  for (int l = 0; l < m.n_links(); ++l) {
    was_small[l] = coin(rng) < small_share;
    st.history[physics::kSmallAngle][l] = static_cast<physics::Real>(was_small[l]);
  }
  return st;
}

// Link l's frame in state st by link_frame in double (mode: the previous mode, then the new one),
// its |axial strain|, and its undamped beam forces F1, M1, F2, M2 from beam.h, in the end voxels'
// frames.
struct ReferenceLink {
  physics::LinkFrame<double> frame;
  double strain;
  physics::Vec3 force[4];
};
// The strain and loads of a link in frame f (its permuted axes), undone into the voxels' axes by
// from_axis.
template <class FromAxis>
ReferenceLink loads_of_frame(const physics::Model& m, int l, const physics::LinkFrame<double>& f, double rest,
                             FromAxis from_axis) {
  ReferenceLink r{f, std::abs(f.u.x / rest), {}};
  const physics::BeamForces b = physics::beam_forces(
      physics::BeamConstants(m.s), m.link_modulus[l], m.link_modulus_sqrt[l], static_cast<physics::Real>(1 / rest),
      physics::cast<physics::Real>(f.u), physics::cast<physics::Real>(f.theta1), physics::cast<physics::Real>(f.theta2),
      {}, {}, {}, 0, 0);
  const physics::QuatR to_neg = physics::cast<physics::Real>(f.to_neg_frame),
                       to_pos = physics::cast<physics::Real>(f.to_pos_frame);
  const physics::Vec3R in_voxel[4] = {physics::rotate_inv(to_neg, b.f1), physics::rotate_inv(to_neg, b.m1),
                                      physics::rotate_inv(to_pos, b.f2), physics::rotate_inv(to_pos, b.m2)};
  for (int e = 0; e < 4; ++e) r.force[e] = physics::cast<double>(from_axis(in_voxel[e]));
  return r;
}
ReferenceLink reference_link(const physics::Model& m, const physics::State& st, int l, physics::Flag& mode) {
  const int axis = link_axis(m, l), n = m.link_neg[l], p = m.link_pos[l];
  const physics::Vec3 offset = physics::Vec3(st.position[p]) - physics::Vec3(st.position[n]);
  const double rest = 0.5 * (st.rest_size[n] + st.rest_size[p]);
  const physics::Quat qn = st.orientation[n], qp = st.orientation[p];
  return loads_of_frame(m, l, physics::link_frame<double>(axis, offset, qn, qp, rest, mode), rest,
                        [axis](physics::Vec3R v) { return physics::from_link_axis(axis, v); });
}

// docs/model.md's words for the y- and z-link frames, (x,y,z) -> (y,-x,z) and (z,y,-x), and their
// inverses; the engine turns them a quarter turn further about the link axis (link_frame.h).
template <class T>
physics::Vec3T<T> model_to_axis(int axis, physics::Vec3T<T> v) {
  return axis == 1 ? physics::Vec3T<T>{v.y, -v.x, v.z} : physics::Vec3T<T>{v.z, v.y, -v.x};
}
template <class T>
physics::Vec3T<T> model_from_axis(int axis, physics::Vec3T<T> v) {
  return axis == 1 ? physics::Vec3T<T>{-v.y, v.x, v.z} : physics::Vec3T<T>{-v.z, v.y, v.x};
}
physics::Quat model_to_axis(int axis, physics::Quat q) {
  const physics::Vec3 v = model_to_axis(axis, physics::Vec3{q.x, q.y, q.z});
  return {q.w, v.x, v.y, v.z};
}
// reference_link for a y- or z-link in docs/model.md's frame: the world data turned by its map,
// then the x-link's formulas.
ReferenceLink model_frame_link(const physics::Model& m, const physics::State& st, int l, physics::Flag& mode) {
  const int axis = link_axis(m, l), n = m.link_neg[l], p = m.link_pos[l];
  const physics::Vec3 offset = physics::Vec3(st.position[p]) - physics::Vec3(st.position[n]);
  const double rest = 0.5 * (st.rest_size[n] + st.rest_size[p]);
  const physics::LinkFrame<double> f =
      physics::link_frame<double>(0, model_to_axis(axis, offset), model_to_axis(axis, physics::Quat(st.orientation[n])),
                                  model_to_axis(axis, physics::Quat(st.orientation[p])), rest, mode);
  return loads_of_frame(m, l, f, rest, [axis](physics::Vec3R v) { return model_from_axis(axis, v); });
}

// Every path of the link stage (LinkPaths) against reference_link, link by link, on a perturbed
// 3x3x3 block. One step from there with the bond dashpots off, so the forces depend on this
// step's frame alone. Tolerances, about 10x the largest differences measured: in float 1e-5 of
// each force's (moment's) largest component (measured 1.0e-6 on the small-angle path, whose u and
// q_rel are rounded to float and whose lateral forces are differences of larger terms,
// b1 u_y - b2 theta_z; 7.1e-8 on the large-angle ones) and 1e-6 of the strain (8.8e-8); in double
// 1e-10 (the rotation series' bound, ~1e-11 of the angle; measured 0) and 1e-14 (1.9e-16).
LinkPaths links_against_the_double_frame(double shift, double turn, double small_share, int side = 3) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(side, side, side, material(1e6, 1000), reference_settings()));
  std::vector<physics::Flag> was_small;
  const physics::State before = perturbed_state(m, shift, turn, was_small, small_share);
  physics::State st = before;
  physics::step(m, st);
  const bool in_float = std::is_same_v<physics::Real, float>;
  const double tol = in_float ? 1e-5 : 1e-10, strain_tol = in_float ? 1e-6 : 1e-14;
  using Field = physics::LinkEndForce::Field;
  const Field field[4] = {Field::kFx, Field::kMx, Field::kFx, Field::kMx};  // F1, M1, F2, M2
  LinkPaths paths;
  for (int l = 0; l < m.n_links(); ++l) {
    physics::Flag mode = was_small[l];
    const ReferenceLink want = reference_link(m, before, l, mode);
    for (int e = 0; e < 4; ++e) {
      const physics::Vec3 w = want.force[e];
      const double scale = std::max({std::abs(w.x), std::abs(w.y), std::abs(w.z)});
      const physics::Real* record = st.link_end_force[e < 2 ? physics::neg_end(l) : physics::pos_end(l)].v;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(record[field[e] + c], (&w.x)[c], tol * scale)
            << "link " << l << " end/kind " << e << " component " << c << " mode " << mode;
    }
    EXPECT_EQ(physics::link_small_angle(st, l), mode != 0) << "link " << l;
    EXPECT_NEAR(st.link_strain[l], want.strain, strain_tol * want.strain) << "link " << l;
    const double turn = std::max(length(want.frame.theta1), length(want.frame.theta2));
    if (was_small[l] && mode) ++paths.stays_small;
    else if ((was_small[l] != 0) != (mode != 0)) ++paths.switches;
    else if (turn > 0.25) ++paths.beyond;
    else if (turn < 0.19) ++paths.stays_large;
  }
  return paths;
}

// Each scene covers the paths it is for: small displacements and turns keep most links
// small-angle; larger ones, with most links large-angle before, keep many so within the rotation
// series (the large-angle pass); the largest switch most links' modes and turn a few beyond it.
TEST(Links, SmallAnglePathMatchesTheDoubleFrame) {
  EXPECT_GE(links_against_the_double_frame(0.01, 0.02, 0.8).stays_small, 30);
}
TEST(Links, LargeAnglePassMatchesTheDoubleFrame) {
  const LinkPaths paths = links_against_the_double_frame(0.08, 0.08, 0.3);
  EXPECT_GE(paths.stays_large, 20);
}
// The large-angle pass holds up to kLinkBlock links in its batch and computes them when the
// next block might not fit: a 9x9x9 block (648 links per axis, five blocks each) with most links
// large-angle before fills it several times within a step.
TEST(Links, LargeAnglePassMatchesTheDoubleFrameWhenItsBatchFills) {
  const LinkPaths paths = links_against_the_double_frame(0.08, 0.08, 0.3, 9);
  EXPECT_GT(paths.stays_large, 3 * physics::kLinkBlock);
}
TEST(Links, ScalarPathMatchesTheDoubleFrame) {
  const LinkPaths paths = links_against_the_double_frame(0.15, 0.2, 0.8);
  EXPECT_GE(paths.switches, 20);
  EXPECT_GE(paths.beyond, 1);
}

// The engine's cyclic link axes and docs/model.md's (y,-x,z), (z,y,-x) differ by a quarter turn
// about the link axis, under which the square beam's loads and its mode test do not change: the
// same modes, strains and loads in the voxels' frames, on perturbed 3x3x3 blocks (small and large
// perturbations: links in both modes). The loads' tolerances are links_against_the_double_frame's
// (the frames differ in rounding only). The strain comes from the double frame in both builds: the
// two frames sum |d| in other orders, an ulp or two of the rest length apart, ~2e-16 of strain
// (measured 1.7e-16); 1e-14 allows for 50. Returns how many links were compared in large- and
// small-angle mode.
std::array<int, 2> cyclic_against_model_axes(double shift, double turn) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(3, 3, 3, material(1e6, 1000), reference_settings()));
  std::vector<physics::Flag> was_small;
  const physics::State st = perturbed_state(m, shift, turn, was_small);
  const bool in_float = std::is_same_v<physics::Real, float>;
  const double tol = in_float ? 1e-5 : 1e-10;
  std::array<int, 2> modes = {0, 0};
  for (int l = m.axis_begin[1]; l < m.n_links(); ++l) {
    physics::Flag engine_mode = was_small[l], model_mode = was_small[l];
    const ReferenceLink engine = reference_link(m, st, l, engine_mode), model = model_frame_link(m, st, l, model_mode);
    EXPECT_EQ(engine_mode, model_mode) << "link " << l;
    ++modes[engine_mode != 0];
    EXPECT_NEAR(engine.strain, model.strain, 1e-14) << "link " << l;
    for (int e = 0; e < 4; ++e) {
      const physics::Vec3 w = model.force[e], got = engine.force[e];
      const double scale = std::max({std::abs(w.x), std::abs(w.y), std::abs(w.z)});
      for (int c = 0; c < 3; ++c) EXPECT_NEAR((&got.x)[c], (&w.x)[c], tol * scale) << "link " << l << " load " << e;
    }
  }
  return modes;
}
TEST(Links, CyclicAxesGiveTheModelsLoads) {
  EXPECT_GE(cyclic_against_model_axes(0.01, 0.02)[1], 20);  // small-angle links
  EXPECT_GE(cyclic_against_model_axes(0.15, 0.2)[0], 20);   // large-angle links
}

// stage_voxels sums each voxel's six face records four voxels at a time (the last group of the
// 27 padded); its sums must be the six faces' forces and moments (face_force, face_moment) added
// in face order in double, exactly: both add the same six numbers in the same order. The
// records' pad fields, and the zero record that faces without a link read, must stay 0.
TEST(Voxels, FaceSumsAreTheSixFacesRecords) {
  const physics::Model m =
      physics::compile_model(physics::block_scene(3, 3, 3, material(1e6, 1000), reference_settings()));
  std::vector<physics::Flag> was_small;
  physics::State st = perturbed_state(m, 0.15, 0.2, was_small);  // both link paths
  physics::step(m, st);
  for (int i = 0; i < m.n_voxels; ++i) {
    physics::Vec3 f{}, mo{};
    for (int face = 0; face < 6; ++face)
      f += physics::face_force(m, st, i, face), mo += physics::face_moment(m, st, i, face);
    const physics::Vec3 sum_f{st.voxel_work[physics::kSumFx][i], st.voxel_work[physics::kSumFy][i],
                              st.voxel_work[physics::kSumFz][i]};
    const physics::Vec3 sum_m{st.voxel_work[physics::kSumMx][i], st.voxel_work[physics::kSumMy][i],
                              st.voxel_work[physics::kSumMz][i]};
    EXPECT_EQ(sum_f.x, f.x) << "voxel " << i;
    EXPECT_EQ(sum_f.y, f.y) << "voxel " << i;
    EXPECT_EQ(sum_f.z, f.z) << "voxel " << i;
    EXPECT_EQ(sum_m.x, mo.x) << "voxel " << i;
    EXPECT_EQ(sum_m.y, mo.y) << "voxel " << i;
    EXPECT_EQ(sum_m.z, mo.z) << "voxel " << i;
    EXPECT_NE(length(f) + length(mo), 0.0) << "voxel " << i << ": a perturbed voxel feels its links";
  }
  const physics::LinkEndForce& none = st.link_end_force.back();
  EXPECT_TRUE(std::all_of(std::begin(none.v), std::end(none.v), [](physics::Real x) { return x == 0; }));
}

TEST(Divergence, IsReportedWithStepAndReason) {
  physics::Settings s = reference_settings();
  s.max_strain = 0.1;  // 50 N stretches the link by ~0.5; without it the speed limit reports first
  physics::SceneDef scene = physics::block_scene(2, 1, 1, material(1e6, 1000), s);
  scene.voxels[1].ext_force = {50.0, 0, 0};
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  EXPECT_FALSE(physics::run_until(m, st, 1.0));
  EXPECT_TRUE(st.divergence.diverged());
  EXPECT_EQ(st.divergence.cause, physics::DivergenceCause::Strain) << physics::to_string(st.divergence);
  EXPECT_EQ(st.divergence.index, 0);  // the only link
  EXPECT_GT(st.divergence.value, st.divergence.limit);
  EXPECT_EQ(st.divergence.limit, s.max_strain);
  EXPECT_GT(st.divergence.step, 0);
  EXPECT_LT(st.t, 1.0);
  const long stopped = st.step;
  EXPECT_FALSE(physics::step(m, st));  // a diverged state is not stepped again
  EXPECT_EQ(st.step, stopped);
}

TEST(Divergence, SpeedLimit) {
  physics::Settings s = reference_settings();
  s.max_speed = 1.0;
  physics::SceneDef scene = physics::block_scene(1, 1, 1, material(1e6, 1000), s);
  scene.voxels[0].velocity = {2.0, 0, 0};
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  EXPECT_FALSE(physics::step(m, st));
  EXPECT_EQ(st.divergence.cause, physics::DivergenceCause::Speed) << physics::to_string(st.divergence);
  EXPECT_EQ(st.divergence.index, 0);
  EXPECT_GT(st.divergence.value, 1.0);
  EXPECT_EQ(st.divergence.limit, 1.0);
}

// The reasons as result files (fitness "reason", checkpoints, simulate) have always written them,
// byte for byte: these were the printf formats of each check.
TEST(Divergence, ReasonTextsAreTheResultFilesOnes) {
  using physics::DivergenceCause;
  const auto reason = [](DivergenceCause cause, int index, double value, double limit) {
    physics::Divergence d;
    d.cause = cause, d.index = index, d.value = value, d.limit = limit;
    return physics::to_string(d);
  };
  EXPECT_EQ(reason(DivergenceCause::None, -1, 0, 0), "");
  EXPECT_EQ(reason(DivergenceCause::NonFiniteVoxel, 17, 0, 0), "voxel 17 has a non-finite position or momentum");
  EXPECT_EQ(reason(DivergenceCause::Speed, 3, 130.25, 100), "voxel 3 speed 130.25 m/s exceeds the limit 100 m/s");
  EXPECT_EQ(reason(DivergenceCause::Strain, 8, 1234567.0, 100), "link strain 1.23457e+06 exceeds the limit 100");
  EXPECT_EQ(reason(DivergenceCause::Strain, 8, NAN, 0.5), "link strain nan exceeds the limit 0.5");
  EXPECT_EQ(reason(DivergenceCause::ContactCandidates, 5, 0, 640), "more than 640 voxel contact candidates");
}

// An actuated block with floor, friction and self-collisions, run twice, and a third time with
// the stages timed (step_timed, for `simulate --stages`): bit-identical states.
TEST(Determinism, SameSceneTwiceIsBitIdentical) {
  physics::Settings s = reference_settings();
  s.gravity = s.floor = s.collisions = true;
  s.bond_damping = 1.0;
  s.collision_damping = 0.8;
  s.global_damping = 0.01;
  physics::Material mat = material(1e6, 1100);
  mat.cte = 0.01;
  mat.mu_static = 0.6;
  mat.mu_kinetic = 0.5;
  physics::SceneDef scene = physics::block_scene(4, 3, 2, mat, s);
  for (size_t i = 0; i < scene.voxels.size(); ++i) {
    scene.voxels[i].amplitude = 7.0;
    scene.voxels[i].phase = 0.3 * static_cast<double>(i);
  }
  const physics::Model m = physics::compile_model(scene);
  auto run = [&](bool timed) {
    physics::State st = physics::make_state(m);
    for (int i = 0; i < m.n_voxels; ++i) physics::set_phase(st, i, scene.voxels[i].phase);
    physics::StageTimes stage_ns{};
    while (st.t < 0.3) EXPECT_TRUE(timed ? physics::step_timed(m, st, stage_ns) : physics::step(m, st));
    if (timed) {
      EXPECT_GT(stage_ns[1], 0.0) << physics::stage_name(1);
    }
    return st;
  };
  const physics::State a = run(false), b = run(false), c = run(true);
  ASSERT_EQ(a.step, b.step);
  ASSERT_EQ(a.step, c.step);
  const auto same_bits = [](const auto& x, const auto& y) {
    return x.values().size() == y.values().size() &&
           std::memcmp(x.values().data(), y.values().data(), x.values().size() * sizeof(double)) == 0;
  };
  for (const physics::State* other : {&b, &c}) {
    EXPECT_TRUE(same_bits(a.position, other->position));
    EXPECT_TRUE(same_bits(a.orientation, other->orientation));
    EXPECT_TRUE(same_bits(a.lin_mom, other->lin_mom));
  }
  // and the actuation did something
  EXPECT_GT(physics::kinetic_energy(m, a), 0.0);
}

}  // namespace
}  // namespace evovox::test
