// The body a CPPN genome paints (docs/develop.md, "CPPN encoding"): every cell of the design space
// whose presence output is > 0 holds a voxel of the material its scores name; of the painted cells
// the largest face-connected piece is kept (largest_component.h), so a CPPN body is always one
// piece; it is invalid (check_validity) when empty or without a muscle voxel.
#pragma once
#include "develop/body.h"
#include "develop/cppn.h"

namespace evovox::develop {

// Every painted cell, before the largest piece is taken; sorted.
Body paint_cppn(const CppnGenome& genome, int design_size);
// largest_component(paint_cppn(genome, design_size)).
Body cppn_body(const CppnGenome& genome, int design_size);

}  // namespace evovox::develop
