#include "evolve/make_algorithm.h"

#include <stdexcept>

#include "evolve/afp.h"
#include "evolve/nsga2.h"

namespace evovox::evolve {

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmConfig& config, AfpConfig variation, const Problem& problem,
                                          std::uint64_t seed) {
  variation.gene_min = problem.gene_min();
  variation.gene_max = problem.gene_max();
  const int genes = problem.genome_size();
  switch (config.kind) {
    case AlgorithmKind::Afp: return std::make_unique<Afp>(variation, problem.units(), genes, seed);
    case AlgorithmKind::Nsga2:
      return std::make_unique<Nsga2>(variation, problem.units(), genes, seed, config.nsga2_age);
    case AlgorithmKind::MapElites:
      return std::make_unique<MapElites>(variation, problem.units(), genes, seed, config.grid, problem);
  }
  throw std::logic_error("make_algorithm: not an algorithm");
}

}  // namespace evovox::evolve
