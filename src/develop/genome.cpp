#include "develop/genome.h"

#include <algorithm>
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

void check_weights(const std::vector<double>& weights, int count, const std::string& source) {
  if (weights.size() != static_cast<std::size_t>(count)) {
    throw InputError(source + ": \"weights\" has " + std::to_string(weights.size()) + " values, expected " +
                     std::to_string(count));
  }
  for (int i = 0; i < count; ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < -1.0 || w > 1.0) {
      throw InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " + format_weight(w) +
                       ", expected a number in [-1, 1]");
    }
  }
}

Genome genome_from_weights(const std::vector<double>& weights, const std::string& source) {
  check_weights(weights, kGenomeSize, source);
  Genome g;
  std::copy(weights.begin(), weights.end(), g.begin());
  return g;
}

}  // namespace evovox::develop
