// The two building blocks of NSGA-II (Deb et al. 2002) on points of maximised objectives: the fast
// non-dominated sort into fronts, and the crowding distance within one front.
#pragma once
#include <cstddef>
#include <vector>

namespace evovox::evolve {

using Point = std::vector<double>;  // objective values, each maximised

// a is no worse than b in every objective and better in one (maximising; −infinity is worst).
bool point_dominates(const Point& a, const Point& b);

// The fronts of `points`: front 0 is the non-dominated set, front r + 1 the non-dominated set of the
// rest once fronts 0..r are removed. Each front lists indices in increasing order.
std::vector<std::vector<std::size_t>> non_dominated_sort(const std::vector<Point>& points);

// The crowding distance of each member of `front` (indices into `points`), in front order: per
// objective, the members sorted ascending (ties by index) give the two ends infinity and each other
// (next − previous) / (max − min); an objective whose range is zero or not finite adds nothing.
std::vector<double> crowding_distances(const std::vector<Point>& points, const std::vector<std::size_t>& front);

}  // namespace evovox::evolve
