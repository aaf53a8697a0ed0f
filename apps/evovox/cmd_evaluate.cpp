// `evovox evaluate`: one robot file, scored on the box-pushing task (docs/model.md §5) in one or more
// environments; optionally recording the trajectory for the viewer, or a video of it. --config and
// --set choose the environments' and the task's keys, as for evolve (docs/evolve.md); the robot
// file brings its own body, materials and voxel size.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/text.h"
#include "commands.h"
#include "config_options.h"
#include "base/error.h"
#include "checks.h"
#include "exit_codes.h"
#include "io/atomic_file.h"
#include "io/temp_folder.h"
#include "io/robot_json.h"
#include "experiment/config.h"
#include "report/trajectory_file.h"
#include "report/video.h"
#include "task/box_layout.h"
#include "task/evaluate.h"
#include "task/scene.h"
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
  task::WorkLimits limits;
  ConfigOptions config;
};

// No box of `config` in the robot's design space, named by the scenario.
void check_boxes(const EvaluateOptions& o, const develop::Robot& robot, const task::TaskConfig& config) {
  const auto& d = robot.design_space;
  const std::vector<std::string> built_in = task::scenario_names();
  const bool named = std::find(built_in.begin(), built_in.end(), o.scenario) != built_in.end();
  const std::string scenario = named ? "scenario " + o.scenario : o.scenario;
  task::check_boxes_clear(config, d, scenario + ": ",
                          "the design space [" + std::to_string(d[0]) + ", " + std::to_string(d[1]) + ", " +
                              std::to_string(d[2]) + "] of " + o.robot_path);
}

// The environments and the task: --scenario's task, then --config and --set over it key by key.
// The scenario's boxes are checked against the robot's design space first, so that a box in it
// is named by the scenario and the robot rather than by the config's develop.design_size.
experiment::ExperimentConfig evaluate_config(const EvaluateOptions& o, const develop::Robot& robot) {
  experiment::ExperimentConfig base;
  base.task = task::load_scenario(o.scenario);
  check_boxes(o, robot, base.task);
  experiment::ExperimentConfig config = load_config(o.config, {}, base);
  check_sets_used(o.config, {"environment.", "task."}, "evaluate",
                  "the robot file brings its body and materials; grow another with evovox develop --set");
  return config;
}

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

// The trajectory that a video is made from when no --record file is asked for: in a private folder
// of $TMPDIR (io/temp_folder.h), so that no file planted there is written through, removed at the
// end and by SIGTERM, SIGINT or SIGHUP.
struct TempTrajectory {
  io::TempFolder folder{std::filesystem::temp_directory_path().string(), "evovox-video-", "--video"};
  std::string path = folder.file("trajectory.json");
};

// The scene's checks name the robot "robot"; here its file is known.
task::TaskScene scene_of(const develop::Robot& robot, const std::string& path, const physics::Environment& env,
                         const task::TaskConfig& config) {
  try {
    return task::build_scene(robot, env, config);
  } catch (const InputError& e) {
    const std::string m = e.what();
    throw InputError(m.rfind("robot: ", 0) == 0 ? path + ": " + m.substr(7) : m);
  }
}

// Everything that can be refused before the simulation (docs/reliability.md): the outputs, a box
// in the robot's design space, the scene, and work past --max-steps or --max-memory.
void check_before_work(const EvaluateOptions& o, const develop::Robot& robot, const task::TaskConfig& config,
                       const physics::Environment& env) {
  if (!o.record_path.empty()) io::check_output_path(o.record_path, "--record");
  if (!o.video_path.empty()) io::check_output_path(o.video_path, "--video");
  io::check_distinct_outputs({{"--record", o.record_path}, {"--video", o.video_path}});
  check_boxes(o, robot, config);
  const task::TaskScene scene = scene_of(robot, o.robot_path, env, config);
  task::WorkEstimate estimate;
  estimate.voxels = static_cast<double>(scene.def.voxels.size());
  estimate.duration = config.duration;
  task::check_work(estimate, o.limits, o.robot_path);  // the memory, before the compile takes it
  estimate.dt = task::compile_task(scene).model.dt;
  task::check_work(estimate, o.limits, o.robot_path);
}

int run_evaluate(const EvaluateOptions& o) {
  const develop::Robot robot = io::read_robot(o.robot_path);
  const experiment::ExperimentConfig setup = evaluate_config(o, robot);
  task::TaskConfig config = setup.task;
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
  for (const std::string& name : o.envs)
    envs.push_back(experiment::config_environment(setup, physics::parse_environment(name, "--env")));
  for (const physics::Environment& env : envs) check_before_work(o, robot, config, env);

  if (!o.json) {
    std::printf("robot: %s (%zu voxels, body hash %s)\n", o.robot_path.c_str(), robot.cells.size(),
                hex64(develop::body_hash(robot.cells)).c_str());
  }
  const auto temp = video && o.record_path.empty() ? std::make_unique<TempTrajectory>() : nullptr;
  // The video is drawn from a recording: the --record file if asked for, else a temporary one at
  // the video's frame rate.
  const std::string record_path = !o.record_path.empty() ? o.record_path : video ? temp->path : std::string();
  const double frame_rate = !o.record_path.empty() ? o.frame_rate : vo.fps;
  bool diverged = false;
  for (const physics::Environment& env : envs) {
    const task::EvaluationResult r = record_path.empty()
                                         ? task::evaluate(robot, env, config)
                                         : task::evaluate_and_record(robot, env, config, record_path, frame_rate);
    std::printf("%s\n", o.json ? task::result_json(r).c_str() : task::result_text(r).c_str());
    std::fflush(stdout);
    diverged = diverged || r.diverged;
  }
  if (!o.record_path.empty() && !o.json) std::printf("wrote %s\n", o.record_path.c_str());
  if (video) {
    const int frames = report::write_video(report::read_trajectory(record_path), o.video_path, vo);
    if (!o.json)
      std::printf("wrote %s (%d frames, %dx%d, %g fps)\n", o.video_path.c_str(), frames, vo.width, vo.height, vo.fps);
  }
  if (diverged) std::fprintf(stderr, "evovox: a simulation diverged (its result above says where)\n");
  return diverged ? kExitDiverged : kExitOk;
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
      ->check(CLI::IsMember(physics::environment_names()));
  cmd->add_option("--duration", options->duration, "simulated seconds (default: the scenario's, 10 s)");
  cmd->add_option("--scenario", options->scenario,
                  "scenario: paper (default), multi-target (the paper's Fig. 12) or a .toml file");
  cmd->add_flag("--json", options->json, "print one JSON object per environment");
  cmd->add_option("--record", options->record_path,
                  "write the trajectory of every voxel (JSON, for the viewer)");
  cmd->add_option("--frame-rate", options->frame_rate, "frames per simulated second in --record (default 60)")
      ->check(finite_positive());
  cmd->add_option("--video", options->video_path,
                  "write a video of the run (H.264 via ffmpeg; e.g. out.mp4): the deformed robot, box and floor, "
                  "the camera following the robot, the simulated time on each frame");
  cmd->add_option("--video-fps", options->video_fps, "video frames per simulated second (default 30)")
      ->check(finite_positive());
  cmd->add_option("--video-size", options->video_size, "video size WIDTHxHEIGHT, even numbers (default 640x480)");
  add_config_options(cmd, options->config,
                     "experiment file (TOML) whose [environment.*] and [task] keys are used (over --scenario's "
                     "task); default: docs/model.md's values");
  run_simulating_command(cmd, options, run_evaluate);
}

}  // namespace evovox::app
