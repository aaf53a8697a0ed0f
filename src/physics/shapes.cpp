#include "shapes.h"

namespace evovox::physics {

SceneDef block_scene(int nx, int ny, int nz, const Material& material, const Settings& settings, int z0) {
  SceneDef scene;
  scene.settings = settings;
  scene.materials = {material};
  scene.lattice = {nx, ny, z0 + nz};
  for (int z = z0; z < z0 + nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        VoxelDef v;
        v.cell = {x, y, z};
        scene.voxels.push_back(v);
      }
  return scene;
}

}  // namespace evovox::physics
