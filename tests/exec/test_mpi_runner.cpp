// The seam the MPI backend plugs into: an EvaluationService with a JobRunner hands it only the jobs
// to run (cache hits decided before, in job order), costliest first, and whatever order the runner
// finishes them in, results land in their slots. Needs no MPI.
#include <gtest/gtest.h>

#include <algorithm>

#include "exec/evaluation.h"
#include "exec/mpi_backend.h"

namespace evovox::exec {
namespace {

// Runs the jobs it is given last first, recording the order it was asked to start them in.
struct BackwardsRunner : JobRunner {
  std::vector<std::uint64_t> started;
  void run(const std::vector<Job>& jobs, const std::vector<std::size_t>& order,
           std::vector<Evaluation>& results) override {
    for (const std::size_t i : order) started.push_back(jobs[i].key);
    for (auto it = order.rbegin(); it != order.rend(); ++it) results[*it] = jobs[*it].run();
  }
  int threads() const override { return 7; }
};

Job job(std::uint64_t key, double cost) {
  Job j;
  j.key = key;
  j.cost = cost;
  j.genes = {static_cast<double>(key)};
  j.run = [key] {
    Evaluation e;
    e.values = {static_cast<double>(key) / 4};
    e.voxel_steps = key;
    return e;
  };
  return j;
}

TEST(EvaluationServiceWithARunner, GetsOnlyTheJobsToRunCostliestFirstAndFillsTheSlots) {
  ThreadPool pool(1);
  BackwardsRunner runner;
  EvaluationService service(pool, &runner);
  EXPECT_EQ(service.threads(), 7);
  service.cache().insert(4, Evaluation{{9.0}, false, "", 1});
  const std::vector<Job> jobs = {job(1, 10), job(2, 30), job(1, 10), job(3, 20), job(4, 50)};
  const BatchResult b = service.evaluate(jobs);
  EXPECT_EQ(runner.started, (std::vector<std::uint64_t>{2, 3, 1}));  // 4 is cached, the second 1 a hit
  ASSERT_EQ(b.results.size(), jobs.size());
  EXPECT_EQ(b.results[0].values, std::vector<double>{0.25});
  EXPECT_EQ(b.results[1].values, std::vector<double>{0.5});
  EXPECT_EQ(b.results[2].values, std::vector<double>{0.25});
  EXPECT_EQ(b.results[3].values, std::vector<double>{0.75});
  EXPECT_EQ(b.results[4].values, std::vector<double>{9.0});
  EXPECT_EQ(b.runs, 3u);
  EXPECT_EQ(b.hits, 2u);
  EXPECT_EQ(b.voxel_steps, 6u);
}

TEST(Mpi, APlainProcessIsAWorldOfOne) {
  // Not started by an MPI launcher (the tests never are): no MPI, rank 0 of 1, the threaded path.
  exec::mpi_stop_workers();  // nothing to stop: a no-op
  EXPECT_EQ(mpi_world().rank, 0);
  EXPECT_EQ(mpi_world().size, 1);
}

}  // namespace
}  // namespace evovox::exec
