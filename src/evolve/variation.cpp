#include "evolve/variation.h"

#include <algorithm>

#include "evolve/afp_config.h"
#include "evolve/stream.h"
#include "evolve/mutation.h"

namespace evovox::evolve {

std::pair<std::uint64_t, std::uint64_t> uniform_parents(std::uint64_t n, bool distinct, Rng& rng) {
  const std::uint64_t i1 = rng.below(n);
  if (!distinct || n < 2) return {i1, rng.below(n)};
  std::uint64_t i2 = rng.below(n - 1);
  if (i2 >= i1) ++i2;
  return {i1, i2};
}

Individual child_of(const Individual& p1, const Individual& p2, std::uint64_t id, int birth, const AfpConfig& config,
                    const std::vector<Unit>& units, Rng& rng) {
  Individual child;
  child.id = id;
  child.parent1 = static_cast<std::int64_t>(p1.id);
  child.parent2 = static_cast<std::int64_t>(p2.id);
  child.birth = birth;
  child.age = child.birth_age = std::max(p1.age, p2.age);
  if (rng.uniform01() < config.crossover_rate) {
    const Unit& unit = units[rng.below(units.size())];
    child.genes = blx_unit(p1.genes, p2.genes, unit, config.blx_alpha, config.gene_min, config.gene_max, rng);
    child.origin = Origin::Crossover;
  } else {
    child.genes = p1.genes;
    child.origin = Origin::Copy;
  }
  return child;
}

Individual random_individual(std::uint64_t id, int birth, int genome_size, const AfpConfig& config, Rng& rng) {
  Individual ind;
  ind.id = id;
  ind.genes = random_genes(genome_size, config.gene_min, config.gene_max, rng);
  ind.origin = Origin::Random;
  ind.birth = birth;
  ind.age = ind.birth_age = 0;
  return ind;
}

void mutate_children(std::vector<Individual>& candidates, std::size_t children, const AfpConfig& config, Rng& rng) {
  if (config.mutation_rate <= 0.0) return;
  const std::size_t n = std::min(children, candidates.size());
  for (std::size_t i = 0; i < n; ++i) {
    mutate(candidates[i].genes, {config.mutation_rate, config.mutation_sigma, config.gene_min, config.gene_max}, rng);
  }
}

}  // namespace evovox::evolve
