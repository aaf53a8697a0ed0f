// make_state: the initial conditions of a compiled scene.
#include "state.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evovox::physics {

State make_state(const Model& m) {
  State st;
  const int n = m.n_voxels, nl = m.n_links();
  st.position = Vec3Columns(m.initial_position);
  st.lin_mom.assign(n, Vec3{});
  for (int i = 0; i < n; ++i) st.lin_mom[i] = m.mass[i] * m.initial_velocity[i];
  st.ang_mom.assign(n, Vec3{});
  st.orientation.assign(n, Quat{});
  st.phase_cos.resize(n);
  st.phase_sin.resize(n);
  for (int i = 0; i < n; ++i) set_phase(st, i, m.phase[i]);  // the scene's phases (VXA PhaseOffset)
  st.temperature.assign(n, m.settings.temp_offset);
  st.rest_size.assign(n, m.s);
  for (int i = 0; i < n; ++i) st.rest_size[i] = m.s * (1.0 + m.cte[i] * m.settings.temp_offset);
  st.force.assign(n, Vec3{});
  st.moment.assign(n, Vec3{});
  // Every voxel at rest starts stuck (docs/model.md §2.4); one given a horizontal velocity, slipping.
  st.stuck.assign(n, 1);
  for (int i = 0; i < n; ++i)
    if (m.initial_velocity[i].x != 0 || m.initial_velocity[i].y != 0) st.stuck[i] = 0;

  st.history.resize(nl);
  std::fill_n(st.history[kSmallAngle], nl, Real(1));  // links start in small-angle mode
  st.link_end_force.assign(2 * nl + 1, LinkEndForce{});
  st.link_gathered.resize();
  st.link_local.resize();
  st.link_block_force.resize();
  st.large_link.assign(kLinkBlock, 0);
  st.large_gathered.resize();
  st.large_in.resize();
  st.link_large.resize();
  st.large_force.resize();
  st.link_pose.assign(n, VoxelPose{});
  st.link_orientation.assign(n, Quat{});
  st.link_strain.assign(nl, Real(0));
  st.voxel_work.resize((n + 3) / 4 * 4);

  if (m.settings.collisions) {
    // Bound on candidate pairs: voxels cannot pack more densely than a few per cutoff sphere;
    // exceeding it is reported as divergence rather than allocating inside step().
    const size_t capacity = 64 * m.surface_voxels.size() + 64;
    st.pair_a.resize(capacity);
    st.pair_b.resize(capacity);
    st.pair_k.resize(capacity);
    st.pair_c.resize(capacity);
    const double nan = std::numeric_limits<double>::quiet_NaN();  // never "moved": see needs_rebuild
    st.position_at_rebuild.assign(n, Vec3{nan, nan, nan});
    const int ns = static_cast<int>(m.surface_voxels.size());
    st.grid.resize(ns);
    st.grid_cell.resize(ns);
    st.grid_voxel.resize(ns);
    st.grid_hits.resize(ns);
    st.grid_position.assign(ns, Vec3{});
  }
  return st;
}

bool link_small_angle(const State& st, int l) { return st.history[kSmallAngle][l] != 0.0; }

namespace {
Vec3 face_value(const Model& m, const State& st, int v, int face, LinkEndForce::Field x) {
  const Real* r = st.link_end_force.data()->v + m.face_at[6 * v + face];  // the zero record for no link
  return cast<double>(Vec3T<Real>{r[x], r[x + 1], r[x + 2]});
}
}  // namespace

Vec3 face_force(const Model& m, const State& st, int v, int face) {
  return face_value(m, st, v, face, LinkEndForce::kFx);
}
Vec3 face_moment(const Model& m, const State& st, int v, int face) {
  return face_value(m, st, v, face, LinkEndForce::kMx);
}

int largest_strain_link(const State& st) {
  double worst = 0;
  int worst_link = -1;
  for (int l = 0; l < static_cast<int>(st.link_strain.size()); ++l) {
    const double e = st.link_strain[l];
    if (std::isnan(e) || e > worst) worst = e, worst_link = l;
  }
  return worst_link;
}

double largest_link_strain(const State& st) {
  const int l = largest_strain_link(st);
  return l < 0 ? 0.0 : static_cast<double>(st.link_strain[l]);
}

void set_phase(State& st, int i, double phase) {
  st.phase_cos[i] = std::cos(phase);
  st.phase_sin[i] = std::sin(phase);
}

void set_phase_from_cos(State& st, int i, double cos_phase) {
  st.phase_cos[i] = cos_phase;
  st.phase_sin[i] = std::sqrt(std::max(0.0, 1.0 - cos_phase * cos_phase));
}

}  // namespace evovox::physics
