// Thermal actuation: T = offset + A sin(2 pi t / P + phase); rest size b = s (1 + CTE T).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "stages.h"

namespace evovox::physics {

void stage_actuation(const Model &m, State &st) {
  const Settings &cfg = m.settings;
  const double wt = 2.0 * std::numbers::pi * st.t / cfg.temp_period;
  // sin(wt + phase) = sin(wt) cos(phase) + cos(wt) sin(phase): two sines per step, not per voxel.
  const double sin_wt = std::sin(wt), cos_wt = std::cos(wt);
  const double cap = cfg.expansion ? HUGE_VAL : 0.0;  // without expansion, only contraction
  // Raw pointers and ivdep: the output arrays never overlap the inputs, so the loop vectorises.
  const double *__restrict amplitude = m.amplitude.data(), *__restrict cte = m.cte.data();
  const double *__restrict phase_cos = st.phase_cos.data(), *__restrict phase_sin = st.phase_sin.data();
  double *__restrict temperature = st.temperature.data(), *__restrict rest_size = st.rest_size.data();
  const double offset = cfg.temp_offset, s = m.s;
#pragma GCC ivdep
  for (int i = 0; i < m.n_voxels; ++i) {
    const double temp = std::min(offset + amplitude[i] * (sin_wt * phase_cos[i] + cos_wt * phase_sin[i]), cap);
    temperature[i] = temp;
    rest_size[i] = s * (1.0 + cte[i] * temp);
  }
}

}  // namespace evovox::physics
