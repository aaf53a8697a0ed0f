#include "evolve/pareto.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace evovox::evolve {

namespace {

// Objective k of an individual, as a value to maximise: fitnesses as they are (−inf when
// diverged), then minus the age.
double objective(const Individual& ind, std::size_t k, std::size_t fitness_count) {
  if (k < fitness_count) {
    return ind.diverged ? -std::numeric_limits<double>::infinity() : ind.fitness[k];
  }
  return -static_cast<double>(ind.age);
}

std::size_t fitness_count_of(const std::vector<Individual>& set) {
  for (const Individual& ind : set) {
    if (!ind.diverged) return ind.fitness.size();
  }
  return 0;
}

bool equal_objectives(const Individual& a, const Individual& b) {
  if (a.age != b.age || a.diverged != b.diverged) return false;
  return a.diverged || a.fitness == b.fitness;
}

}  // namespace

bool dominates(const Individual& a, const Individual& b) {
  bool better = false;
  if (!a.diverged && !b.diverged) {
    for (std::size_t k = 0; k < a.fitness.size(); ++k) {
      if (a.fitness[k] < b.fitness[k]) return false;
      if (a.fitness[k] > b.fitness[k]) better = true;
    }
  }
  if (a.age > b.age) return false;
  if (a.age < b.age) better = true;
  return better;
}

bool beats(const Individual& a, const Individual& b) {
  if (a.diverged != b.diverged) return b.diverged;
  if (dominates(a, b)) return true;
  return equal_objectives(a, b) && a.id > b.id;
}

std::vector<std::size_t> non_dominated(const std::vector<Individual>& pool) {
  std::vector<std::size_t> result;
  for (std::size_t i = 0; i < pool.size(); ++i) {
    bool beaten = false;
    for (std::size_t j = 0; j < pool.size() && !beaten; ++j) beaten = j != i && beats(pool[j], pool[i]);
    if (!beaten) result.push_back(i);
  }
  return result;
}

std::vector<double> crowding_distance(const std::vector<Individual>& set) {
  const std::size_t n = set.size();
  std::vector<double> distance(n, 0.0);
  if (n == 0) return distance;
  const std::size_t fitnesses = fitness_count_of(set);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k <= fitnesses; ++k) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double va = objective(set[a], k, fitnesses), vb = objective(set[b], k, fitnesses);
      if (va != vb) return va < vb;
      return set[a].id < set[b].id;
    });
    const double lo = objective(set[order.front()], k, fitnesses);
    const double hi = objective(set[order.back()], k, fitnesses);
    if (!(hi > lo) || !std::isfinite(hi - lo)) continue;
    distance[order.front()] = inf;
    distance[order.back()] = inf;
    for (std::size_t r = 1; r + 1 < n; ++r) {
      const double gap = objective(set[order[r + 1]], k, fitnesses) - objective(set[order[r - 1]], k, fitnesses);
      distance[order[r]] += gap / (hi - lo);
    }
  }
  return distance;
}

namespace {

bool any_beaten(const std::vector<Individual>& pool) {
  for (std::size_t i = 0; i < pool.size(); ++i) {
    for (std::size_t j = 0; j < pool.size(); ++j) {
      if (i != j && beats(pool[j], pool[i])) return true;
    }
  }
  return false;
}

}  // namespace

SelectionStats pareto_select(std::vector<Individual>& pool, const SelectionConfig& config, Rng& rng) {
  SelectionStats stats;
  const std::size_t target = static_cast<std::size_t>(std::max(config.target, 0));
  std::vector<std::size_t> drawn;
  std::vector<char> remove;
  while (pool.size() > target && any_beaten(pool)) {
    // Draw k distinct members (a partial Fisher-Yates over the indices).
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(config.tournament_size), pool.size());
    std::vector<std::size_t> indices(pool.size());
    std::iota(indices.begin(), indices.end(), std::size_t{0});
    drawn.clear();
    for (std::size_t d = 0; d < k; ++d) {
      const std::size_t r = d + static_cast<std::size_t>(rng.below(pool.size() - d));
      std::swap(indices[d], indices[r]);
      drawn.push_back(indices[d]);
    }
    ++stats.tournaments;
    remove.assign(k, 0);
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = 0; b < k; ++b) {
        if (a != b && beats(pool[drawn[b]], pool[drawn[a]])) remove[a] = 1;
      }
    }
    // Remove at most down to the target, the drawn losers in draw order.
    std::vector<std::size_t> losers;
    for (std::size_t a = 0; a < k; ++a) {
      if (remove[a] && pool.size() - losers.size() > target) losers.push_back(drawn[a]);
    }
    std::sort(losers.begin(), losers.end(), std::greater<>());
    for (const std::size_t i : losers) pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(i));
    stats.removed_by_tournament += static_cast<int>(losers.size());
  }
  if (pool.size() > target) {
    const std::vector<double> distance = crowding_distance(pool);
    std::vector<std::size_t> order(pool.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (distance[a] != distance[b]) return distance[a] > distance[b];
      return pool[a].id > pool[b].id;
    });
    std::vector<char> keep(pool.size(), 0);
    for (std::size_t r = 0; r < target; ++r) keep[order[r]] = 1;
    std::vector<Individual> kept;
    kept.reserve(target);
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (keep[i]) kept.push_back(std::move(pool[i]));
    }
    stats.removed_by_crowding = static_cast<int>(pool.size() - target);
    pool = std::move(kept);
  }
  return stats;
}

}  // namespace evovox::evolve
