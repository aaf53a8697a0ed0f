#include "develop/largest_component.h"

#include <vector>

namespace evovox::develop {

namespace {

// Cells of a D^3 grid by flat index x + D*y + D*D*z: -1 empty, else the index into body.cells.
std::vector<int> cell_grid(const Body& body) {
  const int d = body.design_size;
  std::vector<int> grid(static_cast<std::size_t>(d) * d * d, -1);
  for (std::size_t i = 0; i < body.cells.size(); ++i) {
    const RobotCell& c = body.cells[i];
    grid[static_cast<std::size_t>(c.x + d * (c.y + d * c.z))] = static_cast<int>(i);
  }
  return grid;
}

// Labels every cell of the piece holding cell `start` with `label` (breadth first over faces);
// returns its size.
int label_piece(const Body& body, const std::vector<int>& grid, int start, int label, std::vector<int>& labels) {
  const int d = body.design_size;
  std::vector<int> queue = {start};
  labels[static_cast<std::size_t>(start)] = label;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const RobotCell& c = body.cells[static_cast<std::size_t>(queue[head])];
    const int n[6][3] = {{c.x + 1, c.y, c.z}, {c.x - 1, c.y, c.z}, {c.x, c.y + 1, c.z},
                         {c.x, c.y - 1, c.z}, {c.x, c.y, c.z + 1}, {c.x, c.y, c.z - 1}};
    for (const auto& p : n) {
      if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= d || p[1] >= d || p[2] >= d) continue;
      const int next = grid[static_cast<std::size_t>(p[0] + d * (p[1] + d * p[2]))];
      if (next < 0 || labels[static_cast<std::size_t>(next)] >= 0) continue;
      labels[static_cast<std::size_t>(next)] = label;
      queue.push_back(next);
    }
  }
  return static_cast<int>(queue.size());
}

}  // namespace

Body largest_component(const Body& body) {
  Body sorted = body;
  sort_cells(sorted.cells, {body.design_size, body.design_size, body.design_size});
  const std::vector<int> grid = cell_grid(sorted);
  std::vector<int> labels(sorted.cells.size(), -1);
  int best_label = -1, best_size = 0, label = 0;
  for (std::size_t i = 0; i < sorted.cells.size(); ++i) {
    if (labels[i] >= 0) continue;
    const int size = label_piece(sorted, grid, static_cast<int>(i), label, labels);
    if (size > best_size) best_label = label, best_size = size;  // strictly: the earlier piece wins a tie
    ++label;
  }
  Body kept{body.design_size, {}};
  for (std::size_t i = 0; i < sorted.cells.size(); ++i) {
    if (labels[i] == best_label) kept.cells.push_back(sorted.cells[i]);
  }
  return kept;
}

}  // namespace evovox::develop
