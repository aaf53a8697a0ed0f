// The standard throughput scenes of `evovox bench` (DESIGN.md 4), built into the binary so the
// command runs from anywhere.
#pragma once
#include "physics/scene.h"

namespace evovox::app {

physics::SceneDef blob110_scene();  // bench/blob110.vxa: 110 voxels, 50 Hz, collisions on
physics::SceneDef cube10_scene();   // 10x10x10 of blob110's active material, same settings

}  // namespace evovox::app
