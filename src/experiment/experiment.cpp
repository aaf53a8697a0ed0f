#include "experiment/experiment.h"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "experiment/checkpoint.h"
#include "experiment/progress_mode.h"
#include "experiment/robot_problem.h"
#include "experiment/run.h"
#include "base/duration.h"
#include "base/text.h"
#include "exec/evaluation.h"
#include "exec/mpi_backend.h"
#include "exec/thread_pool.h"
#include "io/atomic_file.h"
#include "base/error.h"
#include "io/folder_lock.h"
#include "io/text_file.h"

namespace evovox::experiment {

namespace fs = std::filesystem;

namespace {

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Progress of all runs (called from the runs' threads). Work is counted in evaluations per
// individual: a generation of a two-environment condition weighs twice.
class Progress : public RunObserver {
 public:
  Progress(std::FILE* out, bool terminal, int runs_per_condition, int generations, std::map<std::string, int> weights)
      : out_(out),
        terminal_(terminal),
        runs_(runs_per_condition),
        generations_(generations),
        weights_(std::move(weights)),
        start_(std::chrono::steady_clock::now()) {
    for (const auto& [dir, w] : weights_) total_ += static_cast<double>(w) * (generations + 1);
  }

  void on_start(const RunSpec& spec, int first) override {
    std::lock_guard lock(mutex_);
    done_ += static_cast<double>(weights_.at(spec.dir)) * std::min(first, generations_ + 1);
    if (first > 0) {
      std::string text = "[";
      text += label(spec);
      text += first > generations_ ? "] already complete" : "] resuming after generation ";
      if (first <= generations_) text += std::to_string(first - 1);
      print_line(text, true);
    }
  }

  void on_generation(const GenerationReport& r) override {
    std::lock_guard lock(mutex_);
    const double w = weights_.at(r.spec->dir);
    done_ += w;
    computed_ += w;
    simulations_ += r.counts.simulations;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? simulations_ / elapsed : 0.0;
    std::string best;
    for (std::size_t k = 0; k < r.objectives.size(); ++k) {
      best += ' ';
      best += r.objectives[k];
      best += ' ';
      best += fixed(r.best[k], 4);
    }
    char line[640];
    std::snprintf(line, sizeof line,
                  "[%s] gen %d/%d: %d new (%d simulated, %d cached, %d invalid, %d diverged), front %d, best%s | "
                  "%.0f%% done, %.1f eval/s, %s",
                  label(*r.spec).c_str(), r.generation, generations_, r.counts.evaluated, r.counts.simulations,
                  r.counts.cache_hits, r.counts.invalid, r.counts.diverged, r.front, best.c_str(),
                  total_ > 0 ? 100.0 * done_ / total_ : 100.0, rate, eta_text(elapsed).c_str());
    print_line(line, false);
    if (r.generation == generations_) {
      std::string text = "[";
      text += label(*r.spec);
      text += "] complete: best";
      text += best;
      print_line(text, true);
    }
  }

  void finish() {
    std::lock_guard lock(mutex_);
    if (terminal_ && pending_) std::fputc('\n', out_);
    pending_ = false;
    std::fflush(out_);
  }

 private:
  // With runs side by side, completions start late (every run's generation 0 is in progress at
  // once) and then come steadily: the rate is that of the generations completed after the first
  // completion, so there is no ETA until a second generation is done.
  std::string eta_text(double elapsed) {
    if (first_done_ < 0) {
      first_done_ = elapsed;
      first_work_ = computed_;
      return "ETA when a 2nd generation is done";
    }
    ++measured_;
    const double span = elapsed - first_done_, work = computed_ - first_work_;
    const double eta = span > 0 ? (total_ - done_) * span / work : 0.0;
    return "ETA " + format_duration(eta) + " (rate of " + std::to_string(measured_) + " generation(s) done in " +
           format_duration(span) + ")";
  }

  // A terminal shows generation lines on one updating line and keeps the `permanent` ones.
  void print_line(const std::string& text, bool permanent) {
    if (terminal_) {
      std::fprintf(out_, "\r\033[K%s", text.c_str());
      if (permanent) std::fputc('\n', out_);
      pending_ = !permanent;
    } else {
      std::fprintf(out_, "%s\n", text.c_str());
    }
    std::fflush(out_);
  }
  std::string label(const RunSpec& spec) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, " run %d/%d", spec.index + 1, runs_);
    return to_string(spec.condition) + std::string(buf);
  }

