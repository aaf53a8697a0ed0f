// One time step of the engine, and running a simulation for a while.
#pragma once
#include <array>

#include "model.h"
#include "state.h"

namespace evovox::physics {

// The stages of a step, in order (docs/engine.md, "The step"), listed once: step() calls them,
// step_timed() times them and stage_name() names them. X(name) stands for stage_<name>.
#define EVOVOX_STAGES(X) X(actuation) X(links) X(fluid) X(collisions) X(voxels)
#define EVOVOX_COUNT_STAGE(name) +1
inline constexpr int kStageCount = 0 EVOVOX_STAGES(EVOVOX_COUNT_STAGE);
#undef EVOVOX_COUNT_STAGE
const char* stage_name(int stage);  // "actuation", "links", ...

// Advances st by m.dt. Returns false (and leaves st.divergence filled) once diverged; a
// diverged state is never stepped again.
bool step(const Model& m, State& st);

// step(), with each stage's wall time in nanoseconds written into stage_ns (for `evovox simulate
// --stages`; step() itself has no timers). The same results as step().
using StageTimes = std::array<double, kStageCount>;
bool step_timed(const Model& m, State& st, StageTimes& stage_ns);

// Steps until st.t >= t_end or divergence. Returns false if diverged. Throws Cancelled when
// asked to (base/cancel.h), checked every kCancelCheckSteps steps.
bool run_until(const Model& m, State& st, double t_end);

}  // namespace evovox::physics
