// Rank 0's side of the MPI backend (MpiDispatcher, mpi_backend.h; docs/evolve.md, "Under MPI"):
// one queue of the jobs of every run in progress, costliest first, emptied by rank 0's own
// evaluation threads and by the worker ranks; results go into their batch's slots, whoever ran
// them. Only the main thread calls MPI (serve()). Compiled only with MPI (EVOVOX_HAVE_MPI).
#ifdef EVOVOX_HAVE_MPI
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <queue>
#include <stdexcept>

#include "base/text.h"
#include "exec/mpi_backend.h"
#include "exec/mpi_comm.h"
#include "exec/thread_pool.h"

namespace evovox::exec {

namespace {

using Clock = std::chrono::steady_clock;

// One caller's jobs (JobRunner::run): where their results go, and how many are still out.
struct Batch {
  const std::vector<Job>* jobs = nullptr;
  const std::vector<std::size_t>* order = nullptr;
  std::vector<Evaluation>* results = nullptr;
  int problem = 0;
  std::uint64_t number = 0;  // from 1, in the order batches are queued (wire::JobMessage::batch)
  std::size_t remaining = 0;
  std::size_t error_pos = SIZE_MAX;
  std::exception_ptr error;
  std::condition_variable done;
  const Job& job(std::size_t pos) const { return (*jobs)[(*order)[pos]]; }
};

// One job of a batch waiting in the queue: the costliest first, then in order of arrival.
struct Item {
  Batch* batch = nullptr;
  std::size_t pos = 0;  // in batch->order
  double cost = 0.0;
  std::uint64_t seq = 0;
};
struct LaterFirst {
  bool operator()(const Item& a, const Item& b) const { return a.cost != b.cost ? a.cost < b.cost : a.seq > b.seq; }
};

}  // namespace

struct MpiDispatcher::State {
  struct Runner : JobRunner {
    State* state = nullptr;
    int problem = 0;
    void run(const std::vector<Job>& jobs, const std::vector<std::size_t>& order,
             std::vector<Evaluation>& results) override {
      state->run_batch(problem, jobs, order, results);
    }
    int threads() const override { return state->threads(); }
  };
  struct Worker {
    bool ready = false;
    int threads = 0;
    int busy = 0;
  };
  struct InFlight {
    Item item;
    int rank = 0;
    Clock::time_point sent;
  };
  struct PendingSend {
    MPI_Request request = MPI_REQUEST_NULL;
    wire::Bytes bytes;  // alive until the send completes
  };

  State(int local_threads, double timeout_s)
      : timeout_s(timeout_s), workers(static_cast<std::size_t>(std::max(1, mpi_world().size))), pool(local_threads) {}

  double timeout_s;
  std::vector<std::string> problems;
  std::vector<std::vector<std::string>> objectives;
  std::list<Runner> runners;  // stable addresses

  std::mutex mutex;
  std::condition_variable queued;  // the dispatcher: items queued
  std::priority_queue<Item, std::vector<Item>, LaterFirst> queue;
  std::uint64_t next_seq = 0;
  std::uint64_t batches = 0;

  // Touched by the MPI (main) thread only.
  std::vector<Worker> workers;  // by rank; [0] unused
  std::map<std::uint64_t, InFlight> in_flight;
  std::uint64_t next_id = 0;
  std::list<PendingSend> sends;
  Clock::time_point started;

  std::atomic<int> ready_workers{0}, worker_threads{0};
  // Rank 0's evaluation threads. Last: destroyed first, it runs what is posted while the queue is
  // still there.
  ThreadPool pool;

  int threads() const {
    const int others = mpi_world().size - 1;
    return pool.threads() + (ready_workers.load() == others ? worker_threads.load() : pool.threads() * others);
  }

  // Called with `mutex` held: the result (or the error) of an item, into its batch's slot.
  void complete(const Item& item, Evaluation&& e, std::exception_ptr error) {
    Batch& b = *item.batch;
    if (error) {
      if (item.pos < b.error_pos) {
        b.error = error;
        b.error_pos = item.pos;
      }
    } else {
      (*b.results)[(*b.order)[item.pos]] = std::move(e);
    }
    if (--b.remaining == 0) b.done.notify_all();
  }

