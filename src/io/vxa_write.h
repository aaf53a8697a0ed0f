// Writing scenes as VXA files that VoxCAD and voxcraft-viz open, and that read_vxa reads back
// into the same scene. What is written is documented in docs/vxa.md.
#pragma once
#include <string>

#include "base/error.h"
#include "physics/scene.h"

namespace evovox::io {

// The VXA text of `scene`. Throws InputError, naming `name_for_messages`, for a scene that VXA
// cannot hold (a voxel with a negative cell or an unknown material, two voxels in one cell,
// more than 255 materials, a lattice beyond kMaxLatticeCells).
std::string write_vxa_string(const physics::SceneDef& scene, const std::string& name_for_messages = "scene");

// Writes the VXA atomically (io/atomic_file.h: PATH.tmp, fsync, rename). On failure
// (InputError) `path` is untouched and no temporary file is left.
void write_vxa(const physics::SceneDef& scene, const std::string& path);

}  // namespace evovox::io
