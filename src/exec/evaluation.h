// The evaluation service (docs/cluster.md, docs/evolve.md): runs a batch of evaluation jobs — the evaluations of one
// generation — on a thread pool and puts each result into the job's slot, so results never depend
// on the thread count or the finishing order. A job carries a cache key (the developed body's hash
// and everything else its result depends on): a key evaluated before, in this batch or an earlier
// one, is served from the cache and counted as a hit; no key is ever evaluated twice. The jobs that
// do run go to the thread pool, or to another JobRunner (MPI worker ranks, exec/mpi_backend.h).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "exec/thread_pool.h"

namespace evovox::exec {

// The outcome of one evaluation: everything in it must be a pure function of the job's key.
struct Evaluation {
  std::vector<double> values;  // the objective values (empty when diverged)
  bool diverged = false;
  std::string reason;             // why it diverged (step, time, cause)
  std::uint64_t voxel_steps = 0;  // voxels × steps simulated
  friend bool operator==(const Evaluation&, const Evaluation&) = default;
};

struct Job {
  std::uint64_t key = 0;
  std::function<Evaluation()> run;  // a pure function of key; called on some worker thread
  double cost = 0.0;                // expected run time, any unit: the costliest jobs are started first
  // The same job as plain data, for a worker in another process that holds the same problem (MPI):
  // objective `objective` of the phenotype grown from `genes`. Empty genes: it can only run here.
  int objective = 0;
  std::vector<double> genes{};
};

// Runs the jobs that the service decided to run. Thread-safe: the batches of several callers (runs
// side by side) share its workers.
class JobRunner {
 public:
  virtual ~JobRunner() = default;
  // Starts jobs[order[0]], jobs[order[1]], ... as workers come free, stores the result of jobs[i]
  // in results[i] and waits for all of them. If some throw, the others still run, and the
  // exception of the lowest position in `order` is rethrown (as ThreadPool::run does).
  virtual void run(const std::vector<Job>& jobs, const std::vector<std::size_t>& order,
                   std::vector<Evaluation>& results) = 0;
  // Threads that evaluate, in all (for timing.csv).
  virtual int threads() const = 0;
};

// Results by key, in the order they were first stored (so a saved cache is deterministic).
class EvaluationCache {
 public:
  const Evaluation* find(std::uint64_t key) const;
  // Stores a result for a key not in the cache yet (a key already there keeps its result).
  void insert(std::uint64_t key, Evaluation evaluation);
  std::size_t size() const { return entries_.size(); }
  void clear();

  // Insertion order, for checkpoints.
  const std::vector<std::pair<std::uint64_t, Evaluation>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::uint64_t, Evaluation>> entries_;
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

struct BatchResult {
  std::vector<Evaluation> results;  // results[i] belongs to jobs[i]
  std::vector<bool> from_cache;     // true: served from the cache, not run
  std::size_t runs = 0;             // jobs run (distinct new keys)
  std::size_t hits = 0;             // jobs served from the cache: runs + hits = jobs
  std::uint64_t voxel_steps = 0;    // of the jobs run
};

class EvaluationService {
 public:
  // The pool develops phenotypes (callers use pool()); jobs run on `runner` if given, else on it.
  explicit EvaluationService(ThreadPool& pool, JobRunner* runner = nullptr) : pool_(pool), runner_(runner) {}

  // Runs every job whose key is neither in the cache nor held by an earlier job of this batch,
  // in parallel (costliest first), and stores the new results in the cache in job order. Which jobs count as hits is
  // decided before anything runs, in job order. An exception from a job is rethrown (the lowest
  // job's) after the batch, and nothing of the batch is cached then.
  BatchResult evaluate(const std::vector<Job>& jobs);

  EvaluationCache& cache() { return cache_; }
  const EvaluationCache& cache() const { return cache_; }
  ThreadPool& pool() { return pool_; }
  // The threads that run jobs: the runner's, else the pool's.
  int threads() const { return runner_ ? runner_->threads() : pool_.threads(); }

  // Totals over the service's life (not saved in checkpoints).
  std::size_t total_runs() const { return total_runs_; }
  std::size_t total_hits() const { return total_hits_; }

 private:
  ThreadPool& pool_;
  JobRunner* runner_;
  EvaluationCache cache_;
  std::size_t total_runs_ = 0, total_hits_ = 0;
};

}  // namespace evovox::exec
