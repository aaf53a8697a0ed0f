// Thermal actuation: T = offset + A sin(2 pi t / P + phase); rest size b = s (1 + CTE T).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "stages.h"

namespace evovox::physics {

void stage_actuation(const Model& m, State& st) {
  const Settings& cfg = m.settings;
  const double wt = 2.0 * std::numbers::pi * st.t / cfg.temp_period;
  // sin(wt + phase) = sin(wt) cos(phase) + cos(wt) sin(phase): two sines per step, not per voxel.
  const double sin_wt = std::sin(wt), cos_wt = std::cos(wt);
  for (int i = 0; i < m.n_voxels; ++i) {
    double temp = cfg.temp_offset + m.amplitude[i] * (sin_wt * st.phase_cos[i] + cos_wt * st.phase_sin[i]);
    if (!cfg.expansion) temp = std::min(temp, 0.0);
    st.temperature[i] = temp;
    st.rest_size[i] = m.s * (1.0 + m.cte[i] * temp);
  }
}

}  // namespace evovox::physics
