#include "evolve/mutation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evovox::evolve {

double normal_draw(Rng& rng) {
  const double u1 = 1.0 - rng.uniform01();  // in (0, 1]: the logarithm stays finite
  const double u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void mutate(Genes& genes, const Mutation& m, Rng& rng) {
  for (double& g : genes) {
    if (rng.uniform01() >= m.rate) continue;
    g = std::clamp(g + m.sigma * normal_draw(rng), m.min, m.max);
  }
}

}  // namespace evovox::evolve
