// The evaluation service: results land in their slots, a key is never evaluated twice (within a
// batch or across batches), hits are counted, and nothing depends on the thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>

#include "exec/evaluation.h"

namespace evovox::exec {
namespace {

struct Counter {
  std::mutex mutex;
  std::map<std::uint64_t, int> calls;
  std::vector<Job> jobs(const std::vector<std::uint64_t>& keys) {
    std::vector<Job> out;
    for (std::uint64_t k : keys) {
      out.push_back({k, [this, k] {
                       {
                         std::lock_guard lock(mutex);
                         ++calls[k];
                       }
                       Evaluation e;
                       e.values = {static_cast<double>(k) * 0.5};
                       e.voxel_steps = k;
                       e.diverged = k % 7 == 0;
                       e.reason = e.diverged ? "seven" : "";
                       return e;
                     }});
    }
    return out;
  }
};

TEST(EvaluationService, ResultsLandInSlotsAndEachKeyRunsOnce) {
  for (int threads : {1, 3}) {
    ThreadPool pool(threads);
    EvaluationService service(pool);
    Counter counter;
    const std::vector<std::uint64_t> keys = {5, 3, 5, 9, 3, 14, 5};
    const BatchResult b = service.evaluate(counter.jobs(keys));
    ASSERT_EQ(b.results.size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      EXPECT_EQ(b.results[i].values, std::vector<double>{keys[i] * 0.5}) << i;
    }
    EXPECT_EQ(b.runs, 4u);  // 5, 3, 9, 14
    EXPECT_EQ(b.hits, 3u);  // the second 5, the second 3, the third 5
    EXPECT_EQ(b.from_cache, (std::vector<bool>{false, false, true, false, true, false, true}));
    EXPECT_EQ(b.voxel_steps, 5u + 3u + 9u + 14u);
    EXPECT_TRUE(b.results[5].diverged);
    EXPECT_EQ(b.results[5].reason, "seven");
    for (const auto& [k, n] : counter.calls) EXPECT_EQ(n, 1) << k;

    // A second batch: cached keys are served, not run.
    const BatchResult c = service.evaluate(counter.jobs({9, 2, 14, 2}));
    EXPECT_EQ(c.runs, 1u);
    EXPECT_EQ(c.hits, 3u);
    EXPECT_EQ(c.results[0].values, std::vector<double>{4.5});
    EXPECT_EQ(c.results[3].values, std::vector<double>{1.0});
    for (const auto& [k, n] : counter.calls) EXPECT_EQ(n, 1) << k;
    EXPECT_EQ(service.total_runs(), 5u);
    EXPECT_EQ(service.total_hits(), 6u);

    // The cache keeps the order of first evaluation.
    std::vector<std::uint64_t> order;
    for (const auto& [k, e] : service.cache().entries()) order.push_back(k);
    EXPECT_EQ(order, (std::vector<std::uint64_t>{5, 3, 9, 14, 2}));
  }
}

TEST(EvaluationService, AFailingJobIsRethrownAndNothingOfTheBatchIsCached) {
  ThreadPool pool(2);
  EvaluationService service(pool);
  std::vector<Job> jobs = {{1,
                            [] {
                              return Evaluation{{1.0}, false, "", 1};
                            }},
                           {2, []() -> Evaluation { throw std::runtime_error("bad scene"); }}};
  EXPECT_THROW(service.evaluate(jobs), std::runtime_error);
  EXPECT_EQ(service.cache().size(), 0u);
}

TEST(EvaluationCache, InsertKeepsTheFirstResult) {
  EvaluationCache cache;
  cache.insert(7, Evaluation{{1.0}, false, "", 3});
  cache.insert(7, Evaluation{{2.0}, false, "", 3});
  ASSERT_NE(cache.find(7), nullptr);
  EXPECT_EQ(cache.find(7)->values, std::vector<double>{1.0});
  EXPECT_EQ(cache.find(8), nullptr);
  EXPECT_EQ(cache.size(), 1u);
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
}  // namespace evovox::exec
