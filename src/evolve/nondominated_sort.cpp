#include "evolve/nondominated_sort.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace evovox::evolve {

bool point_dominates(const Point& a, const Point& b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] < b[k]) return false;
    if (a[k] > b[k]) better = true;
  }
  return better;
}

std::vector<std::vector<std::size_t>> non_dominated_sort(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  std::vector<std::vector<std::size_t>> dominated(n);  // whom each one dominates
  std::vector<std::size_t> dominators(n, 0);           // how many dominate each one
  std::vector<std::vector<std::size_t>> fronts(1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (point_dominates(points[i], points[j])) dominated[i].push_back(j);
      else if (point_dominates(points[j], points[i])) ++dominators[i];
    }
    if (dominators[i] == 0) fronts[0].push_back(i);
  }
  while (!fronts.back().empty()) {
    std::vector<std::size_t> next;
    for (const std::size_t i : fronts.back()) {
      for (const std::size_t j : dominated[i]) {
        if (--dominators[j] == 0) next.push_back(j);
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(next));
  }
  fronts.pop_back();
  return fronts;
}

std::vector<double> crowding_distances(const std::vector<Point>& points, const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  std::vector<double> distance(n, 0.0);
  if (n == 0) return distance;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(n);  // positions in `front`
  for (std::size_t k = 0; k < points[front[0]].size(); ++k) {
    const auto value = [&](std::size_t r) { return points[front[order[r]]][k]; };
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double va = points[front[a]][k], vb = points[front[b]][k];
      return va != vb ? va < vb : front[a] < front[b];
    });
    const double range = value(n - 1) - value(0);
    if (!(range > 0) || !std::isfinite(range)) continue;
    distance[order.front()] = distance[order.back()] = inf;
    for (std::size_t r = 1; r + 1 < n; ++r) distance[order[r]] += (value(r + 1) - value(r - 1)) / range;
  }
  return distance;
}

}  // namespace evovox::evolve
