// The MPI backend (mpi_backend.h); compiled into something only when CMake found MPI
// (EVOVOX_HAVE_MPI), else mpi_stub.cpp stands in.
#ifdef EVOVOX_HAVE_MPI
#include "exec/mpi_backend.h"

#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <list>
#include <map>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <thread>

namespace evovox::exec {

namespace {

using Clock = std::chrono::steady_clock;

// Message tags. Rank 0 -> worker: kSetup (the config text), kJob, kStop. Worker -> rank 0: kReady
// (its thread count), kFailed (why it could not set up), kResult.
enum Tag : int { kSetup = 1, kStop, kReady, kFailed, kJob, kResult };

// An idle rank waits this long between looks at its messages: OpenMPI's blocking receive spins a
// core, which would take it from the evaluations of the ranks sharing it.
constexpr auto kPoll = std::chrono::milliseconds(1);

bool g_initialised = false;
bool g_workers_stopped = false;
MpiWorld g_world;

bool launched_by_mpi() {
  // Open MPI's mpirun, PMIx (mpirun 4+, srun --mpi=pmix), PMI-1/2 (srun, MPICH's hydra).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

// Rank 0 is ended with SIGTERM when mpirun ends the job (another rank died) or a scheduler's time
// limit is reached: say what that means for the results before going.
void on_sigterm(int) {
  static const char text[] =
      "evovox: terminated (SIGTERM: the MPI job is being ended; if a rank died, mpirun names it). The last "
      "checkpoint of every run is intact: rerun the same command with --resume to continue.\n";
  const ssize_t ignored = ::write(STDERR_FILENO, text, sizeof text - 1);
  (void)ignored;
  ::signal(SIGTERM, SIG_DFL);
  ::raise(SIGTERM);
}

// Flat messages: fixed-size fields copied as bytes (every rank runs the same binary on the same kind
// of machine), so doubles cross ranks bit for bit.
class Writer {
 public:
  template <class T>
  Writer& put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
    return *this;
  }
  Writer& put_doubles(const std::vector<double>& v) {
    put(static_cast<std::uint32_t>(v.size()));
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(double));
    return *this;
  }
  Writer& put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
    return *this;
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : p_(bytes.data()), end_(bytes.data() + bytes.size()) {}
  template <class T>
  T get() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  std::vector<double> get_doubles() {
    std::vector<double> v(get<std::uint32_t>());
    take(v.data(), v.size() * sizeof(double));
    return v;
  }
  std::string get_string() {
    std::string s(get<std::uint32_t>(), '\0');
    take(s.data(), s.size());
    return s;
  }

