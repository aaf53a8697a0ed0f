#include "exec/thread_pool.h"

#include <stdexcept>

namespace evovox::exec {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("ThreadPool: threads must be >= 1");
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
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
    std::exception_ptr error;
    try {
      (*loop->task)(i);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && (!loop->error || i < loop->error_index)) {
      loop->error = error;
      loop->error_index = i;
    }
    if (++loop->finished == loop->n) loop->done.notify_all();
  }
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

}  // namespace evovox::exec
