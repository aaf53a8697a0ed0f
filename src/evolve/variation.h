// The variation every algorithm shares (docs/model.md §6 step 2, docs/algorithms.md): parents drawn
// uniformly, a child by unit-wise BLX-α crossover or a copy, random newcomers, and the Gaussian
// mutation of the children (mutation.h). The draws are made in the order AFP has always made them,
// so AFP with evolution.mutation_rate = 0 draws exactly what it drew before mutation existed.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "base/rng.h"
#include "evolve/crossover.h"
#include "evolve/individual.h"

namespace evovox::evolve {

struct AfpConfig;

// Two parent indices of a population of n (n >= 1): the first uniform, the second uniform among the
// others when `distinct` and n > 1 (one draw each).
std::pair<std::uint64_t, std::uint64_t> uniform_parents(std::uint64_t n, bool distinct, Rng& rng);

// The child `id` born in generation `birth`: with probability crossover_rate p1 with one unit
// (drawn uniformly) blended with p2 by BLX-α, otherwise a copy of p1; its age is the older parent's.
Individual child_of(const Individual& p1, const Individual& p2, std::uint64_t id, int birth, const AfpConfig& config,
                    const std::vector<Unit>& units, Rng& rng);

// A random individual `id` of age 0 born in generation `birth` (genome_size uniform genes).
Individual random_individual(std::uint64_t id, int birth, int genome_size, const AfpConfig& config, Rng& rng);

// The Gaussian mutation of the first `children` candidates (mutation.h), from their own stream
// `rng`; nothing is drawn when evolution.mutation_rate is 0.
void mutate_children(std::vector<Individual>& candidates, std::size_t children, const AfpConfig& config, Rng& rng);

}  // namespace evovox::evolve
