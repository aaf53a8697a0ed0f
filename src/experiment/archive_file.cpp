#include "experiment/archive_file.h"

#include <filesystem>

#include "base/text.h"
#include "io/atomic_file.h"

namespace evovox::experiment {

std::string archive_text(const evolve::MapElites& algorithm, const evolve::Problem& problem) {
  const auto& d = algorithm.grid().descriptors;
  CsvRow header;
  header.add("cell").add("bin_" + d[0]).add("bin_" + d[1]).add(d[0]).add(d[1]).add("id").add("birth");
  header.add("elite_fitness").add_each("fitness_", problem.objective_names());
  std::string text = header.line();
  for (const evolve::ArchiveCell& a : algorithm.archive()) {
    CsvRow row;
    row.add(a.cell).add(a.bin[0]).add(a.bin[1]).add(format_double(a.value[0])).add(format_double(a.value[1]));
    row.add(a.elite->id).add(a.elite->birth).add(csv_double(a.fitness));
    for (const double f : a.elite->fitness) row.add(csv_double(f));
    text += row.line();
  }
  return text;
}

void write_archive_file(const std::string& dir, const evolve::Algorithm& algorithm, const evolve::Problem& problem) {
  const auto* map_elites = dynamic_cast<const evolve::MapElites*>(&algorithm);
  if (!map_elites) return;
  io::write_file_atomic((std::filesystem::path(dir) / kArchiveFileName).string(), archive_text(*map_elites, problem),
                        io::Links::Refuse);
}

}  // namespace evovox::experiment
