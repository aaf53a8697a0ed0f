// Per voxel: the sum of its link slots (body frame, rotated once to world), external loads,
// gravity and global damping. Later stages add fluid, contact and floor forces.
#include "stages.h"

namespace evovox::physics {

void stage_voxel_forces(const Model& m, State& st) {
  const double g = m.settings.gravity ? m.settings.gravity_acc : 0.0;
  const LinkColumns& lf = st.link_force;
  for (int i = 0; i < m.n_voxels; ++i) {
    Vec3 f{}, mo{};
    const int32_t* row = &m.face_row[6 * i];
    for (int face = 0; face < 6; ++face) {  // + faces: this voxel is the neg end (F1, M1)
      const int c = face % 2 == 0 ? kF1x : kF2x, l = row[face];
      f += Vec3{lf[c][l], lf[c + 1][l], lf[c + 2][l]};
      mo += Vec3{lf[c + 3][l], lf[c + 4][l], lf[c + 5][l]};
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
