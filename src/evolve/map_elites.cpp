#include "evolve/map_elites.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/error.h"
#include "base/text.h"
#include "evolve/nsga2.h"
#include "evolve/stream.h"
#include "evolve/variation.h"

namespace evovox::evolve {

void validate(const MapElitesGrid& grid, const std::vector<std::string>& names, const std::string& prefix) {
  for (const std::string& d : grid.descriptors) {
    if (std::find(names.begin(), names.end(), d) == names.end()) {
      throw InputError(prefix + "map_elites_descriptors: expected two descriptors, each " + join_or(names) +
                       ", got \"" + d + "\"");
    }
  }
  if (grid.descriptors[0] == grid.descriptors[1]) {
    throw InputError(prefix + "map_elites_descriptors: expected two different descriptors, got \"" +
                     grid.descriptors[0] + "\" twice");
  }
  for (std::size_t d = 0; d < 2; ++d) {
    if (grid.bins[d] < 1) throw InputError(prefix + "map_elites_bins: expected integers >= 1");
    if (!(grid.min[d] < grid.max[d])) {
      throw InputError(prefix + "map_elites_min: expected each below map_elites_max (descriptor " +
                       grid.descriptors[d] + ": " + format_double(grid.min[d]) + " and " + format_double(grid.max[d]) +
                       ")");
    }
  }
}

double elite_fitness(const Individual& ind) {
  if (ind.diverged || ind.fitness.empty()) return std::nan("");
  double lowest = ind.fitness.front();
  for (const double f : ind.fitness) {
    if (!std::isfinite(f)) return std::nan("");
    lowest = std::min(lowest, f);
  }
  return lowest;
}

MapElites::MapElites(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed,
                     const MapElitesGrid& grid, const Problem& problem)
    : PopulationAlgorithm(config, std::move(units), genome_size, seed), grid_(grid), problem_(problem) {
  const std::vector<std::string> names = problem.descriptor_names();
  validate(grid_, names, "evolution.");
  for (std::size_t d = 0; d < 2; ++d) {
    const auto at = std::find(names.begin(), names.end(), grid_.descriptors[d]);
    descriptor_[d] = static_cast<std::size_t>(at - names.begin());
  }
}

int MapElites::cell_of(const Individual& ind, std::array<int, 2>* bin, std::array<double, 2>* value) const {
  std::array<int, 2> b{};
  std::array<double, 2> v{};
  for (std::size_t d = 0; d < 2; ++d) {
    v[d] = problem_.descriptor(ind.traits, descriptor_[d]);
    if (!std::isfinite(v[d])) return -1;
    const double t = (v[d] - grid_.min[d]) / (grid_.max[d] - grid_.min[d]);
    b[d] = static_cast<int>(std::clamp(std::floor(t * grid_.bins[d]), 0.0, grid_.bins[d] - 1.0));
  }
  if (bin) *bin = b;
  if (value) *value = v;
  return b[0] * grid_.bins[1] + b[1];
}

std::vector<std::size_t> MapElites::front() const { return first_front(population_, false); }

std::vector<Individual> MapElites::breed() {
  const int g = begin_breeding("MapElites::breed");
  Rng rng(stream_seed(seed_, g, Stream::Breed));
  std::vector<Individual> candidates;
  for (int c = 0; c < config_.offspring; ++c) {
    if (population_.empty()) {
      candidates.push_back(fresh(g, rng));
      continue;
    }
    const auto [i1, i2] = uniform_parents(population_.size(), config_.distinct_parents, rng);
    candidates.push_back(child_of(population_[i1], population_[i2], next_id_++, g, config_, units_, rng));
  }
  end_breeding(candidates, g, rng);
  return candidates;
}

SelectionStats MapElites::select(std::vector<Individual> candidates) {
  const int g = begin_selection(candidates, "MapElites::select");
  std::map<int, Individual> archive;
  for (Individual& elite : population_) archive.emplace(cell_of(elite), std::move(elite));
  for (Individual& c : candidates) {
    const double f = elite_fitness(c);
    const int cell = cell_of(c);
    const auto it = archive.find(cell);
    if (cell < 0 || std::isnan(f) || (it != archive.end() && !(f > elite_fitness(it->second)))) continue;
    archive.insert_or_assign(cell, std::move(c));
  }
  population_.clear();
  for (auto& [cell, elite] : archive) population_.push_back(std::move(elite));
  generation_ = g;
  return {};  // no tournaments, no crowding
}

std::vector<ArchiveCell> MapElites::archive() const {
  std::vector<ArchiveCell> out;
  for (const Individual& elite : population_) {
    ArchiveCell a;
    a.cell = cell_of(elite, &a.bin, &a.value);
    a.elite = &elite;
    a.fitness = elite_fitness(elite);
    out.push_back(a);
  }
  return out;
}

}  // namespace evovox::evolve
