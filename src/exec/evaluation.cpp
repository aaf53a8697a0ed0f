#include "exec/evaluation.h"

#include <algorithm>

namespace evovox::exec {

const Evaluation* EvaluationCache::find(std::uint64_t key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &entries_[it->second].second;
}

void EvaluationCache::insert(std::uint64_t key, Evaluation evaluation) {
  if (index_.count(key)) return;
  index_.emplace(key, entries_.size());
  entries_.emplace_back(key, std::move(evaluation));
}

void EvaluationCache::clear() {
  entries_.clear();
  index_.clear();
}

BatchResult EvaluationService::evaluate(const std::vector<Job>& jobs) {
  BatchResult batch;
  batch.results.resize(jobs.size());
  batch.from_cache.assign(jobs.size(), false);

  // Decide, in job order, which jobs run: the first job of each key that is not cached.
  std::vector<std::size_t> to_run;
  std::unordered_map<std::uint64_t, std::size_t> first_of_key;  // key -> job that runs it
  std::vector<std::size_t> served_by(jobs.size(), SIZE_MAX);    // hit within the batch
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (const Evaluation* cached = cache_.find(jobs[i].key)) {
      batch.results[i] = *cached;
      batch.from_cache[i] = true;
    } else if (const auto it = first_of_key.find(jobs[i].key); it != first_of_key.end()) {
      served_by[i] = it->second;
      batch.from_cache[i] = true;
    } else {
      first_of_key.emplace(jobs[i].key, i);
      to_run.push_back(i);
    }
  }

  // Longest first (ties in job order): the order of running changes nothing but the balance.
  std::vector<std::size_t> order = to_run;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  if (runner_) {
    runner_->run(jobs, order, batch.results);
  } else {
    pool_.run(order.size(), [&](std::size_t k) {
      const std::size_t i = order[k];
      batch.results[i] = jobs[i].run();
    });
  }

  for (const std::size_t i : to_run) {
    cache_.insert(jobs[i].key, batch.results[i]);
    batch.voxel_steps += batch.results[i].voxel_steps;
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (served_by[i] != SIZE_MAX) batch.results[i] = batch.results[served_by[i]];
  }
  batch.runs = to_run.size();
  batch.hits = jobs.size() - to_run.size();
  total_runs_ += batch.runs;
  total_hits_ += batch.hits;
  return batch;
}

}  // namespace evovox::exec
