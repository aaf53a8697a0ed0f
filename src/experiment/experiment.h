// An experiment (docs/evolve.md): every condition × run of a config. Several runs proceed side by
// side, their evaluations sharing one thread pool (a generation of 31 robots of very different
// sizes cannot keep many cores busy alone); each run's files depend only on its own config and
// seed. Results in DIR/<condition>/run-NNN/ (run.h), the resolved config in DIR/config.toml.
// Progress goes to a terminal as one updating line and elsewhere as one plain line per generation.
// Under MPI (exec/mpi_backend.h, docs/cluster.md) rank 0 calls run_experiment, and the runs' jobs
// go to the worker ranks (and rank 0's own threads); every other rank calls serve_experiment_worker.
#pragma once
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/run.h"
#include "evolve/objectives.h"

namespace evovox::experiment {

struct ExperimentOptions {
  std::string out = "results/quick";
  int threads = 0;  // 0: every hardware thread
  bool resume = false;
  std::vector<int> run_indices;  // only these runs of each condition (empty: all)
  int parallel_runs = 0;         // runs in progress at once; 0: min(runs, 4 x threads)
  std::FILE* log = stdout;       // progress and summary
  int progress = -1;             // 1: a terminal's updating line, 0: plain lines, -1: progress_mode.h
  double mpi_timeout = 600.0;    // s: under MPI, the longest wait for one result before aborting
  double stop_after = 0.0;       // s: past this, every run stops at its next generation boundary
                                 // with its checkpoint written, and no run starts (0: no limit)
  OptionNames names;             // how messages name --resume, --out, --stop-after
};

// Makes the problem of one condition (default: RobotProblem).
using ProblemFactory =
    std::function<std::unique_ptr<evolve::Problem>(const ExperimentConfig&, const Condition& condition)>;

struct ExperimentSummary {
  int runs_computed = 0, runs_resumed = 0, runs_complete = 0;  // complete: nothing left to do
  int generations_computed = 0;
  int runs_incomplete = 0;  // runs of the plan not at their last generation when this call ended
  bool stopped = false;     // stop_after passed with runs incomplete: --resume continues them
  double wall_s = 0.0;
};

// Checks everything that can be checked before any work (existing results, checkpoints), then
// runs. Throws InputError.
ExperimentSummary run_experiment(const ExperimentConfig& config, const ExperimentOptions& options,
                                 const ProblemFactory& factory = {});

// A worker rank of an MPI job: receives rank 0's resolved config, makes the same problem per
// condition with `factory` (the same as rank 0's), and evaluates rank 0's jobs on `threads` threads
// (0: every hardware thread) until rank 0 is done. Writes nothing.
void serve_experiment_worker(int threads, const ProblemFactory& factory = {});

}  // namespace evovox::experiment
