#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "base/cancel.h"
#include "module.h"

namespace evovox::python {

void run_interruptibly(const std::function<void()>& work) {
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  const auto body = [&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_all();
  };
  std::thread worker;
  try {
    worker = std::thread(body);
  } catch (const std::system_error&) {
    // No thread for the watch (the system's limit): the work runs here, Ctrl-C at its end, and
    // a pool it starts reports the limit (exec::start_threads).
    py::gil_scoped_release release;
    work();
    return;
  }
  bool interrupted = false;
  for (bool over = false; !over;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      over = finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
    }
    // The handler's exception (KeyboardInterrupt) stays set while the work unwinds.
    if (!over && !interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;
      cancel_requested() = true;
    }
  }
  worker.join();
  cancel_requested() = false;
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

}  // namespace evovox::python
