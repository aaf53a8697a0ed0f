// Per voxel: the sum of its link slots (body frame, rotated once to world), external loads,
// gravity and global damping. Later stages add fluid, contact and floor forces.
#include "stages.h"

namespace evovox::physics {

void stage_voxel_forces(const Model& m, State& st) {
  const double g = m.settings.gravity ? m.settings.gravity_acc : 0.0;
  for (int i = 0; i < m.n_voxels; ++i) {
    Vec3 f{}, mo{};
    const int32_t* slot = &m.voxel_link[6 * i];
    for (int face = 0; face < 6; face += 2) {  // + faces: this voxel is the link's neg end
      const int l = slot[face];
      if (l != kNoLink) { f += st.f_neg[l]; mo += st.m_neg[l]; }
      const int k = slot[face + 1];
      if (k != kNoLink) { f += st.f_pos[k]; mo += st.m_pos[k]; }
    }
    const Quat q = st.orientation[i];
    f = rotate(q, f) + m.ext_force[i];
    mo = rotate(q, mo) + m.ext_moment[i];
    f.z += m.mass[i] * g;
    f -= (m.global_damp_lin[i] * m.inv_mass[i]) * st.lin_mom[i];
    mo -= (m.global_damp_ang[i] * m.inv_inertia[i]) * st.ang_mom[i];
    st.force[i] = f;
    st.moment[i] = mo;
  }
}

}  // namespace evovox::physics