  std::mutex mutex_;
  std::FILE* out_;
  bool terminal_;
  int runs_, generations_;
  std::map<std::string, int> weights_;  // run folder -> evaluations per individual
  double total_ = 0, done_ = 0, computed_ = 0;
  double first_done_ = -1, first_work_ = 0;  // elapsed time and work at the first completion
  int measured_ = 0;                         // generations completed since then
  long simulations_ = 0;
  bool pending_ = false;
  std::chrono::steady_clock::time_point start_;
};

// --stop-after: raises `stop` when the limit has passed, so that every run ends at its next
// generation boundary with its checkpoint written and no run starts after it.
class StopClock {
 public:
  StopClock(double seconds, std::atomic<bool>& stop) {
    if (seconds <= 0) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    thread_ = std::thread([this, deadline, &stop] {
      std::unique_lock lock(mutex_);
      if (!wake_.wait_until(lock, deadline, [this] { return done_; })) {
        fired_ = true;
        stop = true;
      }
    });
  }
  ~StopClock() { cancel(); }
  StopClock(const StopClock&) = delete;
  StopClock& operator=(const StopClock&) = delete;
  // Ends the clock (the runs are over); afterwards fired() says whether the limit stopped them.
  void cancel() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  bool fired() const { return fired_; }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false, fired_ = false;
  std::thread thread_;
};

ProblemFactory or_default(const ProblemFactory& factory) {
  if (factory) return factory;
  return [](const ExperimentConfig& c, const Condition& condition) {
    return std::unique_ptr<evolve::Problem>(std::make_unique<RobotProblem>(c, condition));
  };
}

// The runs in the plan, each refused once (a run given twice would be two writers of one folder).
void check_run_indices(const std::vector<int>& runs, int config_runs) {
  std::vector<char> seen(static_cast<std::size_t>(std::max(config_runs, 0)), 0);
  for (const int r : runs) {
    if (r < 0 || r >= config_runs) {
      throw InputError("--run-index " + std::to_string(r) + ": expected a run from 0 to " +
                       std::to_string(config_runs - 1) + " (experiment.runs = " + std::to_string(config_runs) + ")");
    }
    if (seen[static_cast<std::size_t>(r)]++) throw InputError("--run-index " + std::to_string(r) + ": given twice");
  }
}

// DIR/config.toml is evovox's own (the resolved config); a file of the user's there is not replaced.
void check_config_not_foreign(const fs::path& top, const std::string& text, const OptionNames& names) {
  if (text.rfind(kResolvedHeader, 0) != 0) {
    throw InputError(top.string() + ": exists and was not written by evovox evolve (its first line is not \"" +
                     std::string(kResolvedHeader) + "...\"); choose another " + names.out + ", or move the file");
  }
}

// One experiment per results folder: DIR/config.toml, if there, is this experiment's. Another seed,
// condition or key would mix two experiments in one folder. --resume may extend it (more runs,
// conditions or generations); without --resume only the same config (a job array's other jobs).
void check_same_experiment(const std::string& out, const ExperimentConfig& config, const std::string& resolved,
                           bool resume, const OptionNames& names) {
  const fs::path top = fs::path(out) / "config.toml";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(top, ec))) return;
  const std::string text = io::read_text_file(top.string(), "the results folder's config");
  check_config_not_foreign(top, text, names);
  const std::vector<std::string> differ = incompatible_keys(text, resolved);
  if (!differ.empty()) {
    throw InputError(top.string() + ": was written with a different config (" + key_list(differ) +
                     "): another experiment; give its settings (only experiment.runs, experiment.conditions and "
                     "evolution.generations may change, with " +
                     names.resume + "), or choose another " + names.out);
  }
  const ExperimentConfig old = parse_experiment(text, top.string());
  if (!resume &&
      (old.runs != config.runs || old.conditions != config.conditions || old.generations != config.generations)) {
    throw InputError(top.string() +
                     ": holds this experiment with other experiment.runs, experiment.conditions or "
                     "evolution.generations; pass " +
                     names.resume + " to extend it, or choose another " + names.out);
  }
}

