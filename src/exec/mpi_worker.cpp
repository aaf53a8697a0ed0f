// A worker rank of the MPI backend (mpi_serve_worker, mpi_backend.h; docs/evolve.md, "Under
// MPI"): builds its evaluator from rank 0's setup, then evaluates the jobs rank 0 sends on its own
// threads and sends each result back, until rank 0 stops it. Only the main thread calls MPI.
// Compiled only with MPI (EVOVOX_HAVE_MPI).
#ifdef EVOVOX_HAVE_MPI
#include <signal.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

#include "exec/mpi_backend.h"
#include "exec/mpi_comm.h"

namespace evovox::exec {

namespace {

// Test-only fault injection (tests/exec/test_mpi.cpp): EVOVOX_MPI_TEST_FAULT=kill:R:K makes rank R
// kill itself (SIGKILL) when its K-th job arrives; hang:R:K makes it never answer its K-th job.
struct Fault {
  enum Kind { None, Kill, Hang } kind = None;
  std::uint64_t job = 0;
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
  f.job = k;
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
  wire::ResultMessage result;
  result.id = m.id;
  try {
    result.evaluation = evaluate(m.job);
  } catch (const std::exception& e) {
    result.failed = true;
    result.error = e.what();
  }
  return wire::encode_result(result);
}

}  // namespace

void mpi_serve_worker(int threads, const std::function<RemoteEvaluator(const std::string& setup)>& make) {
  if (threads < 1) threads = 1;
  const Fault fault = fault_for(mpi_world().rank);

  MPI_Status status;
  const wire::Bytes first = wait_for_rank0(status);
  if (status.MPI_TAG == wire::kStop) return;
  const RemoteEvaluator evaluate = set_up(make, wire::decode_setup(first), threads);

  std::mutex mutex;
  std::condition_variable work, finished;
  std::deque<wire::JobMessage> jobs;
  std::vector<wire::Bytes> results;
  bool stopping = false;
  const auto loop = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      work.wait(lock, [&] { return stopping || !jobs.empty(); });
      if (jobs.empty()) return;
      const wire::JobMessage m = std::move(jobs.front());
      jobs.pop_front();
      lock.unlock();
      wire::Bytes bytes = evaluate_job(evaluate, m);
      lock.lock();
      results.push_back(std::move(bytes));
      finished.notify_one();
    }
  };
  std::vector<std::thread> pool;
  if (evaluate) {
    for (int i = 0; i < threads; ++i) pool.emplace_back(loop);
  }

  std::uint64_t received = 0;
  bool stop = false;
  while (!stop) {
    while (!stop) {
      const std::optional<wire::Bytes> bytes = mpi::try_receive(0, status);
      if (!bytes) break;
      if (status.MPI_TAG == wire::kStop) {
        stop = true;
      } else if (status.MPI_TAG == wire::kJob) {
        ++received;
        if (fault.kind == Fault::Kill && received == fault.job) ::raise(SIGKILL);
        if (fault.kind == Fault::Hang && received == fault.job) continue;
        wire::JobMessage m = wire::decode_job(*bytes);
        std::lock_guard lock(mutex);
        jobs.push_back(std::move(m));
        work.notify_one();
      }
    }
    std::vector<wire::Bytes> done;
    {
      std::unique_lock lock(mutex);
      if (results.empty() && !stop) finished.wait_for(lock, mpi::kPoll);
      done.swap(results);
    }
    for (const wire::Bytes& bytes : done) mpi::send(0, wire::kResult, bytes);
  }
  {
    std::lock_guard lock(mutex);
    stopping = true;
  }
  work.notify_all();
  for (std::thread& t : pool) t.join();
}

}  // namespace evovox::exec
#endif  // EVOVOX_HAVE_MPI
