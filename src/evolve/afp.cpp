#include "evolve/afp.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "base/error.h"

namespace evovox::evolve {

void validate(const AfpConfig& c, const std::string& source, const std::string& prefix) {
  const auto bad = [&](const std::string& field, const std::string& expected) {
    throw InputError((source.empty() ? "" : source + ": ") + prefix + field + ": expected " + expected);
  };
  if (c.population < 1) bad("population", "an integer >= 1");
  if (c.offspring < 0) bad("offspring", "an integer >= 0");
  if (c.newcomers < 0) bad("newcomers", "an integer >= 0");
  if (!(c.crossover_rate >= 0.0 && c.crossover_rate <= 1.0)) bad("crossover_rate", "a number in [0, 1]");
  if (!(c.blx_alpha >= 0.0 && c.blx_alpha <= 10.0)) bad("blx_alpha", "a number in [0, 10]");
  if (c.tournament_size < 2) bad("tournament_size", "an integer >= 2");
  if (!(c.gene_min < c.gene_max)) bad("gene_min", "a number below gene_max");
}

std::uint64_t stream_seed(std::uint64_t run_seed, int generation, Stream stream, std::uint64_t slot) {
  std::uint64_t state = run_seed;
  std::uint64_t h = splitmix64(state);
  for (const std::uint64_t part : {static_cast<std::uint64_t>(static_cast<std::int64_t>(generation)),
                                   static_cast<std::uint64_t>(stream), slot}) {
    state = h ^ part;
    h = splitmix64(state);
  }
  return h;
}

std::uint64_t run_seed(std::uint64_t experiment_seed, int run_index) {
  std::uint64_t state = experiment_seed;
  std::uint64_t h = splitmix64(state);
  state = h ^ static_cast<std::uint64_t>(run_index) ^ 0x72756e0000000000ULL;  // "run"
  return splitmix64(state);
}

Genes random_genes(int count, double min, double max, Rng& rng) {
  Genes genes(static_cast<std::size_t>(count));
  for (double& g : genes) g = rng.uniform(min, max);
  return genes;
}

Afp::Afp(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed)
    : config_(config), units_(std::move(units)), genome_size_(genome_size), seed_(seed) {
  validate(config_);
  if (genome_size_ < 1) throw std::invalid_argument("Afp: genome_size must be >= 1");
  if (units_.empty()) throw std::invalid_argument("Afp: no crossover units");
  for (const Unit& u : units_) {
    if (u.begin < 0 || u.end > genome_size_ || u.begin >= u.end) {
      throw std::invalid_argument("Afp: a crossover unit lies outside the genome");
    }
  }
}

Individual Afp::fresh(int birth, Rng& rng) {
  Individual ind;
  ind.id = next_id_++;
  ind.genes = random_genes(genome_size_, config_.gene_min, config_.gene_max, rng);
  ind.origin = Origin::Random;
  ind.birth = birth;
  ind.age = ind.birth_age = 0;
  return ind;
}

std::vector<Individual> Afp::initial() {
  if (generation_ != -1 || bred_) throw std::logic_error("Afp::initial: the run has started");
  Rng rng(stream_seed(seed_, 0, Stream::Initial));
  std::vector<Individual> candidates;
  for (int i = 0; i < config_.population; ++i) candidates.push_back(fresh(0, rng));
  bred_ = true;
  return candidates;
}

std::vector<Individual> Afp::breed() {
  if (generation_ < 0 || bred_) throw std::logic_error("Afp::breed: no completed generation to breed from");
  const int g = generation_ + 1;
  for (Individual& ind : population_) ++ind.age;
  Rng rng(stream_seed(seed_, g, Stream::Breed));
  const std::uint64_t n = population_.size();
  std::vector<Individual> candidates;
  for (int c = 0; c < config_.offspring; ++c) {
    const std::uint64_t i1 = rng.below(n);
    std::uint64_t i2;
    if (config_.distinct_parents && n > 1) {
      i2 = rng.below(n - 1);
      if (i2 >= i1) ++i2;
    } else {
      i2 = rng.below(n);
    }
    const Individual& p1 = population_[i1];
    const Individual& p2 = population_[i2];
    Individual child;
    child.id = next_id_++;
    child.parent1 = static_cast<std::int64_t>(p1.id);
    child.parent2 = static_cast<std::int64_t>(p2.id);
    child.birth = g;
    child.age = child.birth_age = std::max(p1.age, p2.age);
    if (rng.uniform01() < config_.crossover_rate) {
      const Unit& unit = units_[rng.below(units_.size())];
      child.genes = blx_unit(p1.genes, p2.genes, unit, config_.blx_alpha, config_.gene_min,
                             config_.gene_max, rng);
      child.origin = Origin::Crossover;
    } else {
      child.genes = p1.genes;
      child.origin = Origin::Copy;
    }
    candidates.push_back(std::move(child));
  }
  for (int c = 0; c < config_.newcomers; ++c) candidates.push_back(fresh(g, rng));
  bred_ = true;
  return candidates;
}

Rng Afp::replacement_stream(int generation, std::size_t slot) const {
  return Rng(stream_seed(seed_, generation, Stream::Replace, slot));
}

Genes Afp::replacement_genes(Rng& slot_stream) const {
  return random_genes(genome_size_, config_.gene_min, config_.gene_max, slot_stream);
}

SelectionStats Afp::select(std::vector<Individual> candidates) {
  if (!bred_) throw std::logic_error("Afp::select: no candidates were bred");
  for (const Individual& c : candidates) {
    if (!c.evaluated) throw std::logic_error("Afp::select: a candidate was not evaluated");
  }
  bred_ = false;
  SelectionStats stats;
  if (generation_ < 0) {
    population_ = std::move(candidates);
    generation_ = 0;
    return stats;
  }
  const int g = generation_ + 1;
  std::vector<Individual> pool = std::move(population_);
  for (Individual& c : candidates) pool.push_back(std::move(c));
  Rng rng(stream_seed(seed_, g, Stream::Select));
  stats = pareto_select(pool, {config_.population, config_.tournament_size}, rng);
  population_ = std::move(pool);
  generation_ = g;
  return stats;
}

void Afp::restore(int generation, std::uint64_t next_id, std::vector<Individual> population) {
  generation_ = generation;
  next_id_ = next_id;
  population_ = std::move(population);
  bred_ = false;
}

}  // namespace evovox::evolve
