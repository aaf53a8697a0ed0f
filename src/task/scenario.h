// The task's configuration (docs/model.md §3, §4.4, §5): the boxes, the target schedule, the sensing
// interval, the locomotion stage's length and the engine settings of an evaluation. Every default
// is written here, once; docs/task.md lists them. Reading a scenario file: scenario_toml.h.
//
// Positions are in the task frame: x and y in voxel lengths from the design-space centre column
// (x = y = 0), the floor under the lowest layer (docs/model.md §5).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/scene.h"

namespace evovox::task {

// The box material of docs/model.md §3: E 1e7, density 1100 [reading], friction 0.6 / 0.5, passive
// (CTE 0), Poisson 0; yellow, as the paper's Fig. 12 box.
physics::Material default_box_material();

struct BoxSpec {
  // Centre of the box's footprint in voxel lengths (task frame). The box is snapped to the lattice:
  // its lowest-x, lowest-y cell is round(centre - (size - 1) / 2); the box rests on the floor.
  std::array<double, 2> centre = {15.0, 0.0};
  friend bool operator==(const BoxSpec&, const BoxSpec&) = default;
};

// From t_start on (simulated seconds), the target is box `box` (an index into TaskConfig::boxes;
// -1: no target). Before the first entry there is no target.
struct TargetEntry {
  double t_start = 0.0;
  int box = 0;
  friend bool operator==(const TargetEntry&, const TargetEntry&) = default;
};

// The unit of D_box and D_robot in the fitness (docs/model.md §5).
enum class FitnessUnit : int {
  Voxels,  // voxel lengths (default) [reading]
  Metres,  // SI metres: distances voxel_size times smaller, so f is closer to 1
};
inline constexpr NameTable<FitnessUnit, 2> kFitnessUnitNames{"fitness unit", {"voxels", "metres"}};

// The engine settings of the evaluation (docs/model.md §2–3: dt_frac, dampings, limits) are the
// physics::SolverSettings base, with the engine's defaults (physics/scene.h). The environment
// (medium, global damping) comes separately, as a physics::Environment.
struct TaskConfig : physics::SolverSettings {
  double duration = 10.0;  // s, the locomotion stage (docs/model.md §5)
  // s of simulated time between recomputations of the phases (docs/model.md §4.4); 0: every step.
  // A change of target recomputes them at once as well.
  double phase_update_interval = 0.001;

  std::array<int, 3> box_size = {3, 3, 3};  // voxels, every box
  physics::Material box_material = default_box_material();
  std::vector<BoxSpec> boxes = {BoxSpec{}};            // the paper's box, 15 voxels along +x
  std::vector<TargetEntry> targets = {TargetEntry{}};  // by t_start, non-decreasing
  // The box whose displacement and distance give the fitness: -1 = the target at the end of the
  // simulation (box 0 if there is none then) [reading: the paper scores its only box].
  int scored_box = -1;
  FitnessUnit fitness_unit = FitnessUnit::Voxels;  // D_box and D_robot in voxel lengths [reading]
};

// The paper's Fig. 12 scene: five boxes 15 voxels from the centre column, 72 degrees apart
// counter-clockwise from +x (snapped to the lattice); box 0 is the target for 10 s, then boxes
// 1..4 in turn for 20 s each (90 s in all) [reading: the paper does not give the positions].
TaskConfig multi_target_config();

// A built-in scenario by name: "paper" (the default TaskConfig) or "multi-target". Throws
// InputError for any other name, listing the known ones.
TaskConfig named_scenario(const std::string& name);
std::vector<std::string> scenario_names();

// Checks every value, through the keys of task/task_keys.h and across them; throws InputError
// naming `source`, the key (after `prefix`, e.g. "task.") and what was expected.
void validate(const TaskConfig& config, const std::string& source = "task config", const std::string& prefix = "");

// The target box at simulated time t (-1: none).
int target_at(const TaskConfig& config, double t);

}  // namespace evovox::task
