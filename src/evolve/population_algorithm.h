// What AFP, NSGA-II and MAP-Elites share (algorithm.h): the state a checkpoint keeps (generation,
// next id, the kept individuals), generation 0 of `population` random individuals, the random
// replacement of invalid bodies, and the tail of every breed(): `newcomers` random individuals of
// age 0, then the children's Gaussian mutation from its own stream (variation.h). Each algorithm
// adds how it picks parents and how it selects.
#pragma once
#include <cstdint>
#include <vector>

#include "evolve/afp_config.h"
#include "evolve/algorithm.h"
#include "evolve/crossover.h"

namespace evovox::evolve {

class PopulationAlgorithm : public Algorithm {
 public:
  // Throws std::invalid_argument for a genome or units that do not fit; InputError for `config`.
  PopulationAlgorithm(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed);

  const AfpConfig& config() const { return config_; }
  const std::vector<Unit>& units() const { return units_; }
  int genome_size() const { return genome_size_; }
  std::uint64_t seed() const { return seed_; }

  int generation() const override { return generation_; }
  std::uint64_t next_id() const override { return next_id_; }
  const std::vector<Individual>& population() const override { return population_; }

  std::vector<Individual> initial() override;
  // The attempt-th replacement of slot `slot` is the attempt-th block of genome_size draws of
  // Rng(stream_seed(seed, generation, Replace, slot)).
  Rng replacement_stream(int generation, std::size_t slot) const override;
  Genes replacement_genes(Rng& slot_stream) const override;
  void restore(int generation, std::uint64_t next_id, std::vector<Individual> population) override;

 protected:
  // breed()'s start: checks that a generation is done, ages the kept individuals by one; returns
  // the generation being bred.
  int begin_breeding(const char* who);
  // breed()'s end: appends the newcomers (drawn from `rng`) to the children, mutates the children.
  void end_breeding(std::vector<Individual>& candidates, int generation, Rng& rng);
  // select()'s start: checks the candidates; returns the generation they belong to.
  int begin_selection(const std::vector<Individual>& candidates, const char* who);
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
