// evovox bench: single-threaded throughput of the standard scenes. It quotes no other program's
// figure: a ratio against Voxelyze is measured side by side (bench/results.md says how).
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bench_scenes.h"
#include "checks.h"
#include "commands.h"
#include "develop/body.h"
#include "develop/grow.h"
#include "develop/random_robot.h"
#include "physics/environment.h"
#include "task/evaluate.h"
#include "physics/model.h"
#include "physics/step.h"

namespace evovox::app {
namespace {

struct BenchOptions {
  double seconds = 1.0;  // simulated seconds per repetition
  int repeats = 3;
  double paper_seconds = 10.0;  // simulated seconds of the paper evaluation; 0 skips it
  task::WorkLimits limits;
};

struct BenchResult {
  double best = 0, median = 0;  // voxel-steps per second
  long steps = 0;
  bool diverged = false;
};

BenchResult time_scene(const physics::SceneDef& scene, const BenchOptions& opt) {
  const physics::Model model = physics::compile_model(scene);
  std::vector<double> rates;
  BenchResult r;
  for (int k = 0; k < opt.repeats; ++k) {
    physics::State st = physics::make_state(model);
    const auto start = std::chrono::steady_clock::now();
    r.diverged = !physics::run_until(model, st, opt.seconds) || r.diverged;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rates.push_back(static_cast<double>(st.step) * model.n_voxels / wall);
    r.steps = st.step;
  }
  std::sort(rates.begin(), rates.end());
  r.best = rates.back();
  r.median = rates[rates.size() / 2];
  return r;
}

// One paper evaluation (docs/model.md §5): the developed robot of seed 77 (114 voxels, the first valid
// genome of that seed's stream) pushing the box, on the ground and in water.
develop::Robot paper_robot() {
  develop::Grower grower;
  Rng rng(77);
  const develop::RandomRobot grown = develop::grow_random_valid(rng, grower);
  return develop::make_robot(grown.growth.body, &grown.genome);
}

void paper_evaluation(const develop::Robot& robot, double seconds) {
  task::TaskConfig cfg;
  cfg.duration = seconds;
  std::printf("\none paper evaluation: seed-77 robot (%zu voxels) + box, %.1f simulated s\n", robot.cells.size(),
              seconds);
  for (const char* env : {"ground", "water"}) {
    const task::EvaluationResult r = task::evaluate(robot, physics::environment_preset(env), cfg);
    std::printf("  %-7s %8.2f s wall (%ld steps, fitness %.4f%s)\n", env, r.wall_s, r.steps, r.fitness,
                r.diverged ? ", diverged" : "");
  }
}

// Heap bytes of the compiled Model and of a State of an n^3 cube, measured by glibc's allocator
// (what the engine really holds, vector slack included; the scene description is not counted).
void engine_memory(int n) {
  const physics::SceneDef scene = cube_scene(n);
  // uordblks: the arena in use; hblkhd: blocks above the mmap threshold (128 KiB), which it omits.
  const auto in_use = [] {
    const struct mallinfo2 mi = mallinfo2();
    return static_cast<double>(mi.uordblks + mi.hblkhd);
  };
  const double before = in_use();
  const auto model = std::make_unique<physics::Model>(physics::compile_model(scene));
  const double with_model = in_use();
  const auto state = std::make_unique<physics::State>(physics::make_state(*model));
  const double with_state = in_use();
  const double model_b = with_model - before, state_b = with_state - with_model;
  if (model_b <= 0 || state_b <= 0) {  // e.g. AddressSanitizer, whose allocator mallinfo2 does not see
    std::printf("\nengine memory: not measurable in this build (its allocator does not report to mallinfo2)\n");
    return;
  }
  std::printf(
      "\nengine memory, a %d^3 cube (%d voxels, %d links): Model %.0f KiB, State %.0f KiB, "
      "%.0f bytes per voxel\n",
      n, model->n_voxels, model->n_links(), model_b / 1024, state_b / 1024, (model_b + state_b) / model->n_voxels);
}

void run_bench(const BenchOptions& opt) {
  struct Named {
    const char* name;
    physics::SceneDef scene;
  };
  const Named scenes[] = {{"blob110", blob110_scene()},
                          {"blob110-ground", blob110_in("ground")},
                          {"blob110-water", blob110_in("water")},
                          {"cube10", cube_scene(10)}};
  // Every run checked before the first (docs/reliability.md, "Limits").
  for (const auto& s : scenes) {
    task::WorkEstimate e;
    e.voxels = static_cast<double>(s.scene.voxels.size());
    e.duration = opt.seconds;
    e.dt = physics::compile_model(s.scene).dt;
    task::check_steps(e, opt.limits, std::string("bench: ") + s.name);
  }
  const develop::Robot robot = paper_robot();
  task::TaskConfig paper;
  paper.duration = opt.paper_seconds;
  for (const char* env : {"ground", "water"})
    if (opt.paper_seconds > 0)
      task::check_evaluation(robot, physics::environment_preset(env), paper, opt.limits, "bench: the paper evaluation");
  std::printf("%-14s %8s %10s %14s %14s\n", "scene", "voxels", "steps", "best Mvox-st/s", "median");
  double ground = 0, water = 0;  // best rates of blob110 in the two presets
  for (const auto& s : scenes) {
    const BenchResult r = time_scene(s.scene, opt);
    std::printf("%-14s %8zu %10ld %14.2f %14.2f%s\n", s.name, s.scene.voxels.size(), r.steps, r.best / 1e6,
                r.median / 1e6, r.diverged ? "  (diverged!)" : "");
    if (std::string_view(s.name) == "blob110-ground") ground = r.best;
    if (std::string_view(s.name) == "blob110-water") water = r.best;
  }
  std::printf("blob110 in water vs on ground: %+.1f %% time per voxel-step\n", (ground / water - 1) * 100);
  std::printf(
      "(one thread, %.2f simulated s per repetition, best of %d; against Voxelyze: measure side by side, "
      "bench/results.md)\n",
      opt.seconds, opt.repeats);
  engine_memory(11);
  if (opt.paper_seconds > 0) paper_evaluation(robot, opt.paper_seconds);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the standard scenes on one thread");
  cmd->add_option("--seconds", opt->seconds, "Simulated seconds per repetition")->check(finite_positive());
  cmd->add_option("--repeats", opt->repeats, "Repetitions per scene (the best is reported)")->check(CLI::Range(1, 100));
  cmd->add_option("--paper-seconds", opt->paper_seconds,
                  "Simulated seconds of the paper evaluation (robot + box, ground and water); 0 skips it")
      ->check(finite_non_negative());
  add_work_limits(cmd, opt->limits);
  cmd->callback([opt] { run_bench(*opt); });
}

}  // namespace evovox::app
