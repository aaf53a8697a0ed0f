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
  m.fluid_voxel.clear();
  m.fluid_drag_cap.clear();
  for (int a = 0; a < 3; ++a) {
    m.fluid_faces_pos[a].clear();
    m.fluid_faces_neg[a].clear();
  }
  // exposed_face_voxel is ascending (faces of one voxel are contiguous), so one pass groups them.
  const int n_faces = static_cast<int>(m.exposed_face_voxel.size());
  for (int f = 0; f < n_faces; ++f) {
    const int i = m.exposed_face_voxel[f];
    if (m.fluid_voxel.empty() || m.fluid_voxel.back() != i) {
      m.fluid_voxel.push_back(i);
      // Drag and global damping together may at most stop a face in one step (stage_fluid.cpp).
      m.fluid_drag_cap.push_back(std::max(m.mass[i] / m.dt - m.global_damp_lin[i], 0.0));
      for (int a = 0; a < 3; ++a) {
        m.fluid_faces_pos[a].push_back(0.0);
        m.fluid_faces_neg[a].push_back(0.0);
      }
    }
    const int dir = m.exposed_face_dir[f];  // Face order: PosX NegX PosY NegY PosZ NegZ
    (dir % 2 == 0 ? m.fluid_faces_pos : m.fluid_faces_neg)[dir / 2].back() += 1.0;
  }
}

}  // namespace evovox::physics
