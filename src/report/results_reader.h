// Reading a results folder of `evovox evolve` (docs/evolve.md "Results"):
// DIR/<condition>/run-NNN/generations.csv and best/<env>/gen-NNNN.json.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "develop/materials.h"

namespace evovox::report {

// Voxel counts of a robot, in the order of the CSV columns (develop::body_traits()): the total, then
// each material of the palette (develop/materials.h).
using Counts = std::array<double, 1 + develop::kMaterialCount>;
// The voxels of the materials that are (or are not) muscles.
inline double voxels_where(const Counts& c, bool muscles) {
  double sum = 0.0;
  for (int m = 0; m < develop::kMaterialCount; ++m)
    if (develop::is_muscle(m) == muscles) sum += c[1 + static_cast<std::size_t>(m)];
  return sum;
}
inline double muscle(const Counts& c) { return voxels_where(c, true); }
inline double passive(const Counts& c) { return voxels_where(c, false); }

// One environment's columns of one generations.csv row; NaN where the field is empty.
struct EnvGeneration {
  double best = 0.0;
  double mean = 0.0;
  Counts counts{};
};

struct GenerationRow {
  int generation = 0;
  std::vector<EnvGeneration> env;  // indexed like RunData::envs
  double population = 0.0;         // individuals kept (MAP-Elites: filled cells); NaN without the column
};

struct RunData {
  std::string condition;
  int index = 0;                                // NNN of run-NNN
  std::string path;                             // the run folder
  std::vector<std::string> envs;                // in objective order (from the mean_<env> columns)
  std::vector<GenerationRow> rows;              // complete rows, in file order
  int env_index(const std::string& env) const;  // -1 if not an environment of the run
};

struct Results {
  std::string dir;
  std::vector<std::string> conditions;            // ground, water, both first, then others by name
  std::vector<RunData> runs;                      // by condition (in that order), then run index
  std::vector<std::string> environments() const;  // every environment of any run, ground and water first
};

// Parses one generations.csv. Throws InputError naming the file (and column) on bad content.
RunData read_run(const std::string& run_dir, const std::string& condition, int index);

// Finds every DIR/<condition>/run-NNN with a generations.csv. Throws InputError if DIR is
// not a folder or holds no run.
Results read_results(const std::string& dir);

// Every run's rows up to generation `last`: the results as they stood then (`evovox report
// --up-to`). True if it left out any row.
bool keep_up_to(Results& results, int last);

// The best robot file of `generation` in `env`: best/<env>/gen-NNNN.json, or, where the run wrote
// only changes (output.best_robots = "changed"), the latest one before it; "" if there is none.
std::string best_robot_path(const RunData& run, const std::string& env, int generation);

}  // namespace evovox::report
