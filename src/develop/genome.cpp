#include "develop/genome.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/error.h"
#include "io/json_text.h"
#include "io/number_text.h"
#include "io/text_file.h"
#include "io/atomic_file.h"

namespace evovox::develop {

using nlohmann::json;

namespace {
std::string format_weight(double w) { return io::number_text(w); }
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
    throw io::InputError(source + ": \"weights\" has " + std::to_string(weights.size()) +
                         " values, expected " + std::to_string(kGenomeSize));
  }
  Genome g;
  for (int i = 0; i < kGenomeSize; ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < -1.0 || w > 1.0) {
      throw io::InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " +
                           format_weight(w) + ", expected a number in [-1, 1]");
    }
    g[i] = w;
  }
  return g;
}

Genome genome_from_json(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("weights")) {
    throw io::InputError(source + ": expected a JSON object {\"weights\": [" +
                         std::to_string(kGenomeSize) + " numbers]}");
  }
  const json& w = j["weights"];
  if (!w.is_array()) throw io::InputError(source + ": \"weights\" must be an array of numbers");
  std::vector<double> weights;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].is_number()) {
      throw io::InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " + io::json_excerpt(w[i]) +
                           ", expected a number in [-1, 1]");
    }
    weights.push_back(w[i].get<double>());
  }
  return genome_from_weights(weights, source);
}

Genome read_genome(const std::string& path) {
  return genome_from_json(io::parse_json(io::read_text_file(path, "the genome file"), path), path);
}

void write_genome(const Genome& genome, const std::string& path) {
  io::write_file_atomic(path, json{{"weights", genome}}.dump() + "\n");
}

}  // namespace evovox::develop