  // The costliest job queued, taken off the queue; none when the queue is empty.
  std::optional<Item> take_next() {
    std::lock_guard lock(mutex);
    if (queue.empty()) return std::nullopt;
    const Item item = queue.top();
    queue.pop();
    return item;
  }

  void run_batch(int problem, const std::vector<Job>& jobs, const std::vector<std::size_t>& order,
                 std::vector<Evaluation>& results) {
    if (order.empty()) return;
    for (const std::size_t i : order) {
      if (jobs[i].genes.empty()) throw std::logic_error("MpiDispatcher: a job without genes cannot cross ranks");
    }
    Batch b;
    b.jobs = &jobs;
    b.order = &order;
    b.results = &results;
    b.problem = problem;
    b.remaining = order.size();
    std::unique_lock lock(mutex);
    b.number = ++batches;
    for (std::size_t pos = 0; pos < order.size(); ++pos) queue.push({&b, pos, jobs[order[pos]].cost, next_seq++});
    queued.notify_one();
    lock.unlock();
    // One task of rank 0's pool per job queued: each takes the costliest job left when it starts,
    // of any batch, or none if the worker ranks took them all (they empty the same queue).
    for (std::size_t pos = 0; pos < order.size(); ++pos) pool.post([this] { run_next_here(); });
    lock.lock();
    b.done.wait(lock, [&] { return b.remaining == 0; });
    if (b.error) std::rethrow_exception(b.error);
  }

  // A task of rank 0's pool: runs the costliest job queued, if any, into its batch's slot.
  void run_next_here() {
    const std::optional<Item> item = take_next();
    if (!item) return;
    Evaluation e;
    std::exception_ptr error;
    try {
      e = item->batch->job(item->pos).run();
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    complete(*item, std::move(e), error);
  }

  void isend(int rank, wire::Tag tag, wire::Bytes bytes) {
    PendingSend& s = sends.emplace_back();
    s.bytes = std::move(bytes);
    MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD, &s.request);
  }
  void test_sends() {
    for (auto it = sends.begin(); it != sends.end();) {
      int flag = 0;
      MPI_Test(&it->request, &flag, MPI_STATUS_IGNORE);
      it = flag ? sends.erase(it) : std::next(it);
    }
  }

  // The job as the user knows it, for messages: its condition, objective and body.
  std::string job_text(const InFlight& f) const {
    const Job& job = f.item.batch->job(f.item.pos);
    const auto p = static_cast<std::size_t>(f.item.batch->problem);
    const auto k = static_cast<std::size_t>(job.objective);
    const std::string objective =
        p < objectives.size() && k < objectives[p].size() ? objectives[p][k] : std::to_string(job.objective);
    return "job (condition " + (p < problems.size() ? problems[p] : std::to_string(p)) + ", " + objective + ", body " +
           hex64(job.key) + ")";
  }

  void handle(const MPI_Status& status, const wire::Bytes& bytes) {
    const int rank = status.MPI_SOURCE;
    if (status.MPI_TAG == wire::kReady) {
      on_ready(rank, wire::decode_ready(bytes));
    } else if (status.MPI_TAG == wire::kFailed) {
      mpi_abort("MPI rank " + std::to_string(rank) + " could not start: " + wire::decode_failed(bytes));
    } else if (status.MPI_TAG == wire::kResult) {
      on_result(rank, wire::decode_result(bytes));
    }
  }

  void on_ready(int rank, int threads) {
    Worker& w = workers[static_cast<std::size_t>(rank)];
    w.ready = true;
    w.threads = threads;
    worker_threads += w.threads;
    ++ready_workers;
  }

  void on_result(int rank, wire::ResultMessage&& m) {
    const auto it = in_flight.find(m.id);
    if (it == in_flight.end() || it->second.rank != rank) {
      mpi_abort("MPI rank " + std::to_string(rank) + " returned a job it was not given (" + std::to_string(m.id) + ")");
    }
    const Item item = it->second.item;
    std::exception_ptr error;
    if (m.failed) {
      const std::string where = "MPI rank " + std::to_string(rank) + ", " + job_text(it->second) + ": ";
      error = std::make_exception_ptr(std::runtime_error(where + m.error));
    }
    in_flight.erase(it);
    --workers[static_cast<std::size_t>(rank)].busy;
    std::lock_guard lock(mutex);
    complete(item, std::move(m.evaluation), error);
  }

