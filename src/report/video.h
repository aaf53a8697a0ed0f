// A video of a recorded evaluation: frames drawn by the frame renderer (frame_render.h; a fixed
// camera orientation following the robot, the simulated time written on each frame) piped as raw
// RGB into ffmpeg (H.264, yuv420p). The file appears only when complete.
#pragma once
#include <string>

#include "report/trajectory_file.h"

namespace evovox::report {

struct VideoOptions {
  double fps = 30.0;
  int width = 640, height = 480;  // even (yuv420p)
};

// The number of video frames for a recording of `t_end` simulated seconds (its duration, or the
// time it diverged): one per 1/fps from t = 0, so 0.5 s at 30 fps gives 15 frames (0.5 s of video).
int video_frame_count(double t_end, double fps);
// The recorded frame shown at video frame k: the one nearest to t = k / fps.
int recorded_frame_at(const TrajectoryFile& trajectory, double t);

// InputError naming --video-fps or --video-size for values ffmpeg cannot encode.
void check_video_options(const VideoOptions& options);
// The ffmpeg program on PATH; InputError ("ffmpeg not found ...") if there is none.
std::string find_ffmpeg();

// Renders and encodes the video into `path` (via a temporary file in the same folder, renamed at
// the end; the container follows the extension, e.g. .mp4). Returns the number of frames.
// InputError for bad options, a missing ffmpeg or an ffmpeg failure (with its message).
int write_video(const TrajectoryFile& trajectory, const std::string& path, const VideoOptions& options = {});

}  // namespace evovox::report
