// `evovox evaluate`: one robot file, scored on the box-pushing task (docs/model.md §5) in one or more
// environments; optionally recording the trajectory for the viewer, or a video of it.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/text.h"
#include "commands.h"
#include "base/error.h"
#include "io/robot_json.h"
#include "physics/environment.h"
#include "report/trajectory_file.h"
#include "report/video.h"
#include "task/evaluate.h"
#include "task/scenario_toml.h"
#include "task/trajectory.h"

namespace evovox::app {

namespace {

struct EvaluateOptions {
  std::string robot_path;
  std::vector<std::string> envs;
  std::optional<double> duration;
  std::string scenario = "paper";
  bool json = false;
  std::string record_path;
  double frame_rate = task::kDefaultFrameRate;
  std::string video_path;
  double video_fps = 30.0;
  std::string video_size = "640x480";
};

physics::Environment environment(const std::string& name) { return physics::environment_preset(name, "--env"); }

report::VideoOptions video_options(const EvaluateOptions& o) {
  report::VideoOptions v;
  v.fps = o.video_fps;
  int w = 0, h = 0;
  char end = 0;
  if (std::sscanf(o.video_size.c_str(), "%dx%d%c", &w, &h, &end) != 2)
    throw InputError("--video-size: expected WIDTHxHEIGHT (e.g. 640x480), got '" + o.video_size + "'");
  v.width = w, v.height = h;
  report::check_video_options(v);
  return v;
}

// The trajectory that a video is made from when no --record file is asked for: removed at the end.
struct TempTrajectory {
  std::string path = (std::filesystem::temp_directory_path() /
                      ("evovox-video-" + std::to_string(::getpid()) + ".json")).string();
  ~TempTrajectory() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

void run_evaluate(const EvaluateOptions& o) {
  const develop::Robot robot = io::read_robot(o.robot_path);
  task::TaskConfig config = task::load_scenario(o.scenario);
  if (o.duration) {
    config.duration = *o.duration;
    task::validate(config, "--duration");
  }
  if (!o.record_path.empty() && o.envs.size() != 1)
    throw InputError("--record: give exactly one --env (one trajectory per file)");
  const bool video = !o.video_path.empty();
  report::VideoOptions vo;
  if (video) {
    if (o.envs.size() != 1) throw InputError("--video: give exactly one --env (one video per file)");
    vo = video_options(o);
    report::find_ffmpeg();  // before simulating: a missing ffmpeg is an error at once
  }
  std::vector<physics::Environment> envs;
  for (const std::string& name : o.envs) envs.push_back(environment(name));

  if (!o.json) {
    std::printf("robot: %s (%zu voxels, body hash %s)\n", o.robot_path.c_str(), robot.cells.size(),
                hex64(develop::body_hash(robot.cells)).c_str());
  }
  TempTrajectory temp;
  // The video is drawn from a recording: the --record file if asked for, else a temporary one at
  // the video's frame rate.
  const std::string record_path = !o.record_path.empty() ? o.record_path : video ? temp.path : std::string();
  const double frame_rate = !o.record_path.empty() ? o.frame_rate : vo.fps;
  for (const physics::Environment& env : envs) {
    const task::EvaluationResult r = record_path.empty()
                                         ? task::evaluate(robot, env, config)
                                         : task::evaluate_and_record(robot, env, config, record_path, frame_rate);
    std::printf("%s\n", o.json ? task::result_json(r).c_str() : task::result_text(r).c_str());
    std::fflush(stdout);
  }
  if (!o.record_path.empty() && !o.json) std::printf("wrote %s\n", o.record_path.c_str());
  if (video) {
    const int frames = report::write_video(report::read_trajectory(record_path), o.video_path, vo);
    if (!o.json)
      std::printf("wrote %s (%d frames, %dx%d, %g fps)\n", o.video_path.c_str(), frames, vo.width, vo.height, vo.fps);
  }
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Score a robot file on the box-pushing task (docs/model.md §5): f = (1 + D_box) / (1 + D_robot)");
  cmd->add_option("robot", options->robot_path, "robot file (JSON, from evovox develop -o)")->required();
  cmd->add_option("--env", options->envs, "environment: ground or water (ground,water: both in turn)")
      ->required()
      ->delimiter(',')
      ->check(CLI::IsMember({"ground", "water"}));
  cmd->add_option("--duration", options->duration, "simulated seconds (default: the scenario's, 10 s)");
  cmd->add_option("--scenario", options->scenario,
                  "scenario: paper (default), multi-target (the paper's Fig. 12) or a .toml file");
  cmd->add_flag("--json", options->json, "print one JSON object per environment");
  cmd->add_option("--record", options->record_path,
                  "write the trajectory of every voxel (JSON, for the viewer)");
  cmd->add_option("--frame-rate", options->frame_rate, "frames per simulated second in --record (default 60)");
  cmd->add_option("--video", options->video_path,
                  "write a video of the run (H.264 via ffmpeg; e.g. out.mp4): the deformed robot, box and floor, "
                  "the camera following the robot, the simulated time on each frame");
  cmd->add_option("--video-fps", options->video_fps, "video frames per simulated second (default 30)");
  cmd->add_option("--video-size", options->video_size, "video size WIDTHxHEIGHT, even numbers (default 640x480)");
  cmd->callback([options] { run_evaluate(*options); });
}

}  // namespace evovox::app
