// One time step of the engine, and running a simulation for a while.
#pragma once
#include "model.h"
#include "state.h"

namespace evovox::physics {

// Advances st by m.dt. Returns false (and leaves st.divergence filled) once diverged; a
// diverged state is never stepped again.
bool step(const Model& m, State& st);

// Steps until st.t >= t_end or divergence. Returns false if diverged.
bool run_until(const Model& m, State& st, double t_end);

}  // namespace evovox::physics
