// Floor contact (MODEL.md 2.4): penalty normal force with a dashpot, and Coulomb friction with
// a stick/slip state per voxel. The stick test needs every other force, so this runs last.
#include <cmath>

#include "stages.h"

namespace evovox::physics {

void stage_floor(const Model& m, State& st) {
  if (!m.settings.floor) return;
  for (int i = 0; i < m.n_voxels; ++i) {
    const double pen = 0.5 * (st.rest_size[i] - m.s) - st.position[i].z;
    st.friction[i] = {};
    if (!(pen >= 0)) {
      st.in_contact[i] = 0;
      st.stuck[i] = 0;  // out of contact: slipping
      continue;
    }
    st.in_contact[i] = 1;
    Vec3& f = st.force[i];
    const double normal = m.floor_stiffness[i] * pen;  // the spring part carries friction
    f.z += normal - m.contact_damping[i] * m.inv_mass[i] * st.lin_mom[i].z;
    if (st.stuck[i]) {
      if (std::sqrt(f.x * f.x + f.y * f.y) > m.mu_static[i] * normal) st.stuck[i] = 0;  // breaks loose
      continue;
    }
    const double px = st.lin_mom[i].x, py = st.lin_mom[i].y, ph = std::sqrt(px * px + py * py);
    if (ph > 0) {
      const double k = -m.mu_kinetic[i] * normal / ph;
      st.friction[i] = {k * px, k * py, 0.0};
      f.x += st.friction[i].x;
      f.y += st.friction[i].y;
    }
  }
}

}  // namespace evovox::physics
