// A trajectory file of `evovox evaluate --record` (docs/task.md, "The trajectory file") read into
// numbers: what the frame renderer, the videos and the top-view path figures need.
#pragma once
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace evovox::report {

struct TrajectoryMaterial {
  std::string name;
  std::array<double, 4> rgba = {0.5, 0.5, 0.5, 1.0};
  bool box = false;  // "part": "box" (else a robot material)
};

struct TrajectoryVoxel {
  int part = -1;     // -1: the robot; k >= 0: box k
  int material = 0;  // index into TrajectoryFile::palette
};

struct TrajectoryFrame {
  double t = 0.0;
  int target = -1;
  std::vector<double> p;  // x, y, z per voxel (m, task frame); NaN where the file has null
  std::vector<double> q;  // w, x, y, z per voxel (body -> world)
};

struct TrajectoryTarget {
  double t_start = 0.0;
  int box = 0;
};

struct TrajectoryFile {
  std::string source;  // the file, for messages
  std::string env;
  // kg/m^3 of the medium (0: none); NaN in a file written before the field was (then the name tells).
  double fluid_density = std::numeric_limits<double>::quiet_NaN();
  double voxel_size = 0.01;
  double duration = 0.0;
  std::vector<TrajectoryMaterial> palette;
  std::vector<std::array<double, 2>> box_centres;  // voxel lengths, task frame, as configured
  std::vector<TrajectoryTarget> targets;
  std::vector<TrajectoryVoxel> voxels;
  std::vector<TrajectoryFrame> frames;  // at least one
};

// Parses and checks `json` (format, version, palette, voxels, frames with 3 + 4 numbers per
// voxel); InputError naming `source`.
TrajectoryFile parse_trajectory(const std::string& json, const std::string& source);
TrajectoryFile read_trajectory(const std::string& path);

}  // namespace evovox::report
