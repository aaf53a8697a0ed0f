// step(): the named stages in order (docs/model.md §2.8).
#include "step.h"

#include <chrono>

#include "base/cancel.h"
#include "stages.h"

namespace evovox::physics {

void report_divergence(State& st, DivergenceCause cause, int index, double value, double limit) {
  if (st.divergence.diverged()) return;
  st.divergence = {cause, st.step, st.t, index, value, limit};
}

const char* stage_name(int stage) {
#define EVOVOX_STAGE_NAME(name) #name,
  static const char* const names[kStageCount] = {EVOVOX_STAGES(EVOVOX_STAGE_NAME)};
#undef EVOVOX_STAGE_NAME
  return stage >= 0 && stage < kStageCount ? names[stage] : "?";
}

namespace {

bool end_step(const Model& m, State& st) {
  st.t += m.dt;
  ++st.step;
  return !st.divergence.diverged();
}

}  // namespace

bool step(const Model& m, State& st) {
  if (st.divergence.diverged()) return false;
#define EVOVOX_RUN_STAGE(name) stage_##name(m, st);
  EVOVOX_STAGES(EVOVOX_RUN_STAGE)
#undef EVOVOX_RUN_STAGE
  return end_step(m, st);
}

bool step_timed(const Model& m, State& st, StageTimes& stage_ns) {
  if (st.divergence.diverged()) return false;
  using Clock = std::chrono::steady_clock;
  int stage = 0;
  Clock::time_point start = Clock::now();
#define EVOVOX_TIME_STAGE(name)                                                        \
  {                                                                                    \
    stage_##name(m, st);                                                               \
    const Clock::time_point end = Clock::now();                                        \
    stage_ns[stage++] = std::chrono::duration<double, std::nano>(end - start).count(); \
    start = end;                                                                       \
  }
  EVOVOX_STAGES(EVOVOX_TIME_STAGE)
#undef EVOVOX_TIME_STAGE
  return end_step(m, st);
}

bool run_until(const Model& m, State& st, double t_end) {
  while (st.t < t_end) {
    if (!step(m, st)) return false;
    if (st.step % kCancelCheckSteps == 0) throw_if_cancelled();  // by the state's count: short calls too
  }
  return true;
}

}  // namespace evovox::physics
