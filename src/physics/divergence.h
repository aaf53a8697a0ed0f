// Why a simulation stopped (docs/engine.md, "The step"): the stages record a cause, the voxel or
// link, and the value that broke the limit; only to_string() formats them, after the run.
#pragma once
#include <string>

namespace evovox::physics {

// One member per check that stops a simulation.
enum class DivergenceCause {
  None,               // not diverged
  NonFiniteVoxel,     // a voxel's position or momentum is NaN or Inf (stage_voxels)
  Speed,              // a voxel is faster than Settings::max_speed (stage_voxels)
  Strain,             // a link's |axial strain| is above Settings::max_strain (stage_links)
  ContactCandidates,  // more contact candidates than the State holds (stage_collisions)
};

struct Divergence {
  DivergenceCause cause = DivergenceCause::None;
  long step = 0;  // the step and time at which it was found
  double t = 0.0;
  int index = -1;      // the voxel (NonFiniteVoxel, Speed, ContactCandidates) or link (Strain)
  double value = 0.0;  // what broke the limit: speed (m/s), strain
  double limit = 0.0;  // the limit: max_speed, max_strain, the candidate capacity
  bool diverged() const { return cause != DivergenceCause::None; }
};

// The reason, as result files write it (fitness "reason", checkpoints, simulate): e.g.
// "voxel 3 speed 130 m/s exceeds the limit 100 m/s"; empty for None.
std::string to_string(const Divergence& d);
// With the step and time: "simulation diverged at step 812 (t = 0.081200 s): voxel 3 speed ...", as
// `evovox simulate` and the Python module's Simulation (docs/python.md) report it.
std::string divergence_message(const Divergence& d);

}  // namespace evovox::physics
