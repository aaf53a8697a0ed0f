#include "report/recordings.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "experiment/config.h"
#include "base/error.h"
#include "exec/thread_pool.h"
#include "io/robot_json.h"
#include "task/scenario_toml.h"
#include "task/trajectory.h"
#include "task/work_limits.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

constexpr double kPaperDuration = 10.0;  // s, docs/model.md §5: the length the multi-target schedule is made for

physics::Environment environment_of(const experiment::ExperimentConfig& c, const std::string& env,
                                    const std::string& source) {
  return experiment::config_environment(c, env, source);
}

}  // namespace

std::vector<BestRobot> final_best_robots(const Results& results) {
  std::vector<BestRobot> out;
  for (const std::string& condition : results.conditions) {
    std::vector<std::string> envs;
    for (const RunData& run : results.runs)
      if (run.condition == condition)
        for (const std::string& e : run.envs)
          if (std::find(envs.begin(), envs.end(), e) == envs.end()) envs.push_back(e);
    for (const std::string& env : envs) {
      bool found = false;
      BestRobot best;
      for (const RunData& run : results.runs) {
        const int e = run.env_index(env);
        if (run.condition != condition || e < 0 || run.rows.empty()) continue;
        const double fitness = run.rows.back().env[e].best;
        if (!std::isfinite(fitness) || (found && !(fitness > best.fitness))) continue;
        const std::string path = best_robot_path(run, env, run.rows.back().generation);
        if (path.empty()) continue;
        found = true;
        best = {condition, env, run.index, run.path, run.rows.back().generation, fitness, path};
      }
      if (found) out.push_back(best);
    }
  }
  return out;
}

RunTask run_task(const Results& results, const std::string& run_dir, const std::string& env) {
  for (const fs::path& p : {fs::path(run_dir) / "config.toml", fs::path(results.dir) / "config.toml"}) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) continue;
    const experiment::ExperimentConfig c = experiment::load_experiment(p.string());
    return {environment_of(c, env, p.string()), c.task, p.string()};
  }
  return {environment_of(experiment::ExperimentConfig(), env, results.dir), task::TaskConfig(), "defaults"};
}

task::TaskConfig multi_target_task(const task::TaskConfig& run, double duration) {
  const task::TaskConfig scenario = task::load_scenario("multi-target");
  task::TaskConfig c = run;  // the run's engine settings, box size and material, sensing interval
  c.boxes = scenario.boxes;
  c.scored_box = scenario.scored_box;
  const double scale = duration / scenario.duration;
  c.duration = duration;
  c.targets = scenario.targets;
  for (task::TargetEntry& e : c.targets) e.t_start *= scale;
  task::validate(c, "multi-target test");
  return c;
}

double default_multi_target_duration(const task::TaskConfig& run) {
  return task::load_scenario("multi-target").duration * run.duration / kPaperDuration;
}

std::vector<double> Recording::density() const {
  std::vector<double> d;
  for (const develop::RobotMaterial& m : robot.palette) d.push_back(m.density);
  d.push_back(task.box_material.density);
  return d;
}

