// The settings every algorithm's variation shares (docs/evolve.md [evolution]), named after AFP,
// the paper's algorithm and the first to use them: population and offspring sizes, newcomers,
// crossover, tournaments, mutation and the genes' box.
#pragma once
#include <string>

namespace evovox::evolve {

struct AfpConfig {
  int population = 30;          // N
  int offspring = 30;           // children per generation (docs/model.md §6: N)
  int newcomers = 1;            // random individuals of age 0 per generation
  double crossover_rate = 0.9;  // probability that a child is a crossover, not a copy
  double blx_alpha = 0.5;       // α of BLX-α
  int tournament_size = 2;
  bool distinct_parents = true;  // the two parents are different individuals [reading]
  double mutation_rate = 0.0;    // per gene probability of a Gaussian step (0: the paper's AFP)
  double mutation_sigma = 0.1;   // its standard deviation, in gene units
  double gene_min = -1.0, gene_max = 1.0;
};

// Throws InputError naming `source` and the field (after `prefix`: "evolution.population") when a
// value is out of range.
void validate(const AfpConfig& config, const std::string& source = "AFP config", const std::string& prefix = "");

}  // namespace evovox::evolve