  // Fills the free threads of the ready workers, costliest job first.
  void assign() {
    for (int rank = 1; rank < mpi_world().size; ++rank) {
      Worker& w = workers[static_cast<std::size_t>(rank)];
      while (w.ready && w.busy < w.threads) {
        const std::optional<Item> item = take_next();
        if (!item) return;
        send_job(rank, *item);
        ++w.busy;
      }
    }
  }

  void send_job(int rank, const Item& item) {
    const Job& job = item.batch->job(item.pos);
    wire::JobMessage m;
    m.id = next_id++;
    m.batch = item.batch->number;
    m.job = {item.batch->problem, job.objective, job.key, job.genes};
    in_flight[m.id] = {item, rank, Clock::now()};
    isend(rank, wire::kJob, wire::encode_job(m));
  }

  [[noreturn]] void time_out(const std::string& what) const {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g s", timeout_s);
    mpi_abort(what + " within " + limit +
              " (--mpi-timeout); ending the MPI job. The last checkpoint of every run is intact: rerun the same "
              "command with --resume to continue");
  }

  void check_timeouts() const {
    const auto now = Clock::now();
    const auto late = [&](Clock::time_point since) {
      return std::chrono::duration<double>(now - since).count() > timeout_s;
    };
    for (const auto& [id, f] : in_flight) {
      if (late(f.sent)) time_out("MPI rank " + std::to_string(f.rank) + " did not return its " + job_text(f));
    }
    if (late(started)) {
      for (int rank = 1; rank < mpi_world().size; ++rank) {
        if (!workers[static_cast<std::size_t>(rank)].ready) {
          time_out("MPI rank " + std::to_string(rank) + " did not answer rank 0's setup");
        }
      }
    }
  }

  // Handles every message that has arrived. A malformed one leaves nothing sensible to do.
  void receive_all() {
    MPI_Status status;
    while (const std::optional<wire::Bytes> bytes = mpi::try_receive(MPI_ANY_SOURCE, status)) {
      try {
        handle(status, *bytes);
      } catch (const std::exception& e) {
        mpi_abort("MPI rank 0, a message from rank " + std::to_string(status.MPI_SOURCE) + ": " + e.what());
      }
    }
  }

  // Every job is back and done() says no more will come.
  bool finished(const std::function<bool()>& done) {
    if (!in_flight.empty() || !done()) return false;
    std::lock_guard lock(mutex);
    return queue.empty();
  }
};

MpiDispatcher::MpiDispatcher(int local_threads, double timeout_s) {
  if (local_threads < 1) throw std::invalid_argument("MpiDispatcher: local_threads must be >= 1");
  state_ = std::make_unique<State>(local_threads, timeout_s);
}

MpiDispatcher::~MpiDispatcher() {
  state_.reset();  // ends rank 0's evaluation threads first
  mpi_stop_workers();
}

void MpiDispatcher::start(const std::string& setup, std::vector<std::string> problems,
                          std::vector<std::vector<std::string>> objectives) {
  State& s = *state_;
  s.problems = std::move(problems);
  s.objectives = std::move(objectives);
  s.started = Clock::now();
  for (int rank = 1; rank < mpi_world().size; ++rank) s.isend(rank, wire::kSetup, wire::encode_setup(setup));
}

JobRunner& MpiDispatcher::runner(int index) {
  for (State::Runner& r : state_->runners) {
    if (r.problem == index) return r;
  }
  State::Runner& r = state_->runners.emplace_back();
  r.state = state_.get();
  r.problem = index;
  return r;
}

int MpiDispatcher::threads() const { return state_->threads(); }

void MpiDispatcher::serve(const std::function<bool()>& done) {
  State& s = *state_;
  for (;;) {
    s.receive_all();
    s.assign();
    s.test_sends();
    s.check_timeouts();
    if (s.finished(done)) break;
    std::unique_lock lock(s.mutex);
    s.queued.wait_for(lock, mpi::kPoll);
  }
  while (!s.sends.empty()) s.test_sends();
  mpi_stop_workers();
}

}  // namespace evovox::exec
#endif  // EVOVOX_HAVE_MPI