namespace {

Recording best_recording(const Results& results, const BestRobot& b) {
  Recording r;
  r.name = b.condition + "_" + b.env;
  r.title = "condition " + b.condition + ", " + b.env + " (run " + std::to_string(b.run) + ", generation " +
            std::to_string(b.generation) + ")";
  r.best = b;
  r.robot = io::read_robot(b.robot_path);
  const RunTask t = run_task(results, b.run_dir, b.env);
  r.env = t.env;
  r.task = t.task;
  r.config_source = t.source;
  return r;
}

// Fig. 10: the robot of the first recording of condition both, recorded in the environments of
// the condition's other recordings too, with its run's settings for each.
void add_same_robot(const Results& results, std::vector<Recording>& plan) {
  std::vector<Recording> added;
  const Recording* first = nullptr;
  const std::string shown = multi_objective_condition(plan);
  for (const Recording& r : plan) {
    if (r.best.condition != shown) continue;
    if (!first) {
      first = &r;
      continue;
    }
    Recording s = *first;
    const std::string env = r.env.name;
    const RunTask t = run_task(results, s.best.run_dir, env);
    s.env = t.env;
    s.task = t.task;
    s.config_source = t.source;
    s.name = first->name + "_in_" + env;
    s.title = "condition " + s.best.condition + ", the final best " + s.best.env + " robot (run " +
              std::to_string(s.best.run) + ", generation " + std::to_string(s.best.generation) + ") in " + env;
    s.same_robot = true;
    added.push_back(std::move(s));
  }
  for (Recording& s : added) plan.push_back(std::move(s));
}

// Fig. 12 in `env`: the multi-target test of the best recording there of the condition named
// `env` (the single-objective one), else of condition both, else of the first other condition
// that has one; none if none has.
void add_multi_target(const Results& results, std::vector<Recording>& plan, const std::string& env,
                      double duration_option) {
  std::vector<std::string> conditions = {env, kMultiObjectiveCondition};
  conditions.insert(conditions.end(), results.conditions.begin(), results.conditions.end());
  for (const std::string& condition : conditions) {
    const auto it = std::find_if(plan.begin(), plan.end(), [&](const Recording& r) {
      return !r.multi_target && !r.same_robot && r.best.condition == condition && r.best.env == env;
    });
    if (it == plan.end()) continue;
    Recording m = *it;
    const double duration = duration_option > 0 ? duration_option : default_multi_target_duration(it->task);
    m.task = multi_target_task(it->task, duration);
    m.name = "multi_target_" + env;
    m.title = "multi-target test, best " + env + " robot of condition " + m.best.condition + " (run " +
              std::to_string(m.best.run) + ", generation " + std::to_string(m.best.generation) + ")";
    m.multi_target = true;
    // Enough frames for the paths and the replay, but a bounded file: at most about 300.
    m.frame_rate = std::min(15.0, 300.0 / duration);
    plan.push_back(std::move(m));
    return;
  }
}

}  // namespace

std::string multi_objective_condition(const std::vector<Recording>& plan) {
  std::vector<std::string> order;
  std::map<std::string, int> envs;  // recordings of the final best robots per condition
  for (const Recording& r : plan) {
    if (r.multi_target || r.same_robot) continue;
    if (envs[r.best.condition]++ == 0) order.push_back(r.best.condition);
  }
  if (envs[kMultiObjectiveCondition] > 1) return kMultiObjectiveCondition;
  for (const std::string& c : order)
    if (envs[c] > 1) return c;
  return "";
}

std::vector<Recording> plan_recordings(const Results& results, const RecordingOptions& options) {
  std::vector<Recording> plan;
  for (const BestRobot& b : final_best_robots(results)) plan.push_back(best_recording(results, b));
  add_same_robot(results, plan);
  if (options.multi_target_duration == 0.0) return plan;
  for (const std::string& env : results.environments())
    add_multi_target(results, plan, env, options.multi_target_duration);
  return plan;
}

std::string frame_heading(const Recording& r) {
  if (r.multi_target) return "multi-target, best " + r.best.env + " robot of " + r.best.condition;
  if (r.same_robot) return r.best.condition + ", the best " + r.best.env + " robot";
  return r.best.condition;
}

std::vector<std::size_t> same_robot_recordings(const std::vector<Recording>& plan) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Recording& r = plan[i];
    if (r.same_robot || (out.empty() && !r.multi_target && r.best.condition == multi_objective_condition(plan)))
      out.push_back(i);
  }
  if (out.size() < 2) out.clear();
  return out;
}

std::vector<task::EvaluationResult> record(const std::vector<Recording>& plan, const std::string& dir, int threads) {
  std::vector<task::EvaluationResult> results(plan.size());
  for (const Recording& r : plan)  // every one before any work (docs/reliability.md, "Limits")
    task::check_evaluation(r.robot, r.env, r.task, task::WorkLimits{}, "recording " + r.name);
  if (threads <= 0) threads = exec::hardware_threads();
  // The longest first, so that the multi-target test does not start last.
  std::vector<std::size_t> order(plan.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plan[a].task.duration > plan[b].task.duration; });
  // A failure is the first recording's in `order` whatever the thread count (exec::ThreadPool::run).
  exec::ThreadPool pool(std::max(1, std::min<int>(threads, static_cast<int>(plan.size()))));
  pool.run(order.size(), [&](std::size_t k) {
    const Recording& r = plan[order[k]];
    results[order[k]] =
        task::evaluate_and_record(r.robot, r.env, r.task, (fs::path(dir) / (r.name + ".json")).string(), r.frame_rate);
  });
  return results;
}

}  // namespace evovox::report
