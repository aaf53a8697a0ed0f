// Synthetic results for the report tests: runs whose every generation is given by a function, in
// memory (report::Results) or written as a results folder of generations.csv files.
#pragma once
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "base/text.h"
#include "report/results_reader.h"

namespace evovox::test {

// The best robot of one environment at one generation: fitness and voxel counts (total is their sum).
struct SyntheticBest {
  double fitness = 0.0;
  double hard_muscle = 0.0, soft_muscle = 0.0, bone = 0.0, fat = 0.0;
};
using SyntheticGenerations = std::function<SyntheticBest(int generation, const std::string& env)>;

// Adds a run of `condition` in the environments `envs` with generations 0..last.
inline void add_run(report::Results& results, const std::string& condition, const std::vector<std::string>& envs,
                    int last, const SyntheticGenerations& best) {
  report::RunData run;
  run.condition = condition;
  for (const report::RunData& r : results.runs) run.index += r.condition == condition;
  run.envs = envs;
  for (int g = 0; g <= last; ++g) {
    report::GenerationRow row{g, {}};
    for (const std::string& env : envs) {
      const SyntheticBest b = best(g, env);
      report::EnvGeneration e;
      e.best = e.mean = b.fitness;
      e.counts = {b.hard_muscle + b.soft_muscle + b.bone + b.fat, b.hard_muscle, b.soft_muscle, b.bone, b.fat};
      row.env.push_back(e);
    }
    run.rows.push_back(row);
  }
  if (std::find(results.conditions.begin(), results.conditions.end(), condition) == results.conditions.end())
    results.conditions.push_back(condition);
  results.runs.push_back(run);
}

// Writes each run as DIR/<condition>/run-NNN/generations.csv with the columns the report reads.
inline void write_results(const report::Results& results, const std::filesystem::path& dir) {
  static const char* kCounts[] = {"voxels", "hard_muscle", "soft_muscle", "bone", "fat"};
  for (const report::RunData& run : results.runs) {
    char name[16];
    std::snprintf(name, sizeof name, "run-%03d", run.index);
    const std::filesystem::path folder = dir / run.condition / name;
    std::filesystem::create_directories(folder);
    std::ofstream out(folder / "generations.csv");
    out << "generation";
    for (const std::string& e : run.envs) {
      out << ",best_" << e;
      for (const char* c : kCounts) out << ",best_" << e << "_" << c;
      out << ",mean_" << e;
    }
    out << "\n";
    for (const report::GenerationRow& row : run.rows) {
      out << row.generation;
      for (const report::EnvGeneration& e : row.env) {
        out << ',' << format_double(e.best);
        for (double c : e.counts) out << ',' << format_double(c);
        out << ',' << format_double(e.mean);
      }
      out << "\n";
    }
  }
}

}  // namespace evovox::test
