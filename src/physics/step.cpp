// step(): the named stages in order (docs/model.md §2.8).
#include "step.h"

#include "stages.h"

namespace evovox::physics {

void report_divergence(State& st, DivergenceCause cause, int index, double value, double limit) {
  if (st.divergence.diverged()) return;
  st.divergence = {cause, st.step, st.t, index, value, limit};
}

bool step(const Model& m, State& st) {
  if (st.divergence.diverged()) return false;
  stage_actuation(m, st);
  stage_links(m, st);
  stage_clear_forces(m, st);
  stage_fluid(m, st);
  stage_collisions(m, st);
  stage_voxels(m, st);
  st.t += m.dt;
  ++st.step;
  return !st.divergence.diverged();
}

bool run_until(const Model& m, State& st, double t_end) {
  while (st.t < t_end)
    if (!step(m, st)) return false;
  return true;
}

}  // namespace evovox::physics
