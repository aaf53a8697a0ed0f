#include "evolve/population_algorithm.h"

#include <stdexcept>
#include <string>

#include "evolve/stream.h"
#include "evolve/variation.h"

namespace evovox::evolve {

PopulationAlgorithm::PopulationAlgorithm(const AfpConfig& config, std::vector<Unit> units, int genome_size,
                                         std::uint64_t seed)
    : config_(config), units_(std::move(units)), genome_size_(genome_size), seed_(seed) {
  validate(config_);
  if (genome_size_ < 1) throw std::invalid_argument("algorithm: genome_size must be >= 1");
  if (units_.empty()) throw std::invalid_argument("algorithm: no crossover units");
  for (const Unit& u : units_) {
    if (u.begin < 0 || u.end > genome_size_ || u.begin >= u.end) {
      throw std::invalid_argument("algorithm: a crossover unit lies outside the genome");
    }
  }
}

Individual PopulationAlgorithm::fresh(int birth, Rng& rng) {
  return random_individual(next_id_++, birth, genome_size_, config_, rng);
}

std::vector<Individual> PopulationAlgorithm::initial() {
  if (generation_ != -1 || bred_) throw std::logic_error("initial: the run has started");
  Rng rng(stream_seed(seed_, 0, Stream::Initial));
  std::vector<Individual> candidates;
  for (int i = 0; i < config_.population; ++i) candidates.push_back(fresh(0, rng));
  bred_ = true;
  return candidates;
}

int PopulationAlgorithm::begin_breeding(const char* who) {
  if (generation_ < 0 || bred_) throw std::logic_error(std::string(who) + ": no completed generation to breed from");
  for (Individual& ind : population_) ++ind.age;
  return generation_ + 1;
}

void PopulationAlgorithm::end_breeding(std::vector<Individual>& candidates, int g, Rng& rng) {
  const std::size_t children = candidates.size();
  for (int c = 0; c < config_.newcomers; ++c) candidates.push_back(fresh(g, rng));
  Rng mutation(stream_seed(seed_, g, Stream::Mutate));
  mutate_children(candidates, children, config_, mutation);
  bred_ = true;
}

int PopulationAlgorithm::begin_selection(const std::vector<Individual>& candidates, const char* who) {
  if (!bred_) throw std::logic_error(std::string(who) + ": no candidates were bred");
  for (const Individual& c : candidates) {
    if (!c.evaluated) throw std::logic_error(std::string(who) + ": a candidate was not evaluated");
  }
  bred_ = false;
  return generation_ + 1;
}

Rng PopulationAlgorithm::replacement_stream(int generation, std::size_t slot) const {
  return Rng(stream_seed(seed_, generation, Stream::Replace, slot));
}

Genes PopulationAlgorithm::replacement_genes(Rng& slot_stream) const {
  return random_genes(genome_size_, config_.gene_min, config_.gene_max, slot_stream);
}

void PopulationAlgorithm::restore(int generation, std::uint64_t next_id, std::vector<Individual> population) {
  generation_ = generation;
  next_id_ = next_id;
  population_ = std::move(population);
  bred_ = false;
}

}  // namespace evovox::evolve
