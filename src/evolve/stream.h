// The random streams of a run (docs/model.md §6): each generation's draws come from streams derived
// from (run seed, generation, purpose, slot), so nothing depends on the order in which evaluations
// finish, and a run restarted from a checkpoint draws exactly what the uninterrupted run drew.
#pragma once
#include <cstdint>

#include "base/rng.h"
#include "evolve/individual.h"

namespace evovox::evolve {

// The purposes of the random streams of a generation.
enum class Stream : std::uint64_t { Initial = 1, Breed = 2, Replace = 3, Select = 4, Mutate = 5 };

// The seed of a stream: splitmix64 mixing of (run seed, generation, purpose, slot).
std::uint64_t stream_seed(std::uint64_t run_seed, int generation, Stream stream, std::uint64_t slot = 0);

// A run's seed from the experiment seed and the run index (the same for every condition, so run r
// of each condition starts from the same initial population).
std::uint64_t run_seed(std::uint64_t experiment_seed, int run_index);

// `count` genes uniform in [min, max) (one draw each, in order).
Genes random_genes(int count, double min, double max, Rng& rng);

}  // namespace evovox::evolve
