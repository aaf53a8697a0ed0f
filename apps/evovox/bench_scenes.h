// The standard throughput scenes of `evovox bench` (bench/results.md), built into the binary so the
// command runs from anywhere.
#pragma once
#include "physics/environment.h"
#include "physics/scene.h"

namespace evovox::app {

physics::SceneDef blob110_scene();    // bench/blob110.vxa: 110 voxels, 50 Hz, collisions on
physics::SceneDef cube_scene(int n);  // n x n x n of blob110's active material, same settings
// blob110 in an environment preset (docs/model.md §3): ground (air) or water. The pair measures
// the fluid stage's cost on one scene (docs/fluid.md).
physics::SceneDef blob110_in(const std::string& environment);

}  // namespace evovox::app
