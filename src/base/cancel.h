// A request to abandon the work in progress, for a caller that cannot deliver a signal to it: the
// Python module sets it on Ctrl-C (python/module.h, run_interruptibly). The long loops check it
// without a lock or an allocation (a relaxed load; the simulation every kCancelCheckSteps steps)
// and throw Cancelled, so the work unwinds as from any error: locks released, temporaries removed,
// an evolution's generation in progress abandoned with nothing of it written (docs/python.md).
#pragma once
#include <atomic>
#include <stdexcept>

namespace evovox {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled (interrupted)") {}
};

// One flag for the process: the work of one Python call at a time (the GIL's caller) reads it.
inline std::atomic<bool>& cancel_requested() {
  static std::atomic<bool> requested{false};
  return requested;
}

inline void throw_if_cancelled() {
  if (cancel_requested().load(std::memory_order_relaxed)) throw Cancelled();
}

// Steps between two checks: ~1 ms of the paper's evaluation, nothing against a step's cost.
inline constexpr long kCancelCheckSteps = 4096;

}  // namespace evovox
