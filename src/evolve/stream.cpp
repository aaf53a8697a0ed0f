#include "evolve/stream.h"

namespace evovox::evolve {

std::uint64_t stream_seed(std::uint64_t run_seed, int generation, Stream stream, std::uint64_t slot) {
  std::uint64_t state = run_seed;
  std::uint64_t h = splitmix64(state);
  for (const std::uint64_t part :
       {static_cast<std::uint64_t>(static_cast<std::int64_t>(generation)), static_cast<std::uint64_t>(stream), slot}) {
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

}  // namespace evovox::evolve
