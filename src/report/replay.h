// The interactive 3D replay in report.html: trajectory files of `evovox evaluate --record`
// (docs/task.md) played back with three.js, whose built module (viewer/, from npm) is inlined
// into the page, so the page stays self-contained.
#pragma once
#include <string>
#include <vector>

#include "report/trajectory_file.h"

namespace evovox::report {

struct Replay {
  std::string name;  // the file name, for the menu
  std::string env;
  int frames = 0;
  std::vector<TrajectoryMaterial> palette;  // the recorded colours, for the legend
  std::string json;                         // the trajectory, as read
};

// Reads and checks a trajectory file (format, version, voxels, frames); InputError naming it.
Replay read_replay(const std::string& path);

// The three.js module to inline: `given` if not empty (it must exist), else
// viewer/node_modules/three/build/three.module.min.js under the working folder or above the
// folder of the running program. InputError (naming what was tried and `npm ci`) if none.
std::string find_three(const std::string& given);

// The page section: canvas, controls, the trajectories and three.js embedded, and the script.
std::string replay_section(const std::vector<Replay>& replays, const std::string& three_module_source);

}  // namespace evovox::report
