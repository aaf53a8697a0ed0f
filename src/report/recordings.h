// The evaluations that `evovox report` records itself: the final best robot of each condition in
// each of its environments, re-evaluated with its run's task settings; the final best robot of
// condition both by its first objective also in its other environments (the paper's Fig. 10: one
// robot in both); and the paper's multi-target test (Fig. 12) of the final best robot of each
// environment. Their trajectory files feed the 3D replay, the top-view path figures (paths.h) and
// the frame renders (frame_render.h).
#pragma once
#include <string>
#include <vector>

#include "develop/robot.h"
#include "experiment/condition.h"
#include "physics/environment.h"
#include "report/results_reader.h"
#include "task/evaluate.h"
#include "task/scenario.h"

namespace evovox::report {

// The final best robot of a condition in one environment: from the run with the highest final
// best fitness there among the runs that have the robot file (ties: the lower run index).
struct BestRobot {
  std::string condition, env;
  int run = 0;  // NNN of run-NNN
  std::string run_dir;
  int generation = 0;  // the run's last generation
  double fitness = 0.0;
  std::string robot_path;  // best/<env>/gen-NNNN.json (or the latest earlier one)
};
// Conditions in the order of `results`, environments in each condition's objective order.
std::vector<BestRobot> final_best_robots(const Results& results);

// The run's task settings: the `[task]` and `[environment.<env>]` of the run's resolved
// config.toml, else of DIR/config.toml (experiment::load_experiment), else the paper's defaults.
struct RunTask {
  physics::Environment env;
  task::TaskConfig task;
  std::string source;  // the config file read, or "defaults"
};
RunTask run_task(const Results& results, const std::string& run_dir, const std::string& env);

// The multi-target scenario (task::load_scenario("multi-target")) with the run's engine and box
// settings, its target schedule and length scaled to `duration` simulated seconds.
task::TaskConfig multi_target_task(const task::TaskConfig& run_task, double duration);
// The default length of the multi-target test: the scenario's 90 s × the run's duration / 10 s
// (the paper's), so a run evolved on shorter evaluations gets a schedule in the same proportion.
double default_multi_target_duration(const task::TaskConfig& run_task);

struct Recording {
  // File stem: "<condition>_<env>"; "<condition>_<best env>_in_<env>" (same_robot);
  // "multi_target_<env>".
  std::string name;
  std::string title;  // for captions and menus
  BestRobot best;     // the robot, chosen by its fitness in best.env
  develop::Robot robot;
  physics::Environment env;  // where it is recorded
  task::TaskConfig task;
  double frame_rate = 60.0;
  std::string config_source;
  bool multi_target = false;
  bool same_robot = false;              // Fig. 10: recorded in an environment other than best.env
  std::vector<double> density() const;  // per palette entry of the trajectory: robot's, then the boxes'
};

struct RecordingOptions {
  // Simulated seconds of the multi-target test: < 0: default_multi_target_duration; 0: none.
  double multi_target_duration = -1.0;
};
// The condition whose robots are evolved in every environment: the paper's "both".
inline const std::string kMultiObjectiveCondition = experiment::kBothCondition;
// The condition Fig. 10 shows: "both" where it has recordings in two environments, else the first
// condition that has ("" if none).
std::string multi_objective_condition(const std::vector<Recording>& plan);

// One recording per final best robot; the final best robot of condition both in its first
// environment (ground) recorded in each of its other ones (same_robot); and, per environment,
// the multi-target test of the final best robot there of the condition named like the environment
// (else of both). Reads every robot and config first (InputError naming the file); simulates
// nothing.
std::vector<Recording> plan_recordings(const Results& results, const RecordingOptions& options = {});

// The heading of a recording's frames, told apart from every other recording's of the same
// environment: the condition, and which robot where that is not the condition's best there
// ("both, the best ground robot"; "multi-target, best water robot of water").
std::string frame_heading(const Recording& recording);

// Fig. 10's recordings, one per environment: the first of condition both, then its same_robot
// recordings; empty if there are fewer than two.
std::vector<std::size_t> same_robot_recordings(const std::vector<Recording>& plan);

// Evaluates each recording with task::evaluate_and_record into dir/<name>.json, on up to
// `threads` threads (0: the hardware's). Results in the order of `plan`.
std::vector<task::EvaluationResult> record(const std::vector<Recording>& plan, const std::string& dir, int threads = 0);

}  // namespace evovox::report
