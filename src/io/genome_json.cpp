#include "io/genome_json.h"

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "develop/encoding.h"
#include "io/atomic_file.h"
#include "io/json_text.h"
#include "io/text_file.h"

namespace evovox::io {

using nlohmann::json;

namespace {

develop::Encoding encoding_of(const json& j, const std::string& source) {
  if (!j.contains("encoding")) return develop::Encoding::Developmental;  // files of before the choice
  const json& e = j["encoding"];
  if (!e.is_string()) {
    throw InputError(source + ": \"encoding\" is " + json_excerpt(e) + ", expected " +
                     join_or(develop::kEncodingNames.list()));
  }
  return develop::kEncodingNames.parse(e.get<std::string>(), source + ": \"encoding\"");
}

}  // namespace

GenomeFile genome_file_from_json(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("weights")) {
    throw InputError(source + ": expected a JSON object {\"weights\": [" + std::to_string(develop::kGenomeSize) +
                     " numbers]}");
  }
  GenomeFile file;
  file.encoding = encoding_of(j, source);
  const json& w = j["weights"];
  if (!w.is_array()) throw InputError(source + ": \"weights\" must be an array of numbers");
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].is_number()) {
      throw InputError(source + ": \"weights\"[" + std::to_string(i) + "] is " + json_excerpt(w[i]) +
                       ", expected a number in [-1, 1]");
    }
    file.genes.push_back(w[i].get<double>());
  }
  develop::check_weights(file.genes, develop::gene_count(file.encoding), source);
  return file;
}

GenomeFile read_genome_file(const std::string& path) {
  return genome_file_from_json(parse_json(read_text_file(path, "the genome file"), path), path);
}

void write_genome_file(const GenomeFile& genome, const std::string& path) {
  const json j = {{"encoding", develop::kEncodingNames.name(genome.encoding)}, {"weights", genome.genes}};
  write_file_atomic(path, j.dump() + "\n");
}

develop::Genome genome_from_json(const json& j, const std::string& source) {
  const GenomeFile file = genome_file_from_json(j, source);
  if (file.encoding != develop::Encoding::Developmental) {
    throw InputError(source + ": \"encoding\" is \"" + develop::kEncodingNames.name(file.encoding) +
                     "\", expected a \"developmental\" genome");
  }
  return develop::genome_from_weights(file.genes, source);
}

develop::Genome read_genome(const std::string& path) {
  return genome_from_json(parse_json(read_text_file(path, "the genome file"), path), path);
}

void write_genome(const develop::Genome& genome, const std::string& path) {
  write_genome_file({develop::Encoding::Developmental, {genome.begin(), genome.end()}}, path);
}

}  // namespace evovox::io
