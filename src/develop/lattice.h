// The design space during growth: a cubic grid of cells, each empty or holding a material, with a
// one-cell border that is always "outside" so neighbour lookups need no bounds checks.
// Cells are addressed by a flat index into the padded grid; ascending index is ascending
// x + D*y + D*D*z order, the order docs/model.md §4.3 applies removals and additions in.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "develop/config.h"

namespace evovox::develop {

class Lattice {
 public:
  static constexpr std::int8_t kEmpty = -1;
  static constexpr std::int8_t kOutside = -2;

  explicit Lattice(int design_size);

  int design_size() const { return size_; }
  // Flat index of design-space cell (x, y, z); each may be -1 or design_size (the border).
  int index(int x, int y, int z) const { return (x + 1) + stride_y_ * (y + 1) + stride_z_ * (z + 1); }
  std::array<int, 3> cell(int index) const;  // inverse of index()

  int material(int index) const { return cells_[index]; }  // kEmpty, kOutside or 0..3
  bool occupied(int index) const { return cells_[index] >= 0; }
  bool outside(int index) const { return cells_[index] == kOutside; }
  int count() const { return count_; }

  void set(int index, int material);  // occupies (or re-materials) an inside cell
  void clear(int index);              // empties an occupied cell
  void clear_all();

  // Index offset of the face neighbour in direction d: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
  int face_offset(int d) const { return face_offsets_[d]; }
  // Index offsets of a morphogen neighbourhood (26 or 6 cells).
  const std::vector<int>& neighbourhood(Neighbourhood n) const;

  // The counts of the neighbourhood's cells holding a muscle / a bone or fat voxel, divided by the
  // neighbourhood's size or by the occupied cells among them (0 when none).
  std::array<double, 2> morphogens(int index, Neighbourhood n,
                                   MorphogenDivisor divisor = MorphogenDivisor::Cells) const;

  // Whether the occupied voxels stay face-connected if `index` is removed (breadth-first flood
  // fill from one of its face neighbours until all of them are reached). Uses scratch buffers.
  bool stays_connected_without(int index) const;
  // Number of face-connected components of the occupied voxels.
  int component_count() const;

 private:
  // Flood fill from `start` over occupied cells, never entering `blocked`; stops early once
  // `targets` cells marked in the current stamp have been reached. Returns cells reached.
  int flood(int start, int blocked, int targets) const;

  int size_;
  int stride_y_, stride_z_;
  std::vector<std::int8_t> cells_;
  int count_ = 0;
  std::array<int, 6> face_offsets_;
  std::vector<int> moore_offsets_, face_list_;
  // Flood-fill scratch: a visit stamp per cell (no clearing between fills) and a queue.
  mutable std::vector<std::uint32_t> seen_;
  mutable std::vector<std::uint32_t> target_;
  mutable std::uint32_t stamp_ = 0;
  mutable std::vector<int> queue_;
};

}  // namespace evovox::develop
