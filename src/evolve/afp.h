// Age-Fitness Pareto Optimization (docs/model.md §6; Schmidt & Lipson), generic over the genome (genes
// in [gene_min, gene_max]) and the number of fitness objectives. The optimizer owns every random
// draw of a run; each generation's draws come from streams derived from (run seed, generation), so
// nothing depends on the order in which evaluations finish, and a run restarted from a checkpoint
// draws exactly what the uninterrupted run drew.
//
// One generation g >= 1:
//   breed():   every individual's age += 1; `offspring` children, each from two parents drawn
//              uniformly (distinct unless the population has one member): with probability
//              crossover_rate parent 1 with one unit blended by BLX-α with parent 2, otherwise a
//              copy of parent 1; the child's age is the older parent's; then `newcomers` random
//              individuals of age 0;
//   (the caller develops and evaluates the candidates; an invalid body is replaced by
//    replacement_genes() from the slot's own stream, age 0, until valid — see generation.h)
//   select():  population + candidates back to `population` by Pareto tournaments (pareto.h).
// Generation 0 is initial(): `population` random individuals of age 0, evaluated, no selection.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "base/rng.h"
#include "evolve/crossover.h"
#include "evolve/individual.h"
#include "evolve/pareto.h"

namespace evovox::evolve {

struct AfpConfig {
  int population = 30;          // N
  int offspring = 30;           // children per generation (docs/model.md §6: N)
  int newcomers = 1;            // random individuals of age 0 per generation
  double crossover_rate = 0.9;  // probability that a child is a crossover, not a copy
  double blx_alpha = 0.5;       // α of BLX-α
  int tournament_size = 2;
  bool distinct_parents = true;  // the two parents are different individuals [reading]
  double gene_min = -1.0, gene_max = 1.0;
};

// Throws InputError naming `source` and the field (after `prefix`: "evolution.population") when a
// value is out of range.
void validate(const AfpConfig& config, const std::string& source = "AFP config", const std::string& prefix = "");

// The purposes of the random streams of a generation.
enum class Stream : std::uint64_t { Initial = 1, Breed = 2, Replace = 3, Select = 4 };

// The seed of a stream: splitmix64 mixing of (run seed, generation, purpose, slot).
std::uint64_t stream_seed(std::uint64_t run_seed, int generation, Stream stream, std::uint64_t slot = 0);

// A run's seed from the experiment seed and the run index (the same for every condition, so run r
// of each condition starts from the same initial population).
std::uint64_t run_seed(std::uint64_t experiment_seed, int run_index);

// `count` genes uniform in [min, max) (one draw each, in order).
Genes random_genes(int count, double min, double max, Rng& rng);

class Afp {
 public:
  Afp(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed);

  const AfpConfig& config() const { return config_; }
  const std::vector<Unit>& units() const { return units_; }
  int genome_size() const { return genome_size_; }
  std::uint64_t seed() const { return seed_; }

  // The last generation whose selection is done (-1 before initial() is selected).
  int generation() const { return generation_; }
  const std::vector<Individual>& population() const { return population_; }
  std::uint64_t next_id() const { return next_id_; }

  // Generation 0's candidates (only when generation() == -1).
  std::vector<Individual> initial();
  // Generation generation()+1's candidates; ages the population.
  std::vector<Individual> breed();
  // The random genome that replaces the invalid body of candidate `slot` of generation
  // `generation` the `attempt`-th time (1, 2, ...): draws from the slot's own stream, so slots can
  // be developed in parallel. The stream is Rng(stream_seed(seed, generation, Replace, slot)); the
  // attempt-th replacement is its attempt-th block of genome_size draws.
  Genes replacement_genes(Rng& slot_stream) const;
  Rng replacement_stream(int generation, std::size_t slot) const;

  // Ends the generation of `candidates` (all evaluated): generation 0 takes them as the
  // population; later generations select population + candidates back to N.
  SelectionStats select(std::vector<Individual> candidates);

  // For checkpoints: the complete state.
  void restore(int generation, std::uint64_t next_id, std::vector<Individual> population);

 private:
  Individual fresh(int birth, Rng& rng);

  AfpConfig config_;
  std::vector<Unit> units_;
  int genome_size_;
  std::uint64_t seed_;
  int generation_ = -1;
  std::uint64_t next_id_ = 0;
  std::vector<Individual> population_;
  bool bred_ = false;  // breed() or initial() was called and select() not yet
};

}  // namespace evovox::evolve
