// The thread pool: every iteration runs exactly once, errors come back deterministically, the
// pool is reusable, and posted tasks run without their caller waiting.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "exec/thread_pool.h"

namespace evovox::exec {
namespace {

TEST(ThreadPool, RunsEveryIterationOnce) {
  for (int threads : {1, 2, 5}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 3u, 100u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      pool.run(n, [&](std::size_t i) { ++hits[i]; });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " " << n << " " << i;
    }
  }
}

TEST(ThreadPool, UsesSeveralThreads) {
  ThreadPool pool(3);
  std::atomic<int> inside{0}, most{0};
  pool.run(12, [&](std::size_t) {
    const int now = ++inside;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
    --inside;
  });
  EXPECT_GE(most.load(), 2);
}

TEST(ThreadPool, TheLowestFailingIterationIsRethrownAndThePoolSurvives) {
  for (int threads : {1, 4}) {
    ThreadPool pool(threads);
    std::atomic<int> ran{0};
    try {
      pool.run(50, [&](std::size_t i) {
        ++ran;
        if (i == 31 || i == 7 || i == 40) throw std::runtime_error("failed " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "failed 7");
    }
    EXPECT_EQ(ran.load(), 50);  // the others still ran
    std::atomic<int> again{0};
    pool.run(10, [&](std::size_t) { ++again; });
    EXPECT_EQ(again.load(), 10);
  }
}

TEST(ThreadPool, PostReturnsAtOnceAndTheDestructorRunsEveryPostedTask) {
  std::atomic<int> ran{0};
  {
    ThreadPool pool(2);
    // The first task waits for its caller: post() must have returned for it to finish.
    std::promise<void> posted;
    pool.post([&, after = posted.get_future().share()] {
      after.wait();
      ++ran;
    });
    posted.set_value();
    for (int i = 0; i < 100; ++i) pool.post([&] { ++ran; });
  }
  EXPECT_EQ(ran.load(), 101);
}

TEST(ThreadPool, PostedTasksAndLoopsShareTheWorkers) {
  ThreadPool pool(1);
  std::promise<void> release;
  std::atomic<int> posted_ran{0};
  // The only worker is busy with a posted task that waits; a loop run meanwhile waits its turn.
  pool.post([&, go = release.get_future().share()] {
    go.wait();
    ++posted_ran;
  });
  std::thread caller([&] { pool.run(3, [&](std::size_t) { EXPECT_EQ(posted_ran.load(), 1); }); });
  release.set_value();
  caller.join();
  std::atomic<int> again{0};
  pool.run(10, [&](std::size_t) { ++again; });
  EXPECT_EQ(again.load(), 10);
}

TEST(ThreadPool, RejectsZeroThreads) {
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
  EXPECT_GE(hardware_threads(), 1);
}

}  // namespace
}  // namespace evovox::exec
