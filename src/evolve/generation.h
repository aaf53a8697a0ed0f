// Developing and evaluating the candidates of one generation (docs/model.md §6 step 4) on the
// evaluation service: every candidate is developed in parallel; an invalid body is replaced by a
// fresh random genome from the slot's own stream (age 0, no parents), until valid; then every
// (candidate, objective) pair becomes one job keyed by the problem's cache key, so a body is never
// simulated twice. Results land in the candidates by slot.
#pragma once
#include <cstdint>
#include <vector>

#include "evolve/algorithm.h"
#include "evolve/individual.h"
#include "evolve/objectives.h"
#include "exec/evaluation.h"

namespace evovox::evolve {

struct GenerationCounts {
  int evaluated = 0;              // candidates evaluated (new individuals)
  int invalid = 0;                // invalid genomes drawn and replaced
  int simulations = 0;            // jobs run
  int cache_hits = 0;             // jobs served from the cache
  int diverged = 0;               // candidates with a diverged objective
  std::uint64_t voxel_steps = 0;  // of the jobs run
};

// Thrown when a slot draws Problem::max_attempts() invalid genomes in a row.
struct NoValidPhenotype : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Develops and evaluates `candidates` of generation `generation` (as bred by `algorithm`).
GenerationCounts evaluate_candidates(std::vector<Individual>& candidates, int generation, const Algorithm& algorithm,
                                     const Problem& problem, exec::EvaluationService& service);

}  // namespace evovox::evolve
