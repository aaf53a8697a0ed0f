// Pareto selection of AFP (docs/model.md §6 step 5): dominance on (every fitness ↑, age ↓), Pareto
// tournaments, and the cut of an over-full non-dominated set by crowding distance.
#pragma once
#include <cstddef>
#include <vector>

#include "base/rng.h"
#include "evolve/individual.h"

namespace evovox::evolve {

// Strict Pareto dominance on (fitness ↑ each, age ↓): a is no worse in every objective and better
// in at least one. Neither diverged.
bool dominates(const Individual& a, const Individual& b);

// True when a tournament between a and b removes b:
//  - b diverged and a did not (a diverged evaluation is dominated by everyone);
//  - both or neither diverged and a dominates b (two diverged ones compare on age alone);
//  - an exact tie in every objective and a is newer (higher id).
bool beats(const Individual& a, const Individual& b);

// Indices of the individuals that no other individual of `pool` beats.
std::vector<std::size_t> non_dominated(const std::vector<Individual>& pool);

// NSGA-II crowding distance of each individual of `set` over the objectives (each fitness, age):
// per objective, sorted ascending (ties by id), the two ends get infinity and each other gets
// (next − previous) / (max − min); an objective with max = min adds nothing. A diverged
// individual's fitnesses count as −infinity (only a set of diverged ones can reach a cut).
std::vector<double> crowding_distance(const std::vector<Individual>& set);

struct SelectionConfig {
  int target = 30;          // N: the population size to select back to
  int tournament_size = 2;  // individuals drawn per tournament
};

struct SelectionStats {
  int tournaments = 0;  // draws made
  int removed_by_tournament = 0;
  int removed_by_crowding = 0;
};

// Removes individuals from `pool` until `target` are left: repeatedly draw `tournament_size`
// distinct individuals uniformly (rng) and remove every drawn one that another drawn one beats;
// stop at the target or when no individual beats another (only the non-dominated set is left);
// then, if more than the target remain, keep the `target` with the largest crowding distance
// (equal distances: the newer, higher id, is kept). The survivors keep their order in `pool`.
SelectionStats pareto_select(std::vector<Individual>& pool, const SelectionConfig& config, Rng& rng);

}  // namespace evovox::evolve
