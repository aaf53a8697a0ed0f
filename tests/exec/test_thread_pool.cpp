// The thread pool: every iteration runs exactly once, errors come back deterministically, and the
// pool is reusable.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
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

TEST(ThreadPool, RejectsZeroThreads) {
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
  EXPECT_GE(hardware_threads(), 1);
}

}  // namespace
}  // namespace evovox::exec
