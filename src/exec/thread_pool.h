// A fixed set of worker threads that runs loops of independent iterations (docs/evolve.md): the
// evaluations of a generation. Several threads may run loops at once (the runs of an experiment
// that proceed side by side); their iterations share the workers, first come first served, and each
// caller waits for its own loop. Iterations are handed out one at a time, in index order, so a
// caller that puts the longest first gets the best balance. Nothing about a result may depend on
// which thread ran it or in what order: callers write iteration i's result into slot i.
// A caller that cannot wait (the MPI backend's, which must keep serving messages: docs/cluster.md,
// "Style 1: one MPI job") posts single tasks instead; they share the same workers and queue.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace evovox::exec {

// The number of hardware threads (at least 1): the default of --threads.
int hardware_threads();

// Starts `n` threads that run body() into `threads`. If the system refuses one (std::system_error),
// stop() is called so that the started ones return, they are joined, and a ResourceError names
// `what` and the count (no half-started pool is left waiting on workers that never came).
void start_threads(std::vector<std::thread>& threads, int n, const std::function<void()>& body,
                   const std::function<void()>& stop, const std::string& what);

class ThreadPool {
 public:
  // threads >= 1 workers; callers of run() only wait, so `threads` is the number of threads that
  // evaluate.
  explicit ThreadPool(int threads = hardware_threads());
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }

  // Calls task(i) for every i in [0, n) on the workers and waits. If some calls throw, the others
  // still run, and the exception of the lowest i is rethrown here (so the error a user sees does
  // not depend on the thread count). Thread-safe: loops of several callers interleave.
  void run(std::size_t n, const std::function<void(std::size_t)>& task);

  // Queues task() for the workers and returns at once. Loops and posted tasks are handed out first
  // come first served, and the destructor runs every task posted before it returns. Nobody waits
  // for a posted task, so an exception from one ends the program (std::terminate), as it would from
  // a std::thread of its own. Thread-safe.
  void post(std::function<void()> task);

 private:
  // run()'s loop of n iterations (task), or a posted task (n = 1, in `posted`; deleted once run).
  struct Loop {
    std::function<void()> posted;
    const std::function<void(std::size_t)>* task = nullptr;
    std::size_t n = 0, next = 0, finished = 0;
    std::size_t error_index = 0;
    std::exception_ptr error;
    std::condition_variable done;
  };
  void worker_loop();
  void stop_workers();  // the workers return once the queue is empty
  static void run_posted(Loop* loop);
  void finish(Loop& loop, std::size_t i, std::exception_ptr error);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Loop*> queue_;  // loops with iterations not handed out yet
  bool stop_ = false;
};

}  // namespace evovox::exec