 private:
  void take(void* out, std::size_t n) {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("MPI: a message was cut short");
    if (n) std::memcpy(out, p_, n);
    p_ += n;
  }
  const char* p_;
  const char* end_;
};

// Receives the message `status` announced (after MPI_Iprobe).
std::vector<char> receive(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_BYTE, &n);
  std::vector<char> bytes(static_cast<std::size_t>(n));
  MPI_Recv(bytes.data(), n, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

void send(int rank, Tag tag, const std::vector<char>& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Evaluation <-> bytes. `error` non-empty: the job threw that message instead.
std::vector<char> encode_result(std::uint64_t id, const Evaluation& e, const std::string& error) {
  Writer w;
  w.put(id).put(static_cast<std::uint8_t>(error.empty() ? 0 : 1));
  if (!error.empty()) {
    w.put_string(error);
  } else {
    w.put(static_cast<std::uint8_t>(e.diverged)).put(e.voxel_steps).put_doubles(e.values).put_string(e.reason);
  }
  return std::move(w.bytes);
}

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

}  // namespace

void mpi_init(int& argc, char**& argv) {
  if (g_initialised || !launched_by_mpi()) return;
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_world.size);
  if (provided < MPI_THREAD_FUNNELED) {
    if (g_world.rank == 0) {
      mpi_abort("this MPI library does not support MPI_THREAD_FUNNELED (a thread pool beside the MPI calls)");
    }
    MPI_Finalize();
    std::exit(1);
  }
  if (g_world.size > 1 && g_world.rank == 0) ::signal(SIGTERM, on_sigterm);
}

void mpi_finalize() {
  if (!g_initialised) return;
  g_initialised = false;
  MPI_Finalize();
}

MpiWorld mpi_world() { return g_world; }

void mpi_abort(const std::string& message) {
  std::fprintf(stderr, "evovox: error: %s\n", message.c_str());
  std::fflush(stderr);
  std::fflush(stdout);
  if (g_initialised) MPI_Abort(MPI_COMM_WORLD, 1);
  std::_Exit(1);
}

void mpi_stop_workers() {
  if (!g_initialised || g_world.rank != 0 || g_workers_stopped) return;
  g_workers_stopped = true;
  for (int r = 1; r < g_world.size; ++r) send(r, kStop, {});
}

// ---------------------------------------------------------------------------------------------
// Rank 0

namespace {

struct Batch {
  const std::vector<Job>* jobs = nullptr;
  const std::vector<std::size_t>* order = nullptr;
  std::vector<Evaluation>* results = nullptr;
  int problem = 0;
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
    std::vector<char> bytes;  // alive until the send completes
  };

  int local_threads;
  double timeout_s;
  std::vector<std::string> problems;
  std::vector<std::vector<std::string>> objectives;
  std::list<Runner> runners;  // stable addresses

  std::mutex mutex;
  std::condition_variable work;    // local threads: items queued, or stopping
  std::condition_variable queued; // the dispatcher: items queued
  std::priority_queue<Item, std::vector<Item>, LaterFirst> queue;
  std::uint64_t next_seq = 0;
  bool stopping = false;
  std::vector<std::thread> local;

  // Touched by the MPI (main) thread only.
  std::vector<Worker> workers;  // by rank; [0] unused
  std::map<std::uint64_t, InFlight> in_flight;
  std::uint64_t next_id = 0;
  std::list<PendingSend> sends;
  Clock::time_point started;

  std::atomic<int> ready_workers{0}, worker_threads{0};

