// Simple scenes built in code: a solid box of one material (cantilevers, bars, cubes).
#pragma once
#include "scene.h"

namespace evovox::physics {

// An nx*ny*nz block of `material` at lattice cells (0..nx-1, 0..ny-1, z0..z0+nz-1).
SceneDef block_scene(int nx, int ny, int nz, const Material& material, const Settings& settings, int z0 = 0);

}  // namespace evovox::physics
