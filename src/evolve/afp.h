// Age-Fitness Pareto Optimization (docs/model.md §6; Schmidt & Lipson), generic over the genome (genes
// in [gene_min, gene_max]) and the number of fitness objectives: the paper's algorithm and
// evolution.algorithm's default (algorithm.h). The optimizer owns every random draw of a run
// (stream.h).
//
// One generation g >= 1:
//   breed():   every individual's age += 1; `offspring` children, each from two parents drawn
//              uniformly (distinct unless the population has one member): with probability
//              crossover_rate parent 1 with one unit blended by BLX-α with parent 2, otherwise a
//              copy of parent 1; the child's age is the older parent's; then `newcomers` random
//              individuals of age 0; then the children's Gaussian mutation (mutation.h; none by
//              default: the paper's AFP has none) from their own stream;
//   (the caller develops and evaluates the candidates; an invalid body is replaced by
//    replacement_genes() from the slot's own stream, age 0, until valid — see generation.h)
//   select():  population + candidates back to `population` by Pareto tournaments (pareto.h).
// Generation 0 is initial(): `population` random individuals of age 0, evaluated, no selection.
#pragma once
#include <cstdint>
#include <vector>

#include "evolve/afp_config.h"
#include "evolve/population_algorithm.h"
#include "evolve/stream.h"

namespace evovox::evolve {

class Afp : public PopulationAlgorithm {
 public:
  using PopulationAlgorithm::PopulationAlgorithm;

  // Those no other member beats (pareto.h: fitness and age).
  std::vector<std::size_t> front() const override { return non_dominated(population_); }
  // Generation generation()+1's candidates; ages the population.
  std::vector<Individual> breed() override;
  // Generation 0 takes the candidates as the population; later generations select population +
  // candidates back to N.
  SelectionStats select(std::vector<Individual> candidates) override;
};

}  // namespace evovox::evolve
