// archive.csv of a MAP-Elites run (docs/algorithms.md): the archive after the last generation, one
// row per filled cell in cell order — the cell, its bins, the elite's descriptors, id, birth, elite
// fitness and fitness per objective. Rewritten atomically after every generation (and on resume, from
// the checkpoint), so it always matches a complete generation.
#pragma once
#include <string>

#include "evolve/algorithm.h"
#include "evolve/map_elites.h"
#include "evolve/objectives.h"

namespace evovox::experiment {

inline constexpr const char* kArchiveFileName = "archive.csv";

// The text of archive.csv.
std::string archive_text(const evolve::MapElites& algorithm, const evolve::Problem& problem);

// Writes DIR/archive.csv when `algorithm` is MAP-Elites; does nothing otherwise.
void write_archive_file(const std::string& dir, const evolve::Algorithm& algorithm, const evolve::Problem& problem);

}  // namespace evovox::experiment
