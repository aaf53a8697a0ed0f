// The algorithm a run uses (evolution.algorithm, docs/algorithms.md), made from its settings.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "evolve/afp_config.h"
#include "evolve/algorithm.h"
#include "evolve/map_elites.h"
#include "evolve/objectives.h"

namespace evovox::evolve {

// The keys of evolution.algorithm and the algorithms' own keys.
struct AlgorithmConfig {
  AlgorithmKind kind = AlgorithmKind::Afp;
  bool nsga2_age = false;  // NSGA-II: age as an objective
  MapElitesGrid grid;      // MAP-Elites: the archive's grid
};

// The algorithm of `config` with the variation `variation` for `problem`'s genome (its gene box
// replaces variation's); `problem` must outlive it. Throws InputError for a grid that does not fit
// the problem's descriptors.
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmConfig& config, AfpConfig variation, const Problem& problem,
                                          std::uint64_t seed);

}  // namespace evovox::evolve
