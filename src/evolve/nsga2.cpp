#include "evolve/nsga2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "evolve/stream.h"
#include "evolve/variation.h"

namespace evovox::evolve {

Point objective_point(const Individual& ind, bool with_age) {
  Point p;
  for (const double f : ind.fitness) {
    p.push_back(ind.diverged || !std::isfinite(f) ? -std::numeric_limits<double>::infinity() : f);
  }
  if (with_age) p.push_back(-static_cast<double>(ind.age));
  return p;
}

namespace {

std::vector<Point> points_of(const std::vector<Individual>& individuals, bool with_age) {
  std::vector<Point> points;
  points.reserve(individuals.size());
  for (const Individual& ind : individuals) points.push_back(objective_point(ind, with_age));
  return points;
}

// The winner of a binary tournament between members a and b (a drawn first).
std::size_t tournament_winner(const Ranking& r, std::size_t a, std::size_t b) {
  if (r.rank[a] != r.rank[b]) return r.rank[a] < r.rank[b] ? a : b;
  return r.crowding[b] > r.crowding[a] ? b : a;
}

std::size_t binary_tournament(const Ranking& r, Rng& rng) {
  const auto [a, b] = uniform_parents(r.rank.size(), true, rng);
  return tournament_winner(r, a, b);
}

}  // namespace

Ranking rank_individuals(const std::vector<Individual>& individuals, bool with_age) {
  const std::vector<Point> points = points_of(individuals, with_age);
  Ranking r;
  r.rank.assign(individuals.size(), 0);
  r.crowding.assign(individuals.size(), 0.0);
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_sort(points);
  for (std::size_t f = 0; f < fronts.size(); ++f) {
    const std::vector<double> d = crowding_distances(points, fronts[f]);
    for (std::size_t m = 0; m < fronts[f].size(); ++m) {
      r.rank[fronts[f][m]] = static_cast<int>(f);
      r.crowding[fronts[f][m]] = d[m];
    }
  }
  return r;
}

std::vector<std::size_t> nsga2_survivors(const std::vector<Individual>& pool, std::size_t target, bool with_age) {
  const std::vector<Point> points = points_of(pool, with_age);
  std::vector<std::size_t> kept;
  for (const std::vector<std::size_t>& front : non_dominated_sort(points)) {
    if (kept.size() >= target) break;
    if (kept.size() + front.size() <= target) {
      kept.insert(kept.end(), front.begin(), front.end());
      continue;
    }
    const std::vector<double> d = crowding_distances(points, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });
    for (std::size_t r = 0; kept.size() < target; ++r) kept.push_back(front[order[r]]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

std::vector<std::size_t> first_front(const std::vector<Individual>& individuals, bool with_age) {
  std::vector<std::vector<std::size_t>> fronts = non_dominated_sort(points_of(individuals, with_age));
  return fronts.empty() ? std::vector<std::size_t>{} : std::move(fronts.front());
}

std::vector<std::size_t> Nsga2::front() const { return first_front(population_, with_age_); }

std::vector<Individual> Nsga2::breed() {
  const int g = begin_breeding("Nsga2::breed");
  const Ranking ranking = rank_individuals(population_, with_age_);
  Rng rng(stream_seed(seed_, g, Stream::Breed));
  std::vector<Individual> candidates;
  for (int c = 0; c < config_.offspring; ++c) {
    const std::size_t i1 = binary_tournament(ranking, rng);
    const std::size_t i2 = binary_tournament(ranking, rng);
    candidates.push_back(child_of(population_[i1], population_[i2], next_id_++, g, config_, units_, rng));
  }
  end_breeding(candidates, g, rng);
  return candidates;
}

SelectionStats Nsga2::select(std::vector<Individual> candidates) {
  const int g = begin_selection(candidates, "Nsga2::select");
  std::vector<Individual> pool = std::move(population_);
  for (Individual& c : candidates) pool.push_back(std::move(c));
  const std::size_t target = g == 0 ? pool.size() : static_cast<std::size_t>(config_.population);
  std::vector<Individual> kept;
  for (const std::size_t i : nsga2_survivors(pool, target, with_age_)) kept.push_back(std::move(pool[i]));
  SelectionStats stats;
  stats.removed_by_crowding = static_cast<int>(pool.size() - kept.size());
  population_ = std::move(kept);
  generation_ = g;
  return stats;
}

}  // namespace evovox::evolve
