#include "develop/robot_scene.h"

#include <algorithm>
#include <climits>

#include "base/error.h"

namespace evovox::develop {

physics::SceneDef robot_scene(const develop::Robot& robot, const RobotSceneOptions& options) {
  physics::SceneDef scene;
  scene.settings.voxel_size = robot.voxel_size;
  scene.settings.duration = options.duration;
  scene.settings.collisions = true;  // the robot touches itself and, in a task, the box
  scene.lattice = robot.design_space;

  double period = 0.0;
  for (const develop::RobotMaterial& m : robot.palette) {
    physics::Material material = m;  // the engine's part of the record, every field of it
    if (options.zero_passive_cte && !m.actuated) material.cte = 0.0;
    scene.materials.push_back(material);
    if (!m.actuated) continue;
    if (period != 0.0 && m.period != period) {
      throw InputError("robot: palette material \"" + m.name + "\" has period " + std::to_string(m.period) +
                       " s; a scene has one actuation period (" + std::to_string(period) + " s)");
    }
    period = m.period;
  }
  if (period > 0.0) scene.settings.temp_period = period;

  int lowest = 0;
  if (options.place_on_floor && !robot.cells.empty()) {
    lowest = INT_MAX;
    for (const develop::RobotCell& c : robot.cells) lowest = std::min(lowest, c.z);
  }
  for (const develop::RobotCell& c : robot.cells) {
    physics::VoxelDef v;
    v.cell = {c.x, c.y, c.z - lowest};
    v.material = c.material;
    const develop::RobotMaterial& m = robot.palette.at(c.material);
    v.amplitude = m.actuated ? m.amplitude : 0.0;
    scene.voxels.push_back(v);
  }
  return scene;
}

}  // namespace evovox::develop
