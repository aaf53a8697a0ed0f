// The Model's precomputed fluid data (docs/model.md §2.7): which voxels carry exposed faces, how many
// exposed faces each has on either side of each of its body axes, and the drag limit.
#pragma once
#include "model.h"

namespace evovox::physics {

// Fills the Model's "Fluid" block from exposed_face_voxel/_dir, mass, dt and global_damp_lin, after
// adding the medium's viscous drag (settings.fluid.viscosity) to global_damp_lin/_ang.
// The medium (density, C_D, drag mode) is read from Model::settings by the stage.
void compile_fluid(Model& m);

}  // namespace evovox::physics
