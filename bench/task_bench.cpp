// One evaluation of the paper's task (docs/model.md §5): a ~110-voxel developed robot and the box,
// 10 s of simulated time, on the ground and in water (the number the paper's Fig. 5 robots cost).
#include <benchmark/benchmark.h>

#include <string>

#include "develop/body.h"
#include "develop/grow.h"
#include "develop/random_robot.h"
#include "physics/environment.h"
#include "task/evaluate.h"
#include "task/scene.h"

namespace {

using namespace evovox;

// The first genome of seed 77 grows 114 voxels (14 hard muscle, 38 soft muscle, 34 bone, 28 fat),
// close to the paper's best ground robots (about 110 voxels, Fig. 5).
develop::Robot paper_sized_robot() {
  Rng rng(77);
  develop::Grower grower;
  const develop::RandomRobot r = develop::grow_random_valid(rng, grower);
  return develop::make_robot(r.growth.body, &r.genome);
}

void BM_PaperEvaluation(benchmark::State& state, const std::string& env_name) {
  const develop::Robot robot = paper_sized_robot();
  const physics::Environment env = physics::environment_preset(env_name);
  const task::TaskConfig config;  // the paper's: 10 s, one box 15 voxels out
  task::EvaluationResult r;
  for (auto _ : state) {
    r = task::evaluate(robot, env, config);
    benchmark::DoNotOptimize(r.fitness);
  }
  state.counters["robot_voxels"] = r.voxels;
  state.counters["scene_voxels"] = r.scene_voxels;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["fitness"] = r.fitness;
  state.counters["voxel_steps/s"] =
      benchmark::Counter(static_cast<double>(r.steps) * r.scene_voxels, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_PaperEvaluation, ground, std::string("ground"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PaperEvaluation, water, std::string("water"))->Unit(benchmark::kSecond)->Iterations(1);

// The sensing update alone: the phases of the same robot's muscles toward the box (what runs every
// 1 ms of simulated time, about every 67 steps).
void BM_PhaseUpdate(benchmark::State& state) {
  const develop::Robot robot = paper_sized_robot();
  task::TaskConfig config;
  const task::TaskModel t = task::compile_task(task::build_scene(robot, physics::environment_preset("ground"), config));
  physics::State st = physics::make_state(t.model);
  const physics::Vec3 target = task::centre_of(t.model, st, t.box_voxels[0]);
  for (auto _ : state) {
    task::update_phases(t.sensing, &target, st);
    benchmark::DoNotOptimize(st.phase_cos.data());
  }
  state.counters["sensing_voxels"] = static_cast<double>(t.sensing.voxel.size());
}
BENCHMARK(BM_PhaseUpdate);

}  // namespace
