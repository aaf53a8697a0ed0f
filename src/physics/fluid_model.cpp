#include "fluid_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evovox::physics {

namespace {

// The viscous drag of docs/fluid.md ("Viscous drag"): a lone voxel feels the Stokes drag of the
// sphere of its volume, -6 pi mu R v and -8 pi mu R^3 omega with R = s (3 / (4 pi))^(1/3), and each
// of its exposed faces carries a sixth of it. It is linear in v and omega, like the global damper,
// so it is added to that damper's per-voxel coefficients and costs nothing in the step.
void add_viscous_drag(Model& m) {
  const double mu = m.settings.fluid.viscosity;
  if (!m.settings.fluid.enabled || !(mu > 0)) return;
  const double s = m.s, radius = s * std::cbrt(3.0 / (4.0 * std::numbers::pi));
  const double per_face_lin = 6.0 * std::numbers::pi * mu * radius / 6.0;
  const double per_face_ang = 8.0 * std::numbers::pi * mu * radius * radius * radius / 6.0;
  for (const int i : m.exposed_face_voxel) {
    m.global_damp_lin[static_cast<std::size_t>(i)] += per_face_lin;
    m.global_damp_ang[static_cast<std::size_t>(i)] += per_face_ang;
  }
}

}  // namespace

void compile_fluid(Model& m) {
  add_viscous_drag(m);
  const std::size_t n = static_cast<std::size_t>(m.n_voxels);
  for (int a = 0; a < 3; ++a) {
    m.fluid_faces_pos[a].assign(n, 0.0);
    m.fluid_faces_neg[a].assign(n, 0.0);
  }
  m.fluid_drag_cap.resize(n);
  for (std::size_t i = 0; i < n; ++i)  // drag and global damping together at most stop a face in one step
    m.fluid_drag_cap[i] = std::max(m.mass[i] / m.dt - m.global_damp_lin[i], 0.0);
  for (std::size_t f = 0; f < m.exposed_face_voxel.size(); ++f) {
    const std::size_t i = static_cast<std::size_t>(m.exposed_face_voxel[f]);
    const int dir = m.exposed_face_dir[f];  // Face order: PosX NegX PosY NegY PosZ NegZ
    (dir % 2 == 0 ? m.fluid_faces_pos : m.fluid_faces_neg)[dir / 2][i] += 1.0;
  }
}

}  // namespace evovox::physics
