// Semi-implicit Euler for every voxel, the friction fix-up, fixed DOFs, and divergence checks.
#include <cmath>

#include "stages.h"

namespace evovox::physics {

void stage_integrate(const Model& m, State& st) {
  const double dt = m.dt, max_speed2 = m.settings.max_speed * m.settings.max_speed;
  for (int i = 0; i < m.n_voxels; ++i) {
    if (m.fixed[i]) {
      st.position[i] = m.initial_position[i];
      st.orientation[i] = Quat{};
      st.lin_mom[i] = {};
      st.ang_mom[i] = {};
      continue;
    }
    Vec3 p = st.lin_mom[i] + dt * st.force[i];
    Vec3 move = (dt * m.inv_mass[i]) * p;
    if (st.in_contact[i]) {
      // Friction that would reverse the horizontal motion this step sticks the voxel instead.
      const double work = st.friction[i].x * move.x + st.friction[i].y * move.y;
      const double ke = 0.5 * m.inv_mass[i] * (p.x * p.x + p.y * p.y);
      if (ke + work <= 0) st.stuck[i] = 1;
      if (st.stuck[i]) {
        p.x = p.y = 0;
        move.x = move.y = 0;
      }
    }
    st.lin_mom[i] = p;
    st.position[i] += move;

    const Vec3 L = st.ang_mom[i] + dt * st.moment[i];
    st.ang_mom[i] = L;
    st.orientation[i] = normalized(from_rotation_vector((dt * m.inv_inertia[i]) * L) * st.orientation[i]);

    const double v2 = dot(p, p) * m.inv_mass[i] * m.inv_mass[i];
    if (!(v2 <= max_speed2)) {  // also catches NaN
      if (std::isfinite(v2))
        report_divergence(st, "voxel %d speed %g m/s exceeds the limit %g m/s", i, std::sqrt(v2),
                          m.settings.max_speed);
      else
        report_divergence(st, "voxel %d has a non-finite velocity", i);
    } else if (!std::isfinite(st.position[i].x + st.position[i].y + st.position[i].z +
                              L.x + L.y + L.z)) {
      report_divergence(st, "voxel %d has a non-finite position or angular momentum", i);
    }
  }
}

}  // namespace evovox::physics
