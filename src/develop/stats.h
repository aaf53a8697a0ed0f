// Statistics of the bodies that random genomes grow: sizes, material shares, invalid share.
// Used by a test (loose bounds) and by `evovox develop --stats N` (the figures in docs/develop.md).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "develop/config.h"

namespace evovox::develop {

struct RandomGenomeStats {
  std::uint64_t first_seed = 1;
  std::vector<int> sizes;                                  // voxels of each body, genome of seed first_seed + i
  std::vector<int> settled_at;                             // GrowthResult::settled_at of each body
  std::vector<char> valid;                                 // whether each body is valid (docs/model.md §4.5)
  std::array<long, 4> voxels_per_material = {0, 0, 0, 0};  // summed over all bodies
  std::array<double, 4> mean_share = {0, 0, 0, 0};         // per-body share of each material, averaged
  int no_muscle = 0;                                       // invalid: no muscle voxel
  int disconnected = 0;  // invalid: more than one body (only with develop.removals = together)
  int steps = 0;         // the config's steps, for reading settled_at

  int genomes() const { return static_cast<int>(sizes.size()); }
  double invalid_share() const;
  double size_quantile(double q) const;  // nearest-rank quantile, q in [0, 1]
  double mean_size() const;
};

// Grows the first genome of each seed first_seed .. first_seed + count - 1.
RandomGenomeStats random_genome_stats(std::uint64_t first_seed, int count, const DevelopConfig& config = {});

// A plain-text report (Markdown tables) of the statistics.
std::string format_stats(const RandomGenomeStats& stats);

}  // namespace evovox::develop
