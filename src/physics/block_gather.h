// Gathering voxel data of one block of links into SoA scratch columns (columns.h; docs/engine.md,
// "The link stage, laid out for SIMD").
#pragma once
#include <cstdint>

#include "columns.h"
#include "lanes.h"
#include "vec.h"

namespace evovox::physics {
namespace gather_detail {

// The 4-double records of entries a, b, e, d of `rec` (quaternions, poses), transposed: r[j] holds
// field j of the four.
template <class Record>
[[gnu::always_inline]] inline void load4(const Record* __restrict rec, int a, int b, int e, int d,
                                         lanes::Double4 (&r)[4]) {
  static_assert(sizeof(Record) == sizeof(lanes::Double4), "a record is four doubles");
  const auto at = [rec](int i) { return lanes::load_double4(reinterpret_cast<const double*>(rec + i)); };
  r[0] = at(a), r[1] = at(b), r[2] = at(e), r[3] = at(d);
  lanes::transpose(r);
}

// The quaternions of voxels a, b, e, d into rows k..k+3 of the four columns c.
[[gnu::always_inline]] inline void gather4(const Quat* __restrict q, int a, int b, int e, int d,
                                           double* const c[4], int k) {
  lanes::Double4 r[4];
  load4(q, a, b, e, d, r);
  for (int j = 0; j < 4; ++j) lanes::store(c[j] + k, r[j]);
}

}  // namespace gather_detail

// The orientations of the voxels voxel[0..count) into the columns w, x, y, z (w's column and the
// three after it) of `out`, a view of block scratch. Four at a time: four whole quaternion loads
// and a 4x4 transpose, where index loads would take one instruction or two per number.
template <class View>
[[gnu::always_inline]] inline void gather_orientations(const Quat* __restrict q, const int32_t* __restrict voxel,
                                                       int count, View out, typename View::Column w) {
  static_assert(View::kRows % 4 == 0, "the last group of four must fit the block");
  double* const c[4] = {out[w], out[column_after(w, 1)], out[column_after(w, 2)], out[column_after(w, 3)]};
  lanes::for_groups_of_four(count, [&](int k, int a, int b, int e, int d) {
    gather_detail::gather4(q, voxel[a], voxel[b], voxel[e], voxel[d], c, k);
  });
}

}  // namespace evovox::physics
