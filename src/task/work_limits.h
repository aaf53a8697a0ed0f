// Work that can never finish or fit, refused before it starts (docs/reliability.md, "Limits"):
// the steps a simulation takes (duration / dt; a tiny DtFrac, density or a huge modulus makes dt
// ~1e-17 s) and the memory its engine needs (voxels x bytes per voxel), each against a limit that
// the commands take as --max-steps and --max-memory. The defaults refuse nothing the paper does:
// its 10 s evaluation of a ~1000-voxel robot is ~7e5 steps and well under 1 GiB.
#pragma once
#include <string>

#include "develop/robot.h"
#include "physics/environment.h"
#include "task/scenario.h"

namespace evovox::task {

struct WorkLimits {
  double max_steps = 1e9;
  double max_gib = 16.0;  // GiB of engine memory
};

struct WorkEstimate {
  double dt = 0.0;        // s
  double duration = 0.0;  // simulated s
  double voxels = 0.0;
  // A step that underflowed to 0 (DtFrac 1e-320, a modulus of 1.7e308) is endless work, not none.
  double steps() const { return duration > 0 ? duration / dt : 0.0; }
  double bytes() const;
};

// Engine memory per voxel, Model and State with links and vector slack (`evovox bench` measures
// it, "engine memory": 2082 bytes for an 11^3 cube), rounded up for the scene description and the
// compile's buffers.
inline constexpr double kBytesPerVoxel = 3072.0;

// The smallest step any scene of these materials can get (docs/model.md §2.8): the stiffest
// modulus over the lightest voxel, an upper bound on the steps of every body built from them.
double smallest_dt(double max_youngs_modulus, double min_density, double voxel_size, double dt_frac);

// Throws InputError "`what`: would take ... steps ..., beyond the limit of ... (--max-steps)";
// every loop over steps is checked by it, with its dt known, before it starts.
void check_steps(const WorkEstimate& estimate, const WorkLimits& limits, const std::string& what);
// The same for a count of steps given as such (Python's Simulation.step(n)), whatever the dt.
void check_step_count(double steps, const WorkLimits& limits, const std::string& what);
// The same for memory ("... GiB ..., beyond the limit of ... (--max-memory)"), before the engine
// takes it; `concurrent` evaluations at once multiply the memory.
void check_memory(const WorkEstimate& estimate, const WorkLimits& limits, const std::string& what, int concurrent = 1);
// Both.
void check_work(const WorkEstimate& estimate, const WorkLimits& limits, const std::string& what, int concurrent = 1);

// Samples of a recording (--record-every, --frame-rate, a video's frames): at most one per step,
// so `per_second` x `duration` is held to the steps' limit; `what` names the option.
void check_samples(double duration, double per_second, const WorkLimits& limits, const std::string& what);

// One evaluation of `robot` (task/evaluate.h): its scene's memory, then its steps with the
// compiled dt; `what` names it in the message (the robot file, "evovox.evaluate").
void check_evaluation(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config,
                      const WorkLimits& limits, const std::string& what);

}  // namespace evovox::task
