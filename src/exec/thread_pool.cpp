#include "exec/thread_pool.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "base/error.h"

namespace evovox::exec {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void start_threads(std::vector<std::thread>& threads, int n, const std::function<void()>& body,
                   const std::function<void()>& stop, const std::string& what) {
  threads.reserve(threads.size() + static_cast<std::size_t>(std::max(n, 0)));
  const std::size_t before = threads.size();
  try {
    for (int i = 0; i < n; ++i) threads.emplace_back(body);
  } catch (const std::system_error& e) {
    const std::size_t started = threads.size() - before;
    stop();
    for (std::size_t i = before; i < threads.size(); ++i) threads[i].join();
    threads.resize(before);
    throw ResourceError("cannot start " + what + ": the system refused thread " + std::to_string(started + 1) + " of " +
                        std::to_string(n) + " (" + e.code().message() + "); ask for fewer threads");
  }
}

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("ThreadPool: threads must be >= 1");
  start_threads(
      workers_, threads, [this] { worker_loop(); }, [this] { stop_workers(); },
      std::to_string(threads) + " evaluation threads");
}

void ThreadPool::stop_workers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
}

ThreadPool::~ThreadPool() {
  stop_workers();
  for (auto& w : workers_) w.join();
}

namespace {

std::exception_ptr call(const std::function<void(std::size_t)>& task, std::size_t i) {
  try {
    task(i);
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

// A posted task, which only this worker holds once handed out: runs it (it cannot throw: post())
// and deletes it.
void ThreadPool::run_posted(Loop* loop) {
  const std::unique_ptr<Loop> owned(loop);
  owned->posted();
}

void ThreadPool::worker_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing is left to hand out
    Loop* loop = queue_.front();
    const std::size_t i = loop->next++;
    if (loop->next == loop->n) queue_.pop_front();
    lock.unlock();
    if (loop->posted) {
      run_posted(loop);
      lock.lock();
    } else {
      const std::exception_ptr error = call(*loop->task, i);
      lock.lock();
      finish(*loop, i, error);
    }
  }
}

// Called with mutex_ held: iteration i of run()'s `loop` has returned or thrown `error`.
void ThreadPool::finish(Loop& loop, std::size_t i, std::exception_ptr error) {
  if (error && (!loop.error || i < loop.error_index)) {
    loop.error = error;
    loop.error_index = i;
  }
  if (++loop.finished == loop.n) loop.done.notify_all();
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (n == 0) return;
  Loop loop;
  loop.task = &task;
  loop.n = n;
  std::unique_lock lock(mutex_);
  queue_.push_back(&loop);
  wake_.notify_all();
  loop.done.wait(lock, [&] { return loop.finished == loop.n; });
  if (loop.error) std::rethrow_exception(loop.error);
}

void ThreadPool::post(std::function<void()> task) {
  auto loop = std::make_unique<Loop>();
  loop->posted = [task = std::move(task)]() noexcept { task(); };
  loop->n = 1;
  std::lock_guard lock(mutex_);
  queue_.push_back(loop.release());
  wake_.notify_one();
}

}  // namespace evovox::exec
