#include "io/genome_json.h"

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "io/atomic_file.h"
#include "io/json_text.h"
#include "io/text_file.h"

namespace evovox::io {

using nlohmann::json;

develop::Genome genome_from_json(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("weights")) {
    throw InputError(source + ": expected a JSON object {\"weights\": [" + std::to_string(develop::kGenomeSize) +
                     " numbers]}");
  }
  const json& w = j["weights"];
  if (!w.is_array()) throw InputError(source + ": \"weights\" must be an array of numbers");
  std::vector<double> weights;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].is_number()) {
      throw InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " + json_excerpt(w[i]) +
                       ", expected a number in [-1, 1]");
    }
    weights.push_back(w[i].get<double>());
  }
  return develop::genome_from_weights(weights, source);
}

develop::Genome read_genome(const std::string& path) {
  return genome_from_json(parse_json(read_text_file(path, "the genome file"), path), path);
}

void write_genome(const develop::Genome& genome, const std::string& path) {
  write_file_atomic(path, json{{"weights", genome}}.dump() + "\n");
}

}  // namespace evovox::io
