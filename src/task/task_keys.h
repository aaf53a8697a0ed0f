// The task's config keys, each declared once (base/keys.h): those of a scenario file and of an
// experiment's [task] section (docs/task.md lists them), and the keys of an environment
// ([environment.ground], [environment.water] in an experiment). Reading, writing, checking and
// the evaluation cache hash all go through these tables.
#pragma once
#include <string>

#include "base/keys.h"
#include "physics/environment.h"
#include "task/scenario.h"

namespace evovox::task {

// Names relative to the scenario file's top level: "duration", "box.size", "physics.dt_frac", ...
const KeyTable<TaskConfig>& task_keys();
// Names relative to an environment's section: "fluid_density", "drag_mode", ...
const KeyTable<physics::Environment>& environment_keys();

}  // namespace evovox::task
