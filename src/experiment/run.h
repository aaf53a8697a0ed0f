// One evolutionary run and its folder (docs/evolve.md): DIR/<condition>/run-NNN/ with
//   config.toml        the resolved config (and the run's condition, index and seed, as comments)
//   generations.csv    one row per generation
//   individuals.csv    one row per evaluated individual
//   population.csv     the population after each generation, with its non-dominated set
//   timing.csv         wall times and throughput: the only machine-dependent file
//   best/<objective>/gen-NNNN.json   the best robot of each generation per environment
//   archive.csv        MAP-Elites only: the archive after the last generation (archive_file.h)
//   checkpoint.json    written atomically after every generation
// A run continues from its checkpoint when asked to resume: the results files are checked against
// the checkpoint and cut back to it, so a killed and resumed run leaves files byte-identical to an
// uninterrupted one. docs/evolve.md describes every column.
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "evolve/afp.h"
#include "evolve/make_algorithm.h"
#include "experiment/config.h"
#include "evolve/generation.h"
#include "evolve/objectives.h"
#include "exec/evaluation.h"
#include "io/folder_lock.h"

namespace evovox::experiment {

// How the front end running an experiment spells the options its messages point to: the program's
// flags by default, the Python module's arguments in python/bind_experiment.cpp.
struct OptionNames {
  std::string resume = "--resume", out = "--out", stop_after = "--stop-after";
};

// "DIR: already holds WHAT; pass --resume to continue the run, or choose another --out", in `names`.
std::string already_holds(const std::string& dir, const std::string& what, const OptionNames& names);

struct RunSpec {
  std::string dir;                                  // the run folder
  Condition condition = named_condition("ground");  // recorded (its name) and checked on resume
  int index = 0;
  std::uint64_t seed = 0;             // the run seed (evolve::run_seed(experiment seed, index))
  evolve::AfpConfig afp;              // the variation every algorithm shares
  evolve::AlgorithmConfig algorithm;  // evolution.algorithm and its keys
  int generations = 0;                // generations after generation 0
  BestRobots best_robots = BestRobots::Every;
  bool population_csv = true;
  std::string config_text;  // the resolved config: compared with a checkpoint's on resume
  OptionNames names;        // for messages
  // The run folder's lock, checked before each generation's files are written (null: none).
  const io::FolderLock* lock = nullptr;
};

struct GenerationReport {
  const RunSpec* spec = nullptr;
  int generation = 0;
  evolve::GenerationCounts counts;
  evolve::SelectionStats selection;
  int front = 0;                        // non-dominated individuals in the population
  std::vector<double> best;             // per objective: the population's best fitness (NaN: none)
  std::vector<std::string> objectives;  // their names
  double wall_s = 0.0;                  // this generation
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Called once before the first generation is computed; `first` is the generation it starts at
  // (0 fresh, k + 1 after a checkpoint at k; > generations when the run was already complete).
  virtual void on_start(const RunSpec&, int /*first*/) {}
  virtual void on_generation(const GenerationReport&) {}
};

enum class RunStart { Fresh, Resumed, Complete };

struct RunOutcome {
  RunStart start = RunStart::Fresh;
  int first_generation = 0;  // the first generation computed by this call
  int generations_computed = 0;
  bool stopped = false;      // ended early by `stop`
  std::vector<double> best;  // final best fitness per objective
};

// Runs (or, with resume, continues) one run. Without `resume`, a folder that already holds a
// checkpoint or results is refused. With it, a folder without a checkpoint starts afresh, and a
// checkpoint is continued after checking that it is intact and agrees with `spec` (condition,
// index, seed, every config key but experiment.runs, experiment.conditions and
// evolution.generations). Throws InputError with a clear message otherwise.
// `stop`, when given and set (by another thread), ends the run after the generation in progress:
// its checkpoint is written, so a later --resume continues it.
RunOutcome run_evolution(const RunSpec& spec, const evolve::Problem& problem, exec::EvaluationService& service,
                         bool resume, RunObserver* observer = nullptr, const std::atomic<bool>* stop = nullptr);

struct Checkpoint;
// Throws InputError unless checkpoint `cp` (read from `path`) can be continued under `spec`
// with `objectives` objectives: the same condition, index and seed, a compatible config, and a
// generation not beyond spec.generations.
void check_checkpoint(const RunSpec& spec, const Checkpoint& cp, std::size_t objectives, const std::string& path);

// Resuming: every best-robot file the checkpoint's generations promise (output.best_robots and
// generations.csv's best_<objective>_id say which) is there and reads back; throws InputError
// naming the file. A problem that writes no robot files promises none.
void check_best_robot_files(const RunSpec& spec, const evolve::Problem& problem, const Checkpoint& cp);

// The name of run folder `index`: "run-000".
std::string run_folder_name(int index);

}  // namespace evovox::experiment
