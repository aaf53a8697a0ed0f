#include "fluid_model.h"

#include <algorithm>

namespace evovox::physics {

void compile_fluid(Model& m) {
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
