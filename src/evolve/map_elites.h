// MAP-Elites (Mouret & Clune 2015) over a grid of two body descriptors (docs/algorithms.md): the
// archive keeps one elite per cell, the individual with the highest elite fitness — the minimum of
// its fitnesses over the objectives (environments), so that an elite of a two-environment
// condition is good in both; a diverged individual is never an elite.
//
// Generation 0: `population` random individuals, each placed in the archive. A generation g >= 1:
//   breed():   the elites' ages += 1; `offspring` children, each from two elites drawn uniformly
//              (distinct unless the archive has one) by the shared crossover or copy (an empty archive
//              gives random individuals instead); then `newcomers` and the mutation
//              (population_algorithm.h);
//   select():  each candidate in slot order takes its cell when the cell is empty or its elite
//              fitness is higher than the elite's (a tie keeps the elite).
// population() is the archive, in cell order; a checkpoint restores it from there (the cells follow
// from the traits).
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "evolve/objectives.h"
#include "evolve/population_algorithm.h"

namespace evovox::evolve {

struct MapElitesGrid {
  std::array<std::string, 2> descriptors = {"voxels", "muscle_share"};  // Problem::descriptor_names()
  std::array<int, 2> bins = {10, 10};
  std::array<double, 2> min = {0.0, 0.0};     // a value below min falls in the first bin
  std::array<double, 2> max = {1331.0, 1.0};  // a value above max falls in the last bin
};

// Throws InputError (prefix: "evolution.") unless each range is min < max and each descriptor is one
// of `names`.
void validate(const MapElitesGrid& grid, const std::vector<std::string>& names, const std::string& prefix = "");

// The lowest fitness over the objectives, or NaN when diverged or one is not finite.
double elite_fitness(const Individual& individual);

// One cell of the archive, for the archive file.
struct ArchiveCell {
  int cell = 0;  // bin[0] * bins[1] + bin[1]
  std::array<int, 2> bin{};
  std::array<double, 2> value{};  // the elite's descriptors
  const Individual* elite = nullptr;
  double fitness = 0.0;  // its elite fitness
};

class MapElites : public PopulationAlgorithm {
 public:
  // `problem` gives the descriptors; it must outlive the algorithm.
  MapElites(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed,
            const MapElitesGrid& grid, const Problem& problem);

  const MapElitesGrid& grid() const { return grid_; }
  int cells() const { return grid_.bins[0] * grid_.bins[1]; }
  // The archive's first front over the fitnesses.
  std::vector<std::size_t> front() const override;
  std::vector<Individual> breed() override;
  SelectionStats select(std::vector<Individual> candidates) override;

  // The cell of an individual, or -1 when it has no finite descriptors.
  int cell_of(const Individual& individual, std::array<int, 2>* bin = nullptr,
              std::array<double, 2>* value = nullptr) const;
  // The filled cells, in cell order (population() order).
  std::vector<ArchiveCell> archive() const;

 private:
  MapElitesGrid grid_;
  const Problem& problem_;
  std::array<std::size_t, 2> descriptor_{};  // indices into problem_.descriptor_names()
};

}  // namespace evovox::evolve
