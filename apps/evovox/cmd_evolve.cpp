// `evovox evolve`: runs an experiment of Age-Fitness Pareto Optimization (docs/evolve.md). With no
// arguments it runs the quick experiment (configs/quick.toml; built in, if that file is not there)
// into results/quick. Under mpirun (docs/cluster.md) rank 0 does all of that and the other ranks
// only evaluate its jobs.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "checks.h"
#include "commands.h"
#include "config_options.h"
#include "exit_codes.h"
#include "experiment/config.h"
#include "experiment/experiment.h"
#include "experiment/launch.h"
#include "exec/mpi_backend.h"
#include "base/error.h"
#include "exec/thread_pool.h"

namespace evovox::app {

namespace {

struct EvolveOptions {
  ConfigOptions config;
  int runs = 0;
  std::string out;
  int threads = 0;
  bool resume = false;
  std::vector<int> run_index;
  int parallel_runs = 0;
  bool print_config = false;
  bool list_keys = false;
  double mpi_timeout = 600.0;
  std::optional<std::string> stop_after;  // given, even empty: checked
  task::WorkLimits limits;
};

void run_evolve(const EvolveOptions& o) {
  const exec::MpiWorld world = exec::mpi_world();
  if (world.rank != 0) {
    // An MPI worker: the config and the jobs come from rank 0, which also reports every error.
    experiment::serve_experiment_worker(o.threads);
    return;
  }
  // Rank 0 of an MPI job releases the waiting workers on every way out (done, error, --print-config).
  struct StopWorkers {
    ~StopWorkers() { exec::mpi_stop_workers(); }
  } stop_workers;
  if (o.list_keys) return print_config_keys();
  std::vector<std::string> overrides = o.config.sets;
  if (o.runs > 0) overrides.push_back("experiment.runs=" + std::to_string(o.runs));
  const experiment::NamedConfig named = experiment::load_config_or_quick(o.config.config, overrides);
  const experiment::ExperimentConfig& config = named.config;
  if (o.print_config) {
    std::fputs(experiment::resolved_toml(config).c_str(), stdout);
    return;
  }
  experiment::check_evaluation_work(config, o.threads, o.limits);
  experiment::ExperimentOptions options;
  if (o.stop_after) options.stop_after = experiment::stop_after_seconds(*o.stop_after, "--stop-after");
  options.out = o.out.empty() ? "results/" + named.name : o.out;
  options.threads = o.threads;
  options.resume = o.resume;
  options.run_indices = o.run_index;
  options.parallel_runs = o.parallel_runs;
  options.mpi_timeout = o.mpi_timeout;
  const experiment::ExperimentSummary summary = experiment::run_experiment(config, options);
  // Not a failure: the runs are sound and --resume continues them (README, "Exit codes").
  if (summary.stopped) throw CLI::RuntimeError(kExitIncomplete);
}

}  // namespace

void add_evolve_command(CLI::App& app) {
  auto options = std::make_shared<EvolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evolve",
      "Evolve robots with Age-Fitness Pareto Optimization (docs/model.md §6); no arguments: the quick "
      "experiment into results/quick");
  add_config_options(cmd, options->config, "experiment file (TOML); default configs/quick.toml");
  cmd->add_option("--runs", options->runs, "runs per condition (the same as --set experiment.runs=R)")
      ->check(positive_integer());
  cmd->add_option("--out", options->out, "results folder; default results/<config name>");
  cmd->add_option("--threads", options->threads, "evaluation threads; default: every hardware thread")
      ->check(positive_integer());
  cmd->add_flag("--resume", options->resume,
                "continue the runs in --out from their checkpoints (runs without one start afresh)");
  cmd->add_option("--run-index", options->run_index,
                  "run only this run (0-based) of each condition, e.g. from a job array; repeatable")
      ->check(non_negative_integer());
  cmd->add_option("--parallel-runs", options->parallel_runs,
                  "runs in progress at once, sharing the threads; default min(runs, 4 x threads)")
      ->check(positive_integer());
  cmd->add_option("--mpi-timeout", options->mpi_timeout,
                  "under mpirun: seconds rank 0 waits for one result before it names the rank and ends the job "
                  "(default 600)")
      ->check(finite_positive());
  cmd->add_option("--stop-after", options->stop_after,
                  "stop at the first generation boundary past this time (2h30m, 90m, 600s), every run "
                  "checkpointed, with exit status 6; --resume continues");
  cmd->add_flag("--print-config", options->print_config, "print the resolved config and exit");
  cmd->add_flag("--list-keys", options->list_keys, "list every config key with its default and range, and exit");
  add_work_limits(cmd, options->limits);
  cmd->callback([options] { run_evolve(*options); });
}

}  // namespace evovox::app
