// The top-view trajectory figures (paper Figs. 10–12): x–y paths of the robot's centre of mass and
// of each box's centre over time, from recorded trajectories, drawn by gnuplot like figures.h
// (NAME.dat with the numbers, NAME.gp the script, NAME.png and NAME.svg).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "report/trajectory_file.h"

namespace evovox::report {

struct PathPoint {
  double t = 0.0;     // s
  double x = 0.0, y = 0.0;  // voxel lengths, task frame
};
using Path = std::vector<PathPoint>;

// The robot's centre of mass per frame. `density` (per palette entry of the file) weights the
// voxels, which all have the same size, as the task's centres do; empty: equal weights.
Path robot_path(const TrajectoryFile& trajectory, const std::vector<double>& density = {});
// The centre of box `box` per frame (one material: its centroid is its centre of mass).
Path box_path(const TrajectoryFile& trajectory, int box);

struct TargetMark {
  double x = 0.0, y = 0.0;  // the box's centre at t = 0, voxel lengths
  std::string number;       // its place in the schedule, "1", "2", ...: drawn next to the mark
  std::string label;        // "1: box k from t s": in the key
  double label_x = 0.0, label_y = 0.0;  // where the number is drawn (place_target_labels)
};

// Voxel lengths: the least distance between two marks' numbers, and from a mark to its number
// (the box's half width, 1.5, and a margin).
constexpr double kTargetLabelSeparation = 3.0;
constexpr double kTargetLabelOffset = 2.5;
// Places each mark's number kTargetLabelOffset outwards from the marks' centre (upwards for a
// mark at the centre), and further out while it is closer than kTargetLabelSeparation to an
// earlier number, so that numbers never overlap however close the boxes are.
void place_target_labels(std::vector<TargetMark>& marks);

// An axis whose points span less than this (voxel lengths) is drawn over this span around their
// centre: a robot moving only along x has a y span of ~1e-12, whose tick labels would overlap.
constexpr double kMinPathSpan = 4.0;

struct PathPanel {
  std::string title;
  Path robot;
  std::vector<Path> boxes;
  std::vector<TargetMark> targets;  // empty: not marked
};

// One panel from a trajectory: the robot's and every box's path; with `mark_targets`, each box
// of the target schedule marked where it starts, numbered in its order (its start time in the key).
PathPanel path_panel(const std::string& title, const TrajectoryFile& trajectory,
                     const std::vector<double>& density = {}, bool mark_targets = false);

struct PathFigure {
  std::string name;  // file stem
  std::string title;
  std::vector<PathPanel> panels;  // side by side
  int width() const;              // 800, or 420 px per panel when wider
  int height() const;             // 480
};

// The .dat file: per panel, one block (gnuplot index) for the robot, one per box, then one of the
// target marks if any; path blocks have columns t x y, the marks x y label_x label_y number label.
std::string path_dat_text(const PathFigure& figure);
std::string path_gnuplot_script(const PathFigure& figure);
// Writes NAME.dat and NAME.gp into `dir` and runs gnuplot there (std::runtime_error on failure).
void draw_path_figure(const PathFigure& figure, const std::string& dir);

}  // namespace evovox::report
