// Gathering voxel data of one block of links into SoA scratch columns (columns.h; docs/engine.md,
// "The link stage, laid out for SIMD").
#pragma once
#include <algorithm>
#include <cstdint>

#include "columns.h"
#include "lanes.h"
#include "vec.h"

namespace evovox::physics {
namespace gather_detail {

// The quaternions of voxels a, b, e, d into rows k..k+3 of the four columns c.
[[gnu::always_inline]] inline void gather4(const Quat* __restrict q, int a, int b, int e, int d,
                                           double* const c[4], int k) {
  lanes::Double4 r[4] = {lanes::load_double4(&q[a].w), lanes::load_double4(&q[b].w), lanes::load_double4(&q[e].w),
                         lanes::load_double4(&q[d].w)};
  lanes::transpose(r);
  for (int j = 0; j < 4; ++j) lanes::store(c[j] + k, r[j]);
}

}  // namespace gather_detail

// The orientations of the voxels voxel[0..count) into the columns w, x, y, z (w's column and the
// three after it) of `out`, a view of block scratch. Four at a time: four whole quaternion loads
// and a 4x4 transpose, where index loads would take one instruction or two per number. The last
// group repeats the last voxel to make up four, into rows the block has (kRows is a multiple of 4)
// but the stage never reads: cheaper than a scalar remainder loop.
template <class View>
[[gnu::always_inline]] inline void gather_orientations(const Quat* __restrict q, const int32_t* __restrict voxel,
                                                       int count, View out, typename View::Column w) {
  static_assert(View::kRows % 4 == 0, "the last group of four must fit the block");
  double* const c[4] = {out[w], out[column_after(w, 1)], out[column_after(w, 2)], out[column_after(w, 3)]};
  int k = 0;
  for (; k + 4 <= count; k += 4) gather_detail::gather4(q, voxel[k], voxel[k + 1], voxel[k + 2], voxel[k + 3], c, k);
  if (k < count) {
    const int last = count - 1;
    gather_detail::gather4(q, voxel[k], voxel[std::min(k + 1, last)], voxel[std::min(k + 2, last)], voxel[last], c, k);
  }
}

}  // namespace evovox::physics
