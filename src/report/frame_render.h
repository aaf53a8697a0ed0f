// A recorded frame drawn in its deformed pose with cairo: every voxel a cube posed by its position
// and orientation (quaternion) in the paper's material colours, the boxes in theirs, on a tiled
// floor; orthographic, faces turned away from the camera culled, cubes drawn far to near
// (painter's algorithm by the depth of their centres). Used for the report's frame renders and
// the videos (video.h).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <cairo.h>

#include "report/render.h"
#include "report/trajectory_file.h"

namespace evovox::report {

inline constexpr double kPi = 3.14159265358979323846;

// An orthographic camera: looks along -toward(), with toward() = (cos e cos a, cos e sin a, sin e)
// for azimuth a (from +x, counter-clockwise) and elevation e; screen right is the horizontal
// (−sin a, cos a, 0), screen up toward() × right. `look_at` (task frame, m) is drawn at the centre.
struct FrameCamera {
  double azimuth = -65.0 * kPi / 180.0;
  double elevation = 30.0 * kPi / 180.0;
  double scale = 2000.0;  // pixels per metre
  std::array<double, 3> look_at = {0.0, 0.0, 0.0};
  // Pixel (u, v) and depth (larger: nearer the camera) of task-frame point p in a width × height image.
  void project(const double p[3], int width, int height, double& u, double& v, double& depth) const;
};

// The camera of the given orientation that shows every voxel of frame 0 with a margin.
FrameCamera fit_camera(const TrajectoryFile& trajectory, int width, int height, double azimuth = -65.0 * kPi / 180.0,
                       double elevation = 30.0 * kPi / 180.0);
// The same for every voxel of every frame: the whole path of the robot and the boxes (a fixed camera).
FrameCamera fit_path_camera(const TrajectoryFile& trajectory, int width, int height,
                            double azimuth = -65.0 * kPi / 180.0, double elevation = 30.0 * kPi / 180.0);
// `start` moved horizontally with the robot's centroid from frame 0 to `frame` (the camera follows
// the robot; its height stays, so the picture does not shake when the robot hops).
FrameCamera follow_camera(const FrameCamera& start, const TrajectoryFile& trajectory, int frame);

// The brightness of a face with world normal n: 1 for a face pointing up (so tops show the
// material colour), 0.62 ± 0.2 for vertical faces depending on their direction, darker below.
double face_shade(const double n[3]);

// What is written over a frame: lines of text at the top left (e.g. the simulated time) and, when
// asked for, a key of the materials in the picture at the bottom left.
struct FrameOverlay {
  std::vector<std::string> lines;
  bool material_key = false;
};

// The materials that voxels of the recording are made of, in palette order, with the colours they
// are drawn in: the key's entries ("hard muscle", ..., then the box's "box").
std::vector<std::pair<std::string, Rgb>> material_key(const TrajectoryFile& trajectory);

// Draws frame `frame` (background, floor, voxels) onto a width × height cairo context, with
// `overlay` over it.
void draw_frame(cairo_t* cr, const TrajectoryFile& trajectory, int frame, const FrameCamera& camera, int width,
                int height, const FrameOverlay& overlay = {});

// The frame as an image: PNG written atomically, or raw RGB bytes (rgb24, row by row) for ffmpeg.
void write_frame_png(const TrajectoryFile& trajectory, int frame, const FrameCamera& camera, int width, int height,
                     const std::string& text, const std::string& path);
std::string frame_rgb(const TrajectoryFile& trajectory, int frame, const FrameCamera& camera, int width, int height,
                      const std::string& text);
std::string frame_rgb(const TrajectoryFile& trajectory, int frame, const FrameCamera& camera, int width, int height,
                      const FrameOverlay& overlay);

// "ground, t = 1.250 s": the label of a frame.
std::string frame_label(const TrajectoryFile& trajectory, int frame);

}  // namespace evovox::report