// Every run holds its lock open until the experiment ends, and a run in progress its four results
// files and one being written (a checkpoint, a best robot, segments.csv); stdio, MPI and the
// libraries get a margin. More than RLIMIT_NOFILE (ulimit -n) failed after 1,020 run folders were
// made: checked first, the soft limit raised up to the hard one if that is enough.
void check_open_files(std::size_t runs, int parallel) {
  const rlim_t need = static_cast<rlim_t>(runs) + 6 * static_cast<rlim_t>(parallel) + 64;
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur >= need) return;
  if (limit.rlim_max == RLIM_INFINITY || limit.rlim_max >= need) {
    const struct rlimit raised = {need, limit.rlim_max};
    if (::setrlimit(RLIMIT_NOFILE, &raised) == 0) return;
  }
  throw ResourceError(std::to_string(runs) + " runs need about " + std::to_string(need) +
                      " open files (a lock per run, 6 per run in progress, " + std::to_string(parallel) +
                      " at a time), more than the " + std::to_string(limit.rlim_max) +
                      " that ulimit -n allows: raise it, or split the runs with --run-index (docs/cluster.md)");
}

// Locks the run folders (docs/reliability.md, "Locking"): those that exist (before anything in
// them is read), or with `create`, the rest too, making them.
void lock_runs(const std::vector<std::string>& dirs, bool create, std::vector<io::FolderLock>& locks) {
  for (const std::string& dir : dirs) {
    std::error_code ec;
    const bool exists = fs::is_directory(dir, ec);
    if (exists == create) continue;
    if (create && !fs::create_directories(dir, ec) && ec)
      throw OutputError(dir + ": cannot create the run folder: " + ec.message());
    locks.emplace_back(dir);
  }
}

}  // namespace

