// A robot file as a physics scene: its palette becomes the scene's materials, its cells voxels;
// actuated materials get their amplitude (phase 0: phases are set by the task, docs/model.md §4.4).
// The environment (damping, fluid) is left at the scene defaults: that is the task's business.
#pragma once
#include "develop/robot.h"
#include "physics/scene.h"

namespace evovox::develop {

struct RobotSceneOptions {
  bool place_on_floor = true;  // shift the cells down so the lowest layer is z = 0 (on the floor)
  double duration = 10.0;      // s, the stop condition (docs/model.md §5)
  // VoxCAD and voxcraft-viz apply one temperature waveform to every voxel, ignoring evovox's
  // per-voxel amplitudes; giving passive materials CTE 0 keeps them passive there too. In evovox
  // it changes nothing (a passive voxel's temperature is 0). Used for VXA export.
  bool zero_passive_cte = false;
};

// Throws InputError if the actuated materials do not share one period (one waveform per scene).
physics::SceneDef robot_scene(const develop::Robot& robot, const RobotSceneOptions& options = {});

}  // namespace evovox::develop
