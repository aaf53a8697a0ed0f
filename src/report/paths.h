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
  double t = 0.0;           // s
  double x = 0.0, y = 0.0;  // voxel lengths, task frame
};
using Path = std::vector<PathPoint>;

// The robot's centre of mass per frame. `density` (per palette entry of the file) weights the
// voxels, which all have the same size, as the task's centres do; empty: equal weights.
Path robot_path(const TrajectoryFile& trajectory, const std::vector<double>& density = {});
// The centre of box `box` per frame (one material: its centroid is its centre of mass).
Path box_path(const TrajectoryFile& trajectory, int box);

struct TargetMark {
  double x = 0.0, y = 0.0;              // the box's centre at t = 0, voxel lengths
  std::string number;                   // its place in the schedule, "1", "2", ...: drawn next to the mark
  std::string label;                    // "1: box k from t s": in the caption
  double label_x = 0.0, label_y = 0.0;  // where the number is drawn (place_target_labels)
};

// A panel's axes: equal scales, ranges padded around the points, an axis whose points span less
// than kMinPathSpan voxel lengths (a robot moving only along x has a y span of ~1e-12, whose tick
// labels would overlap) drawn over that span, and neither axis more than kMaxPathAspect times the
// other (a strip of a panel is unreadable); ticks every 1, 2 or 5 times a power of ten, at most 6.
// px_per_voxel: a lower bound of the pixels per voxel length of the drawn panel.
constexpr double kMinPathSpan = 4.0;
constexpr double kMaxPathAspect = 2.0;
struct PathAxes {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double x_step = 1, y_step = 1;
  double px_per_voxel = 1;
};
// `extent` is x min, x max, y min, y max of the points; the panel is width x height pixels.
PathAxes path_axes(const std::array<double, 4>& extent, int width, int height);

// A rectangle in voxel lengths.
struct Box2 {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool overlaps(const Box2& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
// The pixels of a target's square and of a number's text box (generous for sans 10).
constexpr double kTargetSquarePx = 16.0;
Box2 target_square(const TargetMark& mark, double px_per_voxel);
Box2 target_label_box(const TargetMark& mark, double px_per_voxel);
// Places each mark's number next to it, in the first of rings of candidate places (outwards from
// the marks' centre first) whose text box overlaps no target's square and no earlier number's box
// at the scale px_per_voxel, so that numbers never overlap however close the boxes are.
void place_target_labels(std::vector<TargetMark>& marks, double px_per_voxel);

struct PathPanel {
  std::string title;
  Path robot;
  std::vector<Path> boxes;
  std::vector<TargetMark> targets;  // empty: not marked
  PathAxes axes;                    // set by lay_out_path_figure
};

// One panel from a trajectory: the robot's and every box's path; with `mark_targets`, each box
// of the target schedule marked where it starts, numbered in its order (its start time in the key).
PathPanel path_panel(const std::string& title, const TrajectoryFile& trajectory,
                     const std::vector<double>& density = {}, bool mark_targets = false);

struct PathFigure {
  std::string name;  // file stem
  std::string title;
  std::vector<PathPanel> panels;  // side by side
  bool shared_axes = false;       // every panel over the same ranges (the same size and scale)
  bool one_key = false;           // the key under the first panel only (the others' are the same)
  int width() const;              // 800, or 420 px per panel when wider
  int height() const;             // 480
};
// Each panel's axes (path_axes of its points, or of every panel's with shared_axes) and its
// target numbers placed at the resulting scale (the axes grown to hold them).
void lay_out_path_figure(PathFigure& figure);

// The .dat file: per panel, one block (gnuplot index) for the robot, one per box, then one of the
// target marks if any; path blocks have columns t x y, the marks x y label_x label_y number label.
std::string path_dat_text(const PathFigure& figure);
// The script of a figure laid out by lay_out_path_figure.
std::string path_gnuplot_script(const PathFigure& figure);
// Lays the figure out, writes NAME.dat and NAME.gp into `dir` and runs gnuplot there
// (std::runtime_error on failure).
void draw_path_figure(PathFigure figure, const std::string& dir);

}  // namespace evovox::report
