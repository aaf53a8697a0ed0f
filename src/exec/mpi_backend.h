// The MPI evaluation backend (docs/cluster.md): the same binary under mpirun or srun.
// Rank 0 runs AFP and all the bookkeeping (development, cache, files); the other ranks only
// evaluate. Every rank builds the same problems from rank 0's resolved config, so a job crosses
// ranks as plain data — (problem, objective, cache key, genes) — and its Evaluation comes back bit
// for bit, placed by slot: results never depend on the rank count or on who finished first.
//
// Rank 0: one MpiDispatcher, shared by every run in progress (JobRunner per problem). Its queue
// holds the jobs of all runs, costliest first; a worker rank keeps as many jobs as it has threads,
// and gets the next one when it returns one. Rank 0 evaluates too, with its own `local_threads`
// taking jobs from the same queue. Only the thread that called mpi_init (the main thread) calls MPI
// (serve() on rank 0, mpi_serve_worker elsewhere), so MPI_THREAD_FUNNELED is enough.
//
// Faults: a job whose result does not come back within `timeout_s` makes rank 0 name the rank and
// the job on stderr and call MPI_Abort (exit status non-zero); a rank that dies makes mpirun end the
// whole job. Either way every run keeps its last checkpoint (written atomically), and --resume
// continues. Built without MPI (EVOVOX_MPI off or not found), the world is always {0, 1}, and a
// start by mpirun with several processes is refused (mpi_stub.cpp).
//
// The implementation: mpi_backend.cpp (the process: init, abort, one message), mpi_dispatcher.cpp
// (rank 0), mpi_worker.cpp (the other ranks); the messages are wire.h's (docs/cluster.md, "Style 1:
// one MPI job").
#pragma once
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exec/evaluation.h"

namespace evovox::exec {

struct MpiWorld {
  int rank = 0;
  int size = 1;
};

// Reads one environment variable (std::getenv; tests pass their own).
using EnvLookup = std::function<const char*(const char*)>;
// Whether an MPI launcher (mpirun, mpiexec, srun --mpi=pmix/pmi2) started this process, from its
// environment variables: also with one rank, and in a build without MPI (mpi_launcher.cpp).
bool started_by_mpi_launcher(const EnvLookup& env = std::getenv);

// Initialises MPI (MPI_THREAD_FUNNELED) only when an MPI launcher started this process (mpirun,
// mpiexec, srun: detected by their environment variables), so that a plain `evovox ...` never
// touches MPI. Call once, from main, before any other thread starts.
void mpi_init(int& argc, char**& argv);
// Finalises MPI if mpi_init initialised it.
void mpi_finalize();
MpiWorld mpi_world();
// Prints `message` on stderr and ends every rank of the job (MPI_Abort, exit status 1).
[[noreturn]] void mpi_abort(const std::string& message);

// Rank 0: tells every worker rank that has not been stopped yet to return (idempotent). Rank 0 calls
// it on every way out of a command that workers wait on (done, an error, --print-config).
void mpi_stop_workers();

// A job as it crosses ranks.
struct RemoteJob {
  int problem = 0;  // index of the problem (the condition) in rank 0's setup
  int objective = 0;
  std::uint64_t key = 0;  // rank 0's cache key: the worker checks that its problem agrees
  std::vector<double> genes;
};

// Rank 0's side. Lives for one experiment.
class MpiDispatcher {
 public:
  // local_threads >= 1 evaluation threads on rank 0; timeout_s: the longest wait for one result.
  MpiDispatcher(int local_threads, double timeout_s);
  ~MpiDispatcher();  // stops the local threads and the workers
  MpiDispatcher(const MpiDispatcher&) = delete;
  MpiDispatcher& operator=(const MpiDispatcher&) = delete;

  // Sends `setup` (the resolved config) to every worker rank. For messages: `problems` names the
  // problems (the conditions) in the order of RemoteJob::problem, `objectives` their objectives.
  void start(const std::string& setup, std::vector<std::string> problems,
             std::vector<std::vector<std::string>> objectives);
  // The runner for the jobs of problem `index` (valid as long as the dispatcher).
  JobRunner& runner(int index);
  // Runs the MPI side on the calling (main) thread: hands out jobs, collects results and watches
  // the timeout, until done() is true and no job is left. Then stops the workers.
  void serve(const std::function<bool()>& done);
  // Evaluation threads on all ranks (known once every worker has answered; until then an estimate).
  int threads() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Every other rank: waits for rank 0's setup; make(setup) builds the evaluator of RemoteJobs (it may
// throw: the message goes to rank 0, which aborts the job); runs jobs on `threads` threads until
// rank 0 stops it. Returns at once, without a setup, when rank 0 stops it before starting (an
// error, --print-config).
using RemoteEvaluator = std::function<Evaluation(const RemoteJob&)>;
void mpi_serve_worker(int threads, const std::function<RemoteEvaluator(const std::string& setup)>& make);

}  // namespace evovox::exec