  int threads() const {
    const int others = g_world.size - 1;
    return local_threads + (ready_workers.load() == others ? worker_threads.load() : local_threads * others);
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

  void run_batch(int problem, const std::vector<Job>& jobs, const std::vector<std::size_t>& order,
                 std::vector<Evaluation>& results) {
    if (order.empty()) return;
    Batch b;
    b.jobs = &jobs;
    b.order = &order;
    b.results = &results;
    b.problem = problem;
    b.remaining = order.size();
    for (const std::size_t i : order) {
      if (jobs[i].genes.empty()) throw std::logic_error("MpiDispatcher: a job without genes cannot cross ranks");
    }
    std::unique_lock lock(mutex);
    for (std::size_t pos = 0; pos < order.size(); ++pos) queue.push({&b, pos, jobs[order[pos]].cost, next_seq++});
    work.notify_all();
    queued.notify_one();
    b.done.wait(lock, [&] { return b.remaining == 0; });
    if (b.error) std::rethrow_exception(b.error);
  }

  void local_loop() {
    std::unique_lock lock(mutex);
    for (;;) {
      work.wait(lock, [&] { return stopping || !queue.empty(); });
      if (queue.empty()) return;
      const Item item = queue.top();
      queue.pop();
      lock.unlock();
      Evaluation e;
      std::exception_ptr error;
      try {
        e = item.batch->job(item.pos).run();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      complete(item, std::move(e), error);
    }
  }

  void isend(int rank, Tag tag, std::vector<char> bytes) {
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

  std::string job_text(const InFlight& f) const {
    const Job& job = f.item.batch->job(f.item.pos);
    const auto p = static_cast<std::size_t>(f.item.batch->problem);
    const auto k = static_cast<std::size_t>(job.objective);
    const std::string objective = p < objectives.size() && k < objectives[p].size() ? objectives[p][k]
                                                                                   : std::to_string(job.objective);
    return "job (condition " + (p < problems.size() ? problems[p] : std::to_string(p)) + ", " + objective +
           ", body " + hex(job.key) + ")";
  }

  void handle(const MPI_Status& status, const std::vector<char>& bytes) {
    const int rank = status.MPI_SOURCE;
    Reader r(bytes);
    Worker& w = workers[static_cast<std::size_t>(rank)];
    if (status.MPI_TAG == kReady) {
      w.ready = true;
      w.threads = r.get<std::int32_t>();
      worker_threads += w.threads;
      ++ready_workers;
    } else if (status.MPI_TAG == kFailed) {
      mpi_abort("MPI rank " + std::to_string(rank) + " could not start: " + r.get_string());
    } else if (status.MPI_TAG == kResult) {
      const auto id = r.get<std::uint64_t>();
      const auto it = in_flight.find(id);
      if (it == in_flight.end() || it->second.rank != rank) {
        mpi_abort("MPI rank " + std::to_string(rank) + " returned a job it was not given (" + std::to_string(id) + ")");
      }
      const Item item = it->second.item;
      Evaluation e;
      std::exception_ptr error;
      if (r.get<std::uint8_t>() != 0) {
        const std::string where = "MPI rank " + std::to_string(rank) + ", " + job_text(it->second) + ": ";
        error = std::make_exception_ptr(std::runtime_error(where + r.get_string()));
      } else {
        e.diverged = r.get<std::uint8_t>() != 0;
        e.voxel_steps = r.get<std::uint64_t>();
        e.values = r.get_doubles();
        e.reason = r.get_string();
      }
      in_flight.erase(it);
      --w.busy;
      std::lock_guard lock(mutex);
      complete(item, std::move(e), error);
    }
  }

  // Fills the free threads of the ready workers, costliest job first.
  void assign() {
    for (int rank = 1; rank < g_world.size; ++rank) {
      Worker& w = workers[static_cast<std::size_t>(rank)];
      while (w.ready && w.busy < w.threads) {
        Item item;
        {
          std::lock_guard lock(mutex);
          if (queue.empty()) return;
          item = queue.top();
          queue.pop();
        }
        const Job& job = item.batch->job(item.pos);
        const std::uint64_t id = next_id++;
        Writer msg;
        msg.put(id).put(static_cast<std::int32_t>(item.batch->problem)).put(static_cast<std::int32_t>(job.objective));
        msg.put(job.key).put_doubles(job.genes);
        in_flight[id] = {item, rank, Clock::now()};
        ++w.busy;
        isend(rank, kJob, std::move(msg.bytes));
      }
    }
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
      for (int rank = 1; rank < g_world.size; ++rank) {
        if (!workers[static_cast<std::size_t>(rank)].ready) {
          time_out("MPI rank " + std::to_string(rank) + " did not answer rank 0's setup");
        }
      }
    }
  }
};

MpiDispatcher::MpiDispatcher(int local_threads, double timeout_s) : state_(std::make_unique<State>()) {
  if (local_threads < 1) throw std::invalid_argument("MpiDispatcher: local_threads must be >= 1");
  state_->local_threads = local_threads;
  state_->timeout_s = timeout_s;
  state_->workers.resize(static_cast<std::size_t>(std::max(1, g_world.size)));
  for (int i = 0; i < local_threads; ++i) state_->local.emplace_back([s = state_.get()] { s->local_loop(); });
}

MpiDispatcher::~MpiDispatcher() {
  {
    std::lock_guard lock(state_->mutex);
    state_->stopping = true;
  }
  state_->work.notify_all();
  for (std::thread& t : state_->local) t.join();
  mpi_stop_workers();
}

void MpiDispatcher::start(const std::string& setup, std::vector<std::string> problems,
                          std::vector<std::vector<std::string>> objectives) {
  State& s = *state_;
  s.problems = std::move(problems);
  s.objectives = std::move(objectives);
  s.started = Clock::now();
  for (int rank = 1; rank < g_world.size; ++rank) s.isend(rank, kSetup, std::vector<char>(setup.begin(), setup.end()));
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
    int flag = 0;
    MPI_Status status;
    for (;;) {
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      try {
        s.handle(status, receive(status));
      } catch (const std::exception& e) {  // a malformed message: nothing sensible is left to do
        mpi_abort("MPI rank 0, a message from rank " + std::to_string(status.MPI_SOURCE) + ": " + e.what());
      }
    }
    s.assign();
    s.test_sends();
    s.check_timeouts();
    if (s.in_flight.empty() && done()) {
      std::lock_guard lock(s.mutex);
      if (s.queue.empty()) break;
    }
    std::unique_lock lock(s.mutex);
    s.queued.wait_for(lock, kPoll);
  }
  while (!s.sends.empty()) s.test_sends();
  mpi_stop_workers();
}

// ---------------------------------------------------------------------------------------------
// Worker ranks

void mpi_serve_worker(int threads, const std::function<RemoteEvaluator(const std::string& setup)>& make) {
  if (threads < 1) threads = 1;
  const Fault fault = fault_for(g_world.rank);

  // Waits for the next message from rank 0 (polling: see kPoll), or returns false when none is there.
  const auto next_message = [](MPI_Status& status) {
    int flag = 0;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    return flag != 0;
  };

  MPI_Status status;
  while (!next_message(status)) std::this_thread::sleep_for(kPoll);
  std::vector<char> first = receive(status);
  if (status.MPI_TAG == kStop) return;

  RemoteEvaluator evaluate;
  try {
    evaluate = make(std::string(first.begin(), first.end()));
    Writer ready;
    ready.put(static_cast<std::int32_t>(threads));
    send(0, kReady, ready.bytes);
  } catch (const std::exception& e) {
    Writer failed;
    failed.put_string(e.what());
    send(0, kFailed, failed.bytes);  // rank 0 ends the job; until then, wait like an idle worker
  }

  std::mutex mutex;
  std::condition_variable work, finished;
  std::deque<std::pair<std::uint64_t, RemoteJob>> jobs;
  std::vector<std::vector<char>> results;
  bool stopping = false;
  const auto loop = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      work.wait(lock, [&] { return stopping || !jobs.empty(); });
      if (jobs.empty()) return;
      auto [id, job] = std::move(jobs.front());
      jobs.pop_front();
      lock.unlock();
      std::vector<char> bytes;
      try {
        bytes = encode_result(id, evaluate(job), {});
      } catch (const std::exception& e) {
        bytes = encode_result(id, {}, e.what());
      }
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
    while (!stop && next_message(status)) {
      const std::vector<char> bytes = receive(status);
      if (status.MPI_TAG == kStop) {
        stop = true;
      } else if (status.MPI_TAG == kJob) {
        ++received;
        if (fault.kind == Fault::Kill && received == fault.job) ::raise(SIGKILL);
        if (fault.kind == Fault::Hang && received == fault.job) continue;
        Reader r(bytes);
        const auto id = r.get<std::uint64_t>();
        RemoteJob job;
        job.problem = r.get<std::int32_t>();
        job.objective = r.get<std::int32_t>();
        job.key = r.get<std::uint64_t>();
        job.genes = r.get_doubles();
        std::lock_guard lock(mutex);
        jobs.emplace_back(id, std::move(job));
        work.notify_one();
      }
    }
    std::vector<std::vector<char>> done;
    {
      std::unique_lock lock(mutex);
      if (results.empty() && !stop) finished.wait_for(lock, kPoll);
      done.swap(results);
    }
    for (const std::vector<char>& bytes : done) send(0, kResult, bytes);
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
