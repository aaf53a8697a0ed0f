// A video of a recorded evaluation: frames drawn by the frame renderer (frame_render.h) piped as
// raw RGB into ffmpeg (H.264, yuv420p). The camera stands still by default, framing the whole path
// of the robot and the boxes, so that the robot is seen to move (or follows the robot); each frame
// says the environment, the time, the fitness so far and which colour is which material. The file
// appears only when complete.
#pragma once
#include <string>
#include <vector>

#include "base/name_table.h"
#include "report/frame_render.h"
#include "report/trajectory_file.h"

namespace evovox::report {

enum class VideoCamera { Fixed, Follow };
inline constexpr NameTable<VideoCamera, 2> kVideoCameraNames{"camera", {"fixed", "follow"}};

// What the fitness so far is computed from (docs/model.md §5, as task::score): the masses of the
// recording's voxels in its order (the engine's; empty: no fitness shown), the length of the unit
// of D_box and D_robot in metres, and the scored box (-1: the frame's target, box 0 without one).
struct VideoFitness {
  std::vector<double> voxel_mass;
  double unit = 0.01;
  int scored_box = -1;
};

struct VideoOptions {
  double fps = 30.0;
  int width = 640, height = 480;  // even (yuv420p)
  VideoCamera camera = VideoCamera::Fixed;
  VideoFitness fitness;
};

// The number of video frames for a recording of `t_end` simulated seconds (its duration, or the
// time it diverged): one per 1/fps from t = 0, so 0.5 s at 30 fps gives 15 frames (0.5 s of video).
int video_frame_count(double t_end, double fps);
// The recorded frame shown at video frame k: the one nearest to t = k / fps.
int recorded_frame_at(const TrajectoryFile& trajectory, double t);

// The camera of the first video frame: fixed framing every voxel of every recorded frame, or, to
// follow the robot, framing frame 0.
FrameCamera video_start_camera(const TrajectoryFile& trajectory, const VideoOptions& options);
// The camera at recorded frame `frame`: `start` itself when fixed, moved with the robot when following.
FrameCamera video_camera_at(const FrameCamera& start, const TrajectoryFile& trajectory, int frame,
                            const VideoOptions& options);
// The fitness if the run ended at recorded frame `frame`: the scored box's displacement since
// frame 0 and its distance from the robot, between mass-weighted centres. NaN without masses.
double fitness_so_far(const TrajectoryFile& trajectory, int frame, const VideoFitness& fitness);
// The text over video frame k (at `time` s, showing recorded frame `frame`): "ground, t = 1.250 s
// of 2.000 s", "fitness so far 0.0816", and the material key.
FrameOverlay video_overlay(const TrajectoryFile& trajectory, int frame, double time, const VideoOptions& options);

// InputError naming --video-fps or --video-size for values ffmpeg cannot encode.
void check_video_options(const VideoOptions& options);
// The ffmpeg program on PATH; InputError ("ffmpeg not found ...") if there is none.
std::string find_ffmpeg();

// Renders and encodes the video into `path` (via a temporary file in the same folder, renamed at
// the end; the container follows the extension, e.g. .mp4). Returns the number of frames.
// InputError for bad options, a missing ffmpeg or an ffmpeg failure (with its message).
int write_video(const TrajectoryFile& trajectory, const std::string& path, const VideoOptions& options = {});

}  // namespace evovox::report
