// make_state: the initial conditions of a compiled scene.
#include "state.h"

#include <cmath>

#include "stages.h"

namespace evovox::physics {

State make_state(const Model& m) {
  State st;
  const int n = m.n_voxels, nl = m.n_links();
  st.position = m.initial_position;
  st.lin_mom.resize(n);
  for (int i = 0; i < n; ++i) st.lin_mom[i] = m.mass[i] * m.initial_velocity[i];
  st.ang_mom.assign(n, Vec3{});
  st.orientation.assign(n, Quat{});
  st.phase_cos.assign(n, 1.0);
  st.phase_sin.assign(n, 0.0);
  st.temperature.assign(n, m.settings.temp_offset);
  st.rest_size.assign(n, m.s);
  for (int i = 0; i < n; ++i) st.rest_size[i] = m.s * (1.0 + m.cte[i] * m.settings.temp_offset);
  st.force.assign(n, Vec3{});
  st.moment.assign(n, Vec3{});
  // Every voxel at rest starts stuck (MODEL.md 2.4); one given a horizontal velocity, slipping.
  st.stuck.assign(n, 1);
  for (int i = 0; i < n; ++i)
    if (m.initial_velocity[i].x != 0 || m.initial_velocity[i].y != 0) st.stuck[i] = 0;
  st.in_contact.assign(n, 0);
  st.friction.assign(n, Vec3{});

  st.small_angle.assign(nl, 1);
  st.damping_valid.assign(nl, 0);  // no previous step to difference against yet
  st.prev_u.assign(nl, Vec3{});
  st.prev_theta1.assign(nl, Vec3{});
  st.prev_theta2.assign(nl, Vec3{});
  st.slot_force.assign(6 * n, Vec3{});
  st.slot_moment.assign(6 * n, Vec3{});
  st.link_work.assign(kLinkWorkSize, 0.0);

  if (m.settings.collisions) {
    // Bound on candidate pairs: voxels cannot pack more densely than a few per cutoff sphere;
    // exceeding it is reported as divergence rather than allocating inside step().
    const size_t capacity = 64 * m.surface_voxels.size() + 64;
    st.pair_a.resize(capacity);
    st.pair_b.resize(capacity);
    st.pair_k.resize(capacity);
    st.pair_c.resize(capacity);
    st.position_at_rebuild.assign(n, Vec3{});
    st.grid.resize(m.surface_voxels.size());
  }
  return st;
}

void set_phase(State& st, int i, double phase) {
  st.phase_cos[i] = std::cos(phase);
  st.phase_sin[i] = std::sin(phase);
}

}  // namespace evovox::physics
