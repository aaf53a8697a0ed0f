#include "develop/lattice.h"

#include <algorithm>

namespace evovox::develop {

Lattice::Lattice(int design_size) : size_(design_size) {
  const int padded = size_ + 2;
  stride_y_ = padded;
  stride_z_ = padded * padded;
  cells_.assign(static_cast<std::size_t>(padded) * padded * padded, kOutside);
  clear_all();
  face_offsets_ = {1, -1, stride_y_, -stride_y_, stride_z_, -stride_z_};
  face_list_.assign(face_offsets_.begin(), face_offsets_.end());
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx || dy || dz) moore_offsets_.push_back(dx + stride_y_ * dy + stride_z_ * dz);
      }
    }
  }
  seen_.assign(cells_.size(), 0);
  target_.assign(cells_.size(), 0);
  queue_.reserve(cells_.size());
}

std::array<int, 3> Lattice::cell(int index) const {
  return {index % stride_y_ - 1, (index / stride_y_) % stride_y_ - 1, index / stride_z_ - 1};
}

void Lattice::set(int index, int material) {
  if (cells_[index] < 0) ++count_;
  cells_[index] = static_cast<std::int8_t>(material);
}

void Lattice::clear(int index) {
  if (cells_[index] >= 0) --count_;
  cells_[index] = kEmpty;
}

void Lattice::clear_all() {
  for (int z = 0; z < size_; ++z) {
    for (int y = 0; y < size_; ++y) {
      for (int x = 0; x < size_; ++x) cells_[index(x, y, z)] = kEmpty;
    }
  }
  count_ = 0;
}

const std::vector<int>& Lattice::neighbourhood(Neighbourhood n) const {
  return n == Neighbourhood::Moore26 ? moore_offsets_ : face_list_;
}

std::array<double, 2> Lattice::morphogens(int index, Neighbourhood n, MorphogenDivisor divisor) const {
  const std::vector<int>& offsets = neighbourhood(n);
  int muscle = 0, passive = 0;
  for (int offset : offsets) {
    const int m = cells_[index + offset];
    if (m < 0) continue;
    if (is_muscle(m)) {
      ++muscle;
    } else {
      ++passive;
    }
  }
  if (divisor == MorphogenDivisor::Occupied) {
    if (muscle + passive == 0) return {0.0, 0.0};
    const double occupied = muscle + passive;
    return {muscle / occupied, passive / occupied};
  }
  const double cells = static_cast<double>(offsets.size());
  return {muscle / cells, passive / cells};
}

int Lattice::flood(int start, int blocked, int targets) const {
  // Breadth first, so that nearby targets (a removed voxel's neighbours) are found after a few
  // layers instead of after a deep wander through the body.
  int reached = 0;
  queue_.clear();
  queue_.push_back(start);
  seen_[start] = stamp_;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int c = queue_[head];
    if (target_[c] == stamp_ && ++reached == targets) return reached;
    for (int offset : face_offsets_) {
      const int n = c + offset;
      if (n != blocked && cells_[n] >= 0 && seen_[n] != stamp_) {
        seen_[n] = stamp_;
        queue_.push_back(n);
      }
    }
  }
  return reached;
}

namespace {
// Starts a fresh flood-fill generation; on the (rare) wrap of the counter, clears the marks.
std::uint32_t next_stamp(std::uint32_t& stamp, std::vector<std::uint32_t>& seen, std::vector<std::uint32_t>& target) {
  if (++stamp == 0) {
    std::fill(seen.begin(), seen.end(), 0);
    std::fill(target.begin(), target.end(), 0);
    stamp = 1;
  }
  return stamp;
}
}  // namespace

bool Lattice::stays_connected_without(int index) const {
  int neighbours[6];
  int n = 0;
  for (int offset : face_offsets_) {
    if (cells_[index + offset] >= 0) neighbours[n++] = index + offset;
  }
  // A leaf (or a lone voxel) never splits the rest. Otherwise all the neighbours must still reach
  // each other without passing through `index`.
  if (n <= 1) return true;
  next_stamp(stamp_, seen_, target_);
  for (int i = 0; i < n; ++i) target_[neighbours[i]] = stamp_;
  return flood(neighbours[0], index, n) == n;
}

int Lattice::component_count() const {
  next_stamp(stamp_, seen_, target_);
  int components = 0;
  for (int z = 0; z < size_; ++z) {
    for (int y = 0; y < size_; ++y) {
      for (int x = 0; x < size_; ++x) {
        const int c = index(x, y, z);
        if (cells_[c] >= 0 && seen_[c] != stamp_) {
          ++components;
          flood(c, -1, -1);
        }
      }
    }
  }
  return components;
}

}  // namespace evovox::develop
