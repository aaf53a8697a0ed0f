#include "develop/genome.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/text.h"

namespace evovox::develop {

using nlohmann::json;

namespace {
std::string format_weight(double w) { return format_double(w); }
}  // namespace

Genome random_genome(Rng& rng) {
  Genome g;
  for (double& w : g) w = rng.uniform(-1.0, 1.0);
  return g;
}

Genome random_genome(std::uint64_t seed) {
  Rng rng(seed);
  return random_genome(rng);
}

Genome genome_from_weights(const std::vector<double>& weights, const std::string& source) {
  if (weights.size() != kGenomeSize) {
    throw InputError(source + ": \"weights\" has " + std::to_string(weights.size()) +
                         " values, expected " + std::to_string(kGenomeSize));
  }
  Genome g;
  for (int i = 0; i < kGenomeSize; ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < -1.0 || w > 1.0) {
      throw InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " +
                           format_weight(w) + ", expected a number in [-1, 1]");
    }
    g[i] = w;
  }
  return g;
}

}  // namespace evovox::develop
