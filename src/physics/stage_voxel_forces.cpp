// Per voxel: the sum of its link slots (body frame, rotated once to world), external loads,
// gravity and global damping. Later stages add fluid, contact and floor forces.
#include "stages.h"

namespace evovox::physics {

void stage_voxel_forces(const Model& m, State& st) {
  const double g = m.settings.gravity ? m.settings.gravity_acc : 0.0;
  for (int i = 0; i < m.n_voxels; ++i) {
    Vec3 f{}, mo{};
    for (int face = 0; face < 6; ++face) {
      f += st.slot_force[6 * i + face];
      mo += st.slot_moment[6 * i + face];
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
