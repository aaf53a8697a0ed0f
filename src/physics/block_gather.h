// Gathering voxel data of one block into SoA scratch columns (columns.h), shared by the link stage
// and the fluid stage (docs/engine.md, "The link stage, laid out for SIMD").
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "columns.h"
#include "vec.h"

namespace evovox::physics {
namespace gather_detail {

// Four doubles as one value: GCC lowers these to whatever vector instructions the target has.
using Double4 = double __attribute__((vector_size(32)));
inline Double4 load4(const double* p) {
  Double4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(double* p, Double4 v) { std::memcpy(p, &v, sizeof v); }

// The quaternions of voxels a, b, e, d into rows k..k+3 of the four columns c.
[[gnu::always_inline]] inline void gather4(const Quat* __restrict q, int a, int b, int e, int d,
                                           double* const c[4], int k) {
  const Double4 qa = load4(&q[a].w), qb = load4(&q[b].w), qe = load4(&q[e].w), qd = load4(&q[d].w);
  const Double4 ab_wy = __builtin_shufflevector(qa, qb, 0, 4, 2, 6), ab_xz = __builtin_shufflevector(qa, qb, 1, 5, 3, 7);
  const Double4 ed_wy = __builtin_shufflevector(qe, qd, 0, 4, 2, 6), ed_xz = __builtin_shufflevector(qe, qd, 1, 5, 3, 7);
  store4(c[0] + k, __builtin_shufflevector(ab_wy, ed_wy, 0, 1, 4, 5));
  store4(c[1] + k, __builtin_shufflevector(ab_xz, ed_xz, 0, 1, 4, 5));
  store4(c[2] + k, __builtin_shufflevector(ab_wy, ed_wy, 2, 3, 6, 7));
  store4(c[3] + k, __builtin_shufflevector(ab_xz, ed_xz, 2, 3, 6, 7));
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
