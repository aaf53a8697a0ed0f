// Genome files (docs/develop.md): {"weights": [245 numbers in [-1, 1]]}, in develop::Genome order.
// Errors are InputErrors naming the file.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "develop/genome.h"

namespace evovox::io {

develop::Genome genome_from_json(const nlohmann::json& j, const std::string& source);
develop::Genome read_genome(const std::string& path);
void write_genome(const develop::Genome& genome, const std::string& path);  // atomic

}  // namespace evovox::io