ExperimentSummary run_experiment(const ExperimentConfig& config, const ExperimentOptions& options,
                                 const ProblemFactory& factory) {
  const auto t0 = std::chrono::steady_clock::now();
  const ProblemFactory make = or_default(factory);
  std::vector<int> runs = options.run_indices;
  if (runs.empty()) {
    for (int r = 0; r < config.runs; ++r) runs.push_back(r);
  }
  check_run_indices(runs, config.runs);
  const std::string resolved = resolved_toml(config);

  // Every run's spec and problem; then the checks that need no work: existing results and
  // checkpoints (corrupt, foreign, from another config) are refused before anything runs.
  struct Planned {
    RunSpec spec;
    std::shared_ptr<evolve::Problem> problem;
    int problem_index = 0;  // the condition's index: names the problem to MPI workers
  };
  std::vector<Planned> plan;
  for (std::size_t c = 0; c < config.conditions.size(); ++c) {
    const Condition& condition = config.conditions[c];
    std::shared_ptr<evolve::Problem> problem = make(config, condition);
    for (const int r : runs) {
      Planned p;
      p.problem_index = static_cast<int>(c);
      p.spec.dir = (fs::path(options.out) / to_string(condition) / run_folder_name(r)).string();
      p.spec.condition = condition;
      p.spec.index = r;
      p.spec.seed = evolve::run_seed(static_cast<std::uint64_t>(config.seed), r);
      p.spec.afp = effective_afp(config);
      p.spec.algorithm = config.algorithm;
      p.spec.generations = config.generations;
      p.spec.best_robots = config.best_robots;
      p.spec.population_csv = config.population_csv;
      p.spec.config_text = resolved;
      p.spec.names = options.names;
      p.problem = problem;
      plan.push_back(std::move(p));
    }
  }
  // The resources, before any folder is made or locked: the descriptors the plan holds open, and
  // the threads (a thread the system refuses is a ResourceError, not a half-started pool).
  const exec::MpiWorld world = exec::mpi_world();
  const int threads = options.threads > 0 ? options.threads : exec::hardware_threads();
  const int parallel =
      std::max(1, std::min(static_cast<int>(plan.size()),
                           options.parallel_runs > 0 ? options.parallel_runs : 4 * threads * world.size));
  check_open_files(plan.size(), parallel);
  exec::ThreadPool pool(threads);
  std::vector<std::string> run_dirs;
  for (const Planned& p : plan) run_dirs.push_back(p.spec.dir);
  std::vector<io::FolderLock> locks;  // held until the runs end
  lock_runs(run_dirs, false, locks);
  check_same_experiment(options.out, config, resolved, options.resume, options.names);
  for (const Planned& p : plan) {
    const std::string cp = (fs::path(p.spec.dir) / "checkpoint.json").string();
    if (fs::exists(cp)) {
      if (!options.resume) {
        throw InputError(already_holds(p.spec.dir, "a run (checkpoint.json)", options.names));
      }
      const Checkpoint checkpoint = read_checkpoint(cp);
      check_checkpoint(p.spec, checkpoint, p.problem->objective_names().size(), cp);
      check_best_robot_files(p.spec, *p.problem, checkpoint);
    } else if (!options.resume && fs::exists(fs::path(p.spec.dir) / "generations.csv")) {
      throw InputError(already_holds(p.spec.dir, "results (generations.csv)", options.names));
    }
  }

  lock_runs(run_dirs, true, locks);
  for (Planned& p : plan)
    for (const io::FolderLock& lock : locks)
      if (lock.folder() == p.spec.dir) p.spec.lock = &lock;
  // Jobs of a job array (--run-index) write DIR/config.toml at the same time: each through a
  // temporary file of its own (io/atomic_file.h), renamed over the (identical) file.
  io::write_file_atomic((fs::path(options.out) / "config.toml").string(), resolved, io::Links::Refuse);

  // Under MPI, the jobs of every run go to one dispatcher: worker ranks and `threads` threads of
  // rank 0 take them from one queue, costliest first. The pool only develops phenotypes then.
  std::unique_ptr<exec::MpiDispatcher> dispatcher;
  std::vector<exec::JobRunner*> job_runners(config.conditions.size(), nullptr);  // per condition
  if (world.size > 1) {
    dispatcher = std::make_unique<exec::MpiDispatcher>(threads, options.mpi_timeout);
    std::vector<std::vector<std::string>> objectives;  // for messages; the plan is condition by condition
    for (std::size_t c = 0; c < config.conditions.size(); ++c) {
      objectives.push_back(plan[c * runs.size()].problem->objective_names());
    }
    std::vector<std::string> problems;  // the conditions, named in messages
    for (const Condition& c : config.conditions) problems.push_back(to_string(c));
    dispatcher->start(resolved, problems, objectives);
    for (std::size_t c = 0; c < job_runners.size(); ++c) job_runners[c] = &dispatcher->runner(static_cast<int>(c));
  }
  const bool terminal = updating_progress_line(options.progress, ::isatty(::fileno(options.log)) != 0);
  std::map<std::string, int> weights;
  for (const Planned& p : plan) weights[p.spec.dir] = static_cast<int>(p.problem->objective_names().size());
  Progress progress(options.log, terminal, config.runs, config.generations, weights);
  const std::string workers =
      world.size > 1 ? std::to_string(world.size) + " MPI ranks x " + std::to_string(threads) + " thread(s)"
                     : std::to_string(threads) + " thread(s)";
  std::fprintf(options.log,
               "evovox evolve: %zu condition(s) x %zu run(s), population %d, %d generations, %g s per evaluation; "
               "%s, %d run(s) at a time; results in %s\n",
               config.conditions.size(), runs.size(), config.afp.population, config.generations, config.task.duration,
               workers.c_str(), parallel, options.out.c_str());
  std::fflush(options.log);

  // Runs in plan order, `parallel` at a time; the first error stops the others after their
  // generation in progress (each has its checkpoint) and is rethrown.
  std::vector<RunOutcome> outcomes(plan.size());
  std::vector<std::exception_ptr> errors(plan.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::atomic<int> finished{0};
  std::vector<char> started(plan.size(), 0);
  StopClock clock(options.stop_after, stop);
  const auto runner = [&] {
    for (std::size_t i; !stop.load() && (i = next++) < plan.size();) {
      started[i] = 1;
      try {
        exec::EvaluationService service(pool, job_runners[static_cast<std::size_t>(plan[i].problem_index)]);
        outcomes[i] = run_evolution(plan[i].spec, *plan[i].problem, service, options.resume, &progress, &stop);
      } catch (...) {
        errors[i] = std::current_exception();
        stop = true;
      }
    }
    ++finished;
  };
  std::vector<std::thread> threads_of_runs;
  // A thread refused midway: the started runs stop at their generation boundary, checkpointed.
  exec::start_threads(
      threads_of_runs, parallel, runner, [&] { stop = true; },
      std::to_string(parallel) + " runs side by side (--parallel-runs)");
  // The main thread is the only one that calls MPI (MPI_THREAD_FUNNELED).
  if (dispatcher) dispatcher->serve([&] { return finished.load() == parallel; });
  for (std::thread& t : threads_of_runs) t.join();
  clock.cancel();
  dispatcher.reset();
  progress.finish();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }

  ExperimentSummary summary;
  std::vector<std::vector<double>> finals;
  for (std::size_t j = 0; j < outcomes.size(); ++j) {
    const RunOutcome& out = outcomes[j];
    if (!started[j] || out.stopped) ++summary.runs_incomplete;
    if (!started[j]) {  // kept from starting by --stop-after: neither new nor resumed
      finals.emplace_back();
      continue;
    }
    if (out.start == RunStart::Complete) ++summary.runs_complete;
    else if (out.start == RunStart::Resumed) ++summary.runs_resumed;
    else ++summary.runs_computed;
    summary.generations_computed += out.generations_computed;
    finals.push_back(out.best);
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.stopped = clock.fired() && summary.runs_incomplete > 0;

  // Mean final best per condition and objective.
  std::size_t i = 0;
  for (const Condition& condition : config.conditions) {
    const std::vector<std::string> names = plan[i].problem->objective_names();
    std::string text;
    // A run that --stop-after kept from starting has no best (an empty row): it is not counted.
    std::size_t with_best = 0;
    for (std::size_t j = i; j < i + runs.size(); ++j) with_best += !finals[j].empty();
    for (std::size_t k = 0; k < names.size(); ++k) {
      double sum = 0;
      int n = 0;
      for (std::size_t j = i; j < i + runs.size(); ++j) {
        if (k < finals[j].size() && std::isfinite(finals[j][k])) sum += finals[j][k], ++n;
      }
      // No finite best in any run (every robot diverged or was invalid): said, not printed as nan.
      char buf[128];
      if (n) std::snprintf(buf, sizeof buf, "%s%s %.4f", k ? ", " : "", names[k].c_str(), sum / n);
      else std::snprintf(buf, sizeof buf, "%s%s none (no run has a finite best)", k ? ", " : "", names[k].c_str());
      text += buf;
    }
    std::fprintf(options.log, "%s: %s, mean of %zu run(s): %s\n", to_string(condition).c_str(),
                 summary.stopped ? "best fitness so far" : "final best fitness", with_best, text.c_str());
    i += runs.size();
  }
  std::fprintf(options.log,
               "done in %s: %d generation(s) computed (%d run(s) new, %d resumed, %d already "
               "complete); results in %s\n",
               format_duration(summary.wall_s).c_str(), summary.generations_computed, summary.runs_computed,
               summary.runs_resumed, summary.runs_complete, options.out.c_str());
  if (summary.stopped) {
    std::fprintf(options.log,
                 "stopped by %s %s at a generation boundary: %d of %zu run(s) incomplete, "
                 "each at its last checkpoint; continue with %s\n",
                 options.names.stop_after.c_str(), format_duration(options.stop_after).c_str(), summary.runs_incomplete,
                 plan.size(), options.names.resume.c_str());
  }
  std::fflush(options.log);
  return summary;
}

void serve_experiment_worker(int threads, const ProblemFactory& factory) {
  const ProblemFactory make = or_default(factory);
  const auto setup = [&make](const std::string& resolved) {
    // Rank 0's resolved config, not this rank's command line: the ranks cannot disagree.
    const ExperimentConfig config = parse_experiment(resolved, "(the resolved config of MPI rank 0)");
    auto problems = std::make_shared<std::vector<std::unique_ptr<evolve::Problem>>>();
    for (const Condition& condition : config.conditions) problems->push_back(make(config, condition));
    return exec::RemoteEvaluator([problems](const exec::RemoteJob& job) {
      if (job.problem < 0 || static_cast<std::size_t>(job.problem) >= problems->size()) {
        throw std::runtime_error("no problem " + std::to_string(job.problem) + " on this rank");
      }
      const evolve::Problem& problem = *(*problems)[static_cast<std::size_t>(job.problem)];
      if (job.objective < 0 || static_cast<std::size_t>(job.objective) >= problem.objective_names().size()) {
        throw std::runtime_error("no objective " + std::to_string(job.objective) + " on this rank");
      }
      const std::unique_ptr<evolve::Phenotype> p = problem.develop(job.genes);
      // The same genes must grow the same body with the same key as on rank 0 (the same build of
      // evovox on the same kind of machine); anything else would silently change the results.
      if (!p->valid || problem.cache_key(*p, job.objective) != job.key) {
        throw std::runtime_error("this rank grows another body from the job's genes than rank 0 (" +
                                 (p->valid ? "another cache key" : p->invalid_reason) +
                                 "): run the same build of evovox on the same kind of machine on every rank");
      }
      return problem.evaluate(*p, job.objective);
    });
  };
  exec::mpi_serve_worker(threads > 0 ? threads : exec::hardware_threads(), setup);
}

}  // namespace evovox::experiment
