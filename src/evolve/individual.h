// One individual of Age-Fitness Pareto Optimization (docs/model.md §6), generic over the genome (a
// vector of genes in a box) and the fitness vector (one value per objective, all maximised); age is
// the extra objective, minimised.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "base/name_table.h"

namespace evovox::evolve {

using Genes = std::vector<double>;

enum class Origin : int {
  Random,     // a random genome: the initial population, the newcomer, or an invalid body's replacement
  Crossover,  // parent 1 with one unit's incoming weights blended with parent 2 (BLX-α)
  Copy,       // a copy of parent 1 (no crossover drawn)
};
inline constexpr NameTable<Origin, 3> kOriginNames{"origin", {"random", "crossover", "copy"}};

inline constexpr std::int64_t kNoParent = -1;

struct Individual {
  std::uint64_t id = 0;  // unique within a run, increasing in order of creation
  Genes genes;
  Origin origin = Origin::Random;
  std::int64_t parent1 = kNoParent, parent2 = kNoParent;  // ids (Copy: parent2 = the unused draw)
  int birth = 0;                                          // the generation that created it
  int age = 0;                                            // current age (at birth: the older parent's age, or 0)
  int birth_age = 0;
  int invalid_before = 0;  // invalid genomes drawn for this slot before this one (§4.5)

  // Set by the evaluation.
  bool evaluated = false;
  bool diverged = false;        // dominated by everyone (docs/model.md §6)
  std::string reason;           // why it diverged
  std::vector<double> fitness;  // one per objective; NaN for an objective that diverged
  std::uint64_t key = 0;        // the phenotype's hash (cache key of its evaluation)
  std::vector<int> traits;      // phenotype summary for the logs (voxels by material)
  int cache_hits = 0;           // objectives served from the cache
};

}  // namespace evovox::evolve
