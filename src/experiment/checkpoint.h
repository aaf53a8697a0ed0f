// The checkpoint of a run (docs/evolve.md): everything needed to continue it exactly — the
// algorithm's state (generation, next id, the population — MAP-Elites: the archive's elites — with
// genomes, ages, traits and fitnesses), the evaluation
// cache, the resolved config, and the length and hash of every results file at that generation.
// JSON with a checksum over its content, written atomically (temp + fsync + rename) after every
// generation. A file that does not parse, lacks a field, has another format or version, or whose
// checksum does not match is refused with a message naming the file.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "evolve/individual.h"
#include "experiment/condition.h"
#include "experiment/results_file.h"
#include "exec/evaluation.h"

namespace evovox::experiment {

inline constexpr const char* kCheckpointFormat = "evovox-checkpoint";
inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  std::string condition = "ground";  // the condition's name
  int run = 0;
  std::uint64_t seed = 0;
  std::string config;  // the resolved config of the run (TOML)
  int generation = 0;  // the last completed generation
  std::uint64_t next_id = 0;
  std::vector<evolve::Individual> population;
  std::vector<std::pair<std::uint64_t, exec::Evaluation>> cache;  // insertion order
  std::map<std::string, FileMark> files;                          // results file name -> mark
  std::vector<std::int64_t> last_best;  // per objective: the id of the best robot last written
};

std::string checkpoint_text(const Checkpoint& checkpoint);
// Throws InputError naming `path` for a corrupt or foreign file.
Checkpoint parse_checkpoint(const std::string& text, const std::string& path);
Checkpoint read_checkpoint(const std::string& path);
void write_checkpoint(const Checkpoint& checkpoint, const std::string& path);  // atomic

}  // namespace evovox::experiment
