// Genome files (docs/develop.md): {"encoding": "developmental" | "cppn", "weights": [numbers in
// [-1, 1]]}: 245 weights in develop::Genome order, or the CPPN's 157 in develop/cppn.h order. A file
// without "encoding" (written before there was a choice) is developmental. Errors are InputErrors
// naming the file.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "develop/config.h"
#include "develop/genome.h"

namespace evovox::io {

struct GenomeFile {
  develop::Encoding encoding = develop::Encoding::Developmental;
  std::vector<double> genes;  // develop::gene_count(encoding) values
  friend bool operator==(const GenomeFile&, const GenomeFile&) = default;
};

GenomeFile genome_file_from_json(const nlohmann::json& j, const std::string& source);
GenomeFile read_genome_file(const std::string& path);
void write_genome_file(const GenomeFile& genome, const std::string& path);  // atomic

// A developmental genome file ("encoding" absent or "developmental").
develop::Genome genome_from_json(const nlohmann::json& j, const std::string& source);
develop::Genome read_genome(const std::string& path);
void write_genome(const develop::Genome& genome, const std::string& path);  // atomic

}  // namespace evovox::io
