#include "report/video.h"

#include <signal.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <sstream>

#include "io/atomic_file.h"
#include "io/temp_folder.h"
#include "base/error.h"
#include "report/frame_render.h"
#include "report/gnuplot.h"
#include "task/evaluate.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

// Ignores SIGPIPE while alive: an ffmpeg that exits early must give an error, not kill us.
struct IgnoreSigpipe {
  struct sigaction old {};
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &old);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old, nullptr); }
};

// Mass-weighted centre of the voxels of `part` (-1: the robot, k: box k) at recorded frame `frame`.
physics::Vec3 part_centre(const TrajectoryFile& t, int frame, int part, const std::vector<double>& mass) {
  const std::vector<double>& p = t.frames[static_cast<std::size_t>(frame)].p;
  physics::Vec3 sum{};
  double total = 0.0;
  for (std::size_t i = 0; i < t.voxels.size(); ++i)
    if (t.voxels[i].part == part) {
      sum += mass[i] * physics::Vec3{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
      total += mass[i];
    }
  return (1.0 / total) * sum;
}

bool has_part(const TrajectoryFile& t, int part) {
  return std::any_of(t.voxels.begin(), t.voxels.end(), [part](const TrajectoryVoxel& v) { return v.part == part; });
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int video_frame_count(double t_end, double fps) {
  // The allowance absorbs rounding: 0.5 s at 30 fps is 15 frames.
  return std::max(1, static_cast<int>(std::floor(t_end * fps + 1e-6)));
}

int recorded_frame_at(const TrajectoryFile& t, double time) {
  const auto& f = t.frames;
  const auto it =
      std::lower_bound(f.begin(), f.end(), time, [](const TrajectoryFrame& a, double v) { return a.t < v; });
  if (it == f.begin()) return 0;
  if (it == f.end()) return static_cast<int>(f.size()) - 1;
  const auto before = it - 1;
  return static_cast<int>((time - before->t <= it->t - time ? before : it) - f.begin());
}

FrameCamera video_start_camera(const TrajectoryFile& t, const VideoOptions& o) {
  return o.camera == VideoCamera::Fixed ? fit_path_camera(t, o.width, o.height) : fit_camera(t, o.width, o.height);
}

FrameCamera video_camera_at(const FrameCamera& start, const TrajectoryFile& t, int frame, const VideoOptions& o) {
  return o.camera == VideoCamera::Fixed ? start : follow_camera(start, t, frame);
}

double fitness_so_far(const TrajectoryFile& t, int frame, const VideoFitness& f) {
  const int target = t.frames[static_cast<std::size_t>(frame)].target;
  const int box = f.scored_box >= 0 ? f.scored_box : std::max(target, 0);
  if (f.voxel_mass.size() != t.voxels.size() || !has_part(t, box) || !has_part(t, -1)) return NAN;
  return task::score(part_centre(t, 0, box, f.voxel_mass), part_centre(t, frame, box, f.voxel_mass),
                     part_centre(t, frame, -1, f.voxel_mass), f.unit)
      .fitness;
}

FrameOverlay video_overlay(const TrajectoryFile& t, int frame, double time, const VideoOptions& o) {
  FrameOverlay overlay;
  overlay.material_key = true;
  char line[160];
  std::snprintf(line, sizeof line, "%s, t = %.3f s of %.3f s", t.env.c_str(), time, t.duration);
  overlay.lines.push_back(line);
  const double f = fitness_so_far(t, frame, o.fitness);
  if (std::isfinite(f)) {
    std::snprintf(line, sizeof line, "fitness so far %.4f", f);
    overlay.lines.push_back(line);
  }
  return overlay;
}

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
  }
  throw InputError("--video: ffmpeg not found on PATH (scripts/setup.sh installs it: apt-get install ffmpeg)");
}

void check_video_options(const VideoOptions& o) {
  if (!(o.fps > 0) || !std::isfinite(o.fps) || o.fps > 1000)
    throw InputError("--video-fps: expected a number of frames per second in (0, 1000]");
  if (o.width < 16 || o.height < 16 || o.width > 7680 || o.height > 4320 || o.width % 2 || o.height % 2)
    throw InputError("--video-size: expected WIDTHxHEIGHT, even numbers from 16x16 to 7680x4320 (H.264, yuv420p)");
}

int write_video(const TrajectoryFile& trajectory, const std::string& path, const VideoOptions& o) {
  check_video_options(o);
  const std::string ffmpeg = find_ffmpeg();
  const fs::path out(path);
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(dir)) throw InputError(path + ": no such folder " + dir.string());
  const std::string ext = out.extension().string();
  // ffmpeg's video and log in a private folder beside the output (io/temp_folder.h): nothing
  // planted can be written through, and a signal removes them as any temporary file.
  io::TempFolder work(dir.string(), ".evovox-video-", path);
  const fs::path tmp = work.file("video" + ext);
  const fs::path log = work.file("ffmpeg.log");

  // The run's length, not the time of the last step, which overshoots it by up to one step.
  double t_end = trajectory.frames.back().t;
  if (trajectory.duration > 0) t_end = std::min(t_end, trajectory.duration);
  const int frames = video_frame_count(t_end, o.fps);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.10g", o.fps);
  const std::string command = shell_quoted(ffmpeg) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                              std::to_string(o.width) + "x" + std::to_string(o.height) + " -r " + rate +
                              " -i - -c:v libx264 -pix_fmt yuv420p" + (ext.empty() ? " -f mp4" : "") + " " +
                              shell_quoted(tmp.string()) + " 2> " + shell_quoted(log.string());
  const IgnoreSigpipe guard;
  FILE* pipe = ::popen(command.c_str(), "w");
  if (!pipe) throw InputError(path + ": cannot start ffmpeg (" + ffmpeg + ")");
  const FrameCamera start = video_start_camera(trajectory, o);
  bool written = true;
  for (int k = 0; k < frames && written; ++k) {
    const int f = recorded_frame_at(trajectory, k / o.fps);
    const std::string rgb = frame_rgb(trajectory, f, video_camera_at(start, trajectory, f, o), o.width, o.height,
                                      video_overlay(trajectory, f, k / o.fps, o));
    written = std::fwrite(rgb.data(), 1, rgb.size(), pipe) == rgb.size();
  }
  const int status = ::pclose(pipe);
  if (!written || status != 0 || !fs::is_regular_file(tmp)) {
    std::string message = slurp(log);
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    // On a full disk ffmpeg's own message is lost with its log: an output that cannot be written.
    struct statvfs space {};
    if (message.empty() && ::statvfs(dir.c_str(), &space) == 0 && space.f_bavail == 0)
      throw OutputError(path + ": ffmpeg failed: " + std::strerror(ENOSPC));
    throw InputError(path + ": ffmpeg failed" +
                     (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : "") +
                     (message.empty() ? std::string() : ": " + message));
  }
  // Into place as every output (io/atomic_file.h): a link followed, a device or FIFO written
  // through, never renamed over (docs/reliability.md, "Outputs").
  io::write_file_atomic(path, slurp(tmp));
  return frames;
}

}  // namespace evovox::report
