// Fluid forces (MODEL.md 2.7): buoyancy and face drag. Costs nothing when the fluid is off.
#include "stages.h"

namespace evovox::physics {

void stage_fluid(const Model& m, State& st) {
  if (!m.settings.fluid.enabled) return;
  (void)st;  // the water issue fills this stage
}

}  // namespace evovox::physics
