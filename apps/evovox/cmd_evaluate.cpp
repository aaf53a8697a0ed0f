// `evovox evaluate`: one robot file, scored on the box-pushing task (docs/model.md §5) in one or more
// environments; optionally recording the trajectory for the viewer, or a video of it. --config and
// --set choose the environments' and the task's keys, as for evolve (docs/evolve.md); the robot
// file brings its own body, materials and voxel size. A robot file of a run (RUN/best/<env>/) is
// scored under the run's RUN/config.toml unless --config or --scenario says otherwise, so that it
// gets the fitness the run recorded (docs/task.md, "Re-scoring a run's robot").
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
#include "experiment/run_config_of.h"
#include "report/trajectory_file.h"
#include "report/video.h"
#include "task/box_layout.h"
#include "task/evaluate.h"
#include "task/scenario_toml.h"
#include "task/trajectory.h"

namespace evovox::app {

namespace {

struct EvaluateOptions {
  std::string robot_path;
  std::vector<std::string> envs;
  std::optional<double> duration;
  std::string scenario;  // --scenario; "" for none: the run's config or the paper's task
  bool json = false;
  std::string record_path;
  double frame_rate = task::kDefaultFrameRate;
  std::string video_path;
  double video_fps = 30.0;
  std::string video_size = "640x480";
  std::string camera = report::kVideoCameraNames.name(report::VideoCamera::Fixed);
  task::WorkLimits limits;
  ConfigOptions config;
};

std::string scenario_of(const EvaluateOptions& o) { return o.scenario.empty() ? "paper" : o.scenario; }

// The config file the evaluation reads: --config, else (with no --scenario) the run's config
// beside a robot file of a run, else none.
std::string settings_file(const EvaluateOptions& o) {
  if (!o.config.config.empty() || !o.scenario.empty()) return o.config.config;
  return experiment::run_config_of(o.robot_path);
}

// "settings: ..." as printed before the results: where the environments' and the task's keys came from.
std::string settings_line(const EvaluateOptions& o) {
  const std::string file = settings_file(o);
  std::string line = "settings: ";
  if (file.empty()) line += "scenario " + scenario_of(o) + " (docs/task.md), docs/model.md's environments";
  else if (o.config.config.empty()) line += file + " (the run's config, found from the robot file's folder)";
  else line += file + " (--config) over scenario " + scenario_of(o);
  for (const std::string& set : o.config.sets) line += ", --set " + set;
  if (o.duration) line += ", --duration " + format_double(*o.duration);
  return line;
}

// No box of `config` in the robot's design space, named by the scenario.
void check_boxes(const EvaluateOptions& o, const develop::Robot& robot, const task::TaskConfig& config) {
  const auto& d = robot.design_space;
  const std::vector<std::string> built_in = task::scenario_names();
  const bool named = std::find(built_in.begin(), built_in.end(), scenario_of(o)) != built_in.end();
  const std::string scenario = named ? "scenario " + scenario_of(o) : o.scenario;
  task::check_boxes_clear(config, d, scenario + ": ",
                          "the design space [" + std::to_string(d[0]) + ", " + std::to_string(d[1]) + ", " +
                              std::to_string(d[2]) + "] of " + o.robot_path);
}

// The environments and the task: --scenario's task, then --config (or the run's config) and --set
// over it key by key.
// The scenario's boxes are checked against the robot's design space first, so that a box in it
// is named by the scenario and the robot rather than by the config's develop.design_size.
experiment::ExperimentConfig evaluate_config(const EvaluateOptions& o, const develop::Robot& robot) {
  experiment::ExperimentConfig base;
  base.task = task::load_scenario(scenario_of(o));
  check_boxes(o, robot, base.task);
  ConfigOptions options = o.config;
  options.config = settings_file(o);
  experiment::ExperimentConfig config = load_config(options, {}, base);
  check_sets_used(o.config, {"environment.", "task."}, "evaluate",
                  "the robot file brings its body and materials; grow another with evovox develop --set");
  return config;
}

report::VideoOptions video_options(const EvaluateOptions& o) {
  report::VideoOptions v;
  v.fps = o.video_fps;
  v.camera = report::kVideoCameraNames.parse(o.camera, "--camera");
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

// Everything that can be refused before the simulation (docs/reliability.md): the outputs, a box
// in the robot's design space, the scene, and work past --max-steps or --max-memory. The scene's
// checks name the robot "robot"; here its file is known.
void check_before_work(const EvaluateOptions& o, const develop::Robot& robot, const task::TaskConfig& config,
                       const physics::Environment& env) {
  if (!o.record_path.empty()) io::check_output_path(o.record_path, "--record");
  if (!o.video_path.empty()) io::check_output_path(o.video_path, "--video");
  io::check_distinct_outputs({{"--record", o.record_path}, {"--video", o.video_path}});
  check_boxes(o, robot, config);
  try {
    task::check_evaluation(robot, env, config, o.limits, o.robot_path);
  } catch (const InputError& e) {
    const std::string m = e.what();
    throw InputError(m.rfind("robot: ", 0) == 0 ? o.robot_path + ": " + m.substr(7) : m);
  }
  if (!o.record_path.empty()) task::check_samples(config.duration, o.frame_rate, o.limits, "--frame-rate");
  if (!o.video_path.empty()) task::check_samples(config.duration, o.video_fps, o.limits, "--video-fps");
}

// What the video's "fitness so far" is computed from: the scene's voxel masses in the engine's
// order (the recording's), the fitness unit and the scored box, as the evaluation scores them.
report::VideoFitness video_fitness(const develop::Robot& robot, const physics::Environment& env,
                                   const task::TaskConfig& config) {
  report::VideoFitness f;
  f.voxel_mass = task::compile_task(task::build_scene(robot, env, config)).model.mass;
  f.unit = config.fitness_unit == task::FitnessUnit::Voxels ? robot.voxel_size : 1.0;
  f.scored_box = config.scored_box;
  return f;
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
  for (const std::string& name : o.envs) envs.push_back(experiment::config_environment(setup, name, "--env"));
  for (const physics::Environment& env : envs) check_before_work(o, robot, config, env);

  if (!o.json) {
    std::printf("robot: %s (%zu voxels, body hash %s)\n", o.robot_path.c_str(), robot.cells.size(),
                hex64(develop::body_hash(robot.cells)).c_str());
    std::printf("%s\n", settings_line(o).c_str());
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
    vo.fitness = video_fitness(robot, envs.front(), config);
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
  cmd->add_option("--env", options->envs,
                  "environment: a preset (" + join_or(physics::preset_names()) +
                      ") or, with --config, one of its [environment.NAME]; ground,water: each in turn")
      ->required()
      ->delimiter(',');
  cmd->add_option("--duration", options->duration, "simulated seconds (default: the scenario's, 10 s)");
  cmd->add_option("--scenario", options->scenario,
                  "scenario: paper (default), multi-target (the paper's Fig. 12) or a .toml file; given, a run's "
                  "robot file is not scored under its run's config");
  cmd->add_flag("--json", options->json, "print one JSON object per environment");
  cmd->add_option("--record", options->record_path, "write the trajectory of every voxel (JSON, for the viewer)");
  cmd->add_option("--frame-rate", options->frame_rate, "frames per simulated second in --record (default 60)")
      ->check(finite_positive());
  cmd->add_option("--video", options->video_path,
                  "write a video of the run (H.264 via ffmpeg; e.g. out.mp4): the deformed robot, box and floor, "
                  "with the environment, the time, the fitness so far and a material key on each frame");
  cmd->add_option("--video-fps", options->video_fps, "video frames per simulated second (default 30)")
      ->check(finite_positive());
  cmd->add_option("--video-size", options->video_size, "video size WIDTHxHEIGHT, even numbers (default 640x480)");
  cmd->add_option("--camera", options->camera,
                  "the video's camera: fixed (default; framing the whole path of robot and box) or follow (the robot)")
      ->check(CLI::IsMember(report::kVideoCameraNames.list()));
  add_config_options(cmd, options->config,
                     "experiment file (TOML) whose [environment.*] and [task] keys are used (over --scenario's "
                     "task); default: for a robot file of a run (RUN/best/ENV/), RUN/config.toml, else "
                     "docs/model.md's values");
  run_simulating_command(cmd, options, run_evaluate);
}

}  // namespace evovox::app
