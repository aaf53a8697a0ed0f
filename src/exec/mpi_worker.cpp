// A worker rank of the MPI backend (mpi_serve_worker, mpi_backend.h; docs/evolve.md, "Under
// MPI"): builds its evaluator from rank 0's setup, then evaluates the jobs rank 0 sends on its own
// threads and sends each result back, until rank 0 stops it. Only the main thread calls MPI.
// Compiled only with MPI (EVOVOX_HAVE_MPI).
#ifdef EVOVOX_HAVE_MPI
#include <signal.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <utility>

#include "exec/mpi_backend.h"
#include "exec/mpi_comm.h"
#include "exec/thread_pool.h"

namespace evovox::exec {

namespace {

// Test-only fault injection (tests/experiment/test_mpi.cpp): EVOVOX_MPI_TEST_FAULT=kill:R:B makes
// rank R kill itself (SIGKILL) when the first job of rank 0's batch B or later arrives; hang:R:B
// makes it never answer that job. A batch number, not a job count, so that a test can choose a
// fault that comes after the first checkpoints, however rank 0 happens to share out the jobs.
struct Fault {
  enum Kind { None, Kill, Hang } kind = None;
  std::uint64_t batch = 0;
};
Fault fault_for(int rank) {
  Fault f;
  const char* v = std::getenv("EVOVOX_MPI_TEST_FAULT");
  if (!v) return f;
  char kind[8] = {};
  int r = -1;
  unsigned long long k = 0;
  if (std::sscanf(v, "%7[a-z]:%d:%llu", kind, &r, &k) != 3 || r != rank) return f;
  f.kind = std::strcmp(kind, "kill") == 0 ? Fault::Kill : std::strcmp(kind, "hang") == 0 ? Fault::Hang : Fault::None;
  f.batch = k;
  return f;
}

// Waits for the next message from rank 0, polling (mpi::kPoll).
wire::Bytes wait_for_rank0(MPI_Status& status) {
  for (;;) {
    if (std::optional<wire::Bytes> bytes = mpi::try_receive(0, status)) return std::move(*bytes);
    std::this_thread::sleep_for(mpi::kPoll);
  }
}

// Builds the evaluator from rank 0's setup and tells rank 0 how that went: ready, with the thread
// count, or failed, with why (rank 0 then ends the job; until then this rank waits like an idle
// worker, with no evaluator).
RemoteEvaluator set_up(const std::function<RemoteEvaluator(const std::string&)>& make, const std::string& setup,
                       int threads) {
  try {
    RemoteEvaluator evaluate = make(setup);
    mpi::send(0, wire::kReady, wire::encode_ready(threads));
    return evaluate;
  } catch (const std::exception& e) {
    mpi::send(0, wire::kFailed, wire::encode_failed(e.what()));
    return {};
  }
}

// A job's result message: its Evaluation, or the message of what it threw.
wire::Bytes evaluate_job(const RemoteEvaluator& evaluate, const wire::JobMessage& m) {
  try {
    return wire::encode_result({m.id, false, "", evaluate(m.job)});
  } catch (const std::exception& e) {
    return wire::encode_result({m.id, true, e.what(), {}});
  }
}

// The results the evaluation threads have encoded, until the main thread sends them.
class Outbox {
 public:
  void put(wire::Bytes result) {
    std::lock_guard lock(mutex_);
    results_.push_back(std::move(result));
    arrived_.notify_one();
  }
  // Everything put so far; with nothing there yet and `wait`, first waits up to mpi::kPoll for it.
  std::vector<wire::Bytes> take(bool wait) {
    std::unique_lock lock(mutex_);
    if (results_.empty() && wait) arrived_.wait_for(lock, mpi::kPoll);
    return std::exchange(results_, {});
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<wire::Bytes> results_;
};

// A worker rank once set up: evaluates rank 0's jobs on its pool and sends the results back,
// until rank 0 stops it. Without an evaluator (its setup failed) rank 0 sends it no job.
class WorkerRank {
 public:
  WorkerRank(int threads, RemoteEvaluator evaluate)
      : evaluate_(std::move(evaluate)), fault_(fault_for(mpi_world().rank)), pool_(threads) {}

  void serve() {
    for (bool stop = false; !stop;) {
      stop = receive_jobs();
      for (const wire::Bytes& bytes : outbox_.take(!stop)) mpi::send(0, wire::kResult, bytes);
    }
  }

 private:
  // Posts every job that has arrived to the pool; true once rank 0 has said stop.
  bool receive_jobs() {
    MPI_Status status;
    while (const std::optional<wire::Bytes> bytes = mpi::try_receive(0, status)) {
      if (status.MPI_TAG == wire::kStop) return true;
      if (status.MPI_TAG == wire::kJob) take_job(*bytes);
    }
    return false;
  }

  void take_job(const wire::Bytes& bytes) {
    wire::JobMessage m = wire::decode_job(bytes);
    if (fault_.kind != Fault::None && !faulted_ && m.batch >= fault_.batch) {
      faulted_ = true;
      if (fault_.kind == Fault::Kill) ::raise(SIGKILL);
      return;  // Hang: never answered
    }
    pool_.post([this, m = std::move(m)] { outbox_.put(evaluate_job(evaluate_, m)); });
  }

  const RemoteEvaluator evaluate_;
  const Fault fault_;
  bool faulted_ = false;
  Outbox outbox_;
  ThreadPool pool_;  // last: destroyed first, it finishes what is posted while the rest is there
};

}  // namespace

void mpi_serve_worker(int threads, const std::function<RemoteEvaluator(const std::string& setup)>& make) {
  MPI_Status status;
  const wire::Bytes first = wait_for_rank0(status);
  if (status.MPI_TAG == wire::kStop) return;
  threads = std::max(1, threads);
  WorkerRank worker(threads, set_up(make, wire::decode_setup(first), threads));
  worker.serve();
}

}  // namespace evovox::exec
#endif  // EVOVOX_HAVE_MPI
