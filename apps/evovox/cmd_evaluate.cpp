// `evovox evaluate`: one robot file, scored on the box-pushing task (MODEL.md §5) in one or more
// environments; optionally recording the trajectory for the viewer.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "io/error.h"
#include "io/robot_json.h"
#include "physics/environment.h"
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
};

physics::Environment environment(const std::string& name) {
  try {
    return physics::environment_preset(name);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(std::string("--env: ") + e.what());
  }
}

void run_evaluate(const EvaluateOptions& o) {
  const io::Robot robot = io::read_robot(o.robot_path);
  task::TaskConfig config = task::load_scenario(o.scenario);
  if (o.duration) {
    config.duration = *o.duration;
    task::validate(config, "--duration");
  }
  if (!o.record_path.empty() && o.envs.size() != 1)
    throw io::InputError("--record: give exactly one --env (one trajectory per file)");
  std::vector<physics::Environment> envs;
  for (const std::string& name : o.envs) envs.push_back(environment(name));

  if (!o.json) {
    std::printf("robot: %s (%zu voxels, body hash %s)\n", o.robot_path.c_str(), robot.cells.size(),
                io::hash_hex(io::body_hash(robot.cells)).c_str());
  }
  for (const physics::Environment& env : envs) {
    const task::EvaluationResult r =
        o.record_path.empty() ? task::evaluate(robot, env, config)
                              : task::evaluate_and_record(robot, env, config, o.record_path, o.frame_rate);
    std::printf("%s\n", o.json ? task::result_json(r).c_str() : task::result_text(r).c_str());
    std::fflush(stdout);
  }
  if (!o.record_path.empty() && !o.json) std::printf("wrote %s\n", o.record_path.c_str());
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Score a robot file on the box-pushing task (MODEL.md §5): f = (1 + D_box) / (1 + D_robot)");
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
  cmd->callback([options] { run_evaluate(*options); });
}

}  // namespace evovox::app
