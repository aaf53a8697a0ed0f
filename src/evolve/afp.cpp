#include "evolve/afp.h"

#include "evolve/variation.h"

namespace evovox::evolve {

std::vector<Individual> Afp::breed() {
  const int g = begin_breeding("Afp::breed");
  Rng rng(stream_seed(seed_, g, Stream::Breed));
  std::vector<Individual> candidates;
  for (int c = 0; c < config_.offspring; ++c) {
    const auto [i1, i2] = uniform_parents(population_.size(), config_.distinct_parents, rng);
    candidates.push_back(child_of(population_[i1], population_[i2], next_id_++, g, config_, units_, rng));
  }
  end_breeding(candidates, g, rng);
  return candidates;
}

SelectionStats Afp::select(std::vector<Individual> candidates) {
  const int g = begin_selection(candidates, "Afp::select");
  SelectionStats stats;
  if (g == 0) {
    population_ = std::move(candidates);
    generation_ = 0;
    return stats;
  }
  std::vector<Individual> pool = std::move(population_);
  for (Individual& c : candidates) pool.push_back(std::move(c));
  Rng rng(stream_seed(seed_, g, Stream::Select));
  stats = pareto_select(pool, {config_.population, config_.tournament_size}, rng);
  population_ = std::move(pool);
  generation_ = g;
  return stats;
}

}  // namespace evovox::evolve
