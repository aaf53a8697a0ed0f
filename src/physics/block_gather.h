// Gathering voxel data of one block of links into SoA scratch columns (columns.h; docs/engine.md,
// "The link stage, laid out for SIMD").
#pragma once
#include <cstdint>

#include "columns.h"
#include "lanes.h"
#include "link_frame.h"
#include "vec.h"

namespace evovox::physics {
namespace gather_detail {

// The 4-double records that start at base[a], base[b], base[e], base[d] (quaternions, poses, by
// Model::link_neg_at / link_pos_at), transposed: r[j] holds field j of the four.
[[gnu::always_inline]] inline void load4(const double* __restrict base, int a, int b, int e, int d,
                                         lanes::Double4 (&r)[4]) {
  r[0] = lanes::load_double4(base + a), r[1] = lanes::load_double4(base + b);
  r[2] = lanes::load_double4(base + e), r[3] = lanes::load_double4(base + d);
  lanes::transpose(r);
}

// The quaternions at base[a], ... into rows k..k+3 of the four columns c.
[[gnu::always_inline]] inline void gather4(const double* __restrict base, int a, int b, int e, int d,
                                           double* const c[4], int k) {
  lanes::Double4 r[4];
  load4(base, a, b, e, d, r);
  for (int j = 0; j < 4; ++j) lanes::store(c[j] + k, r[j]);
}

}  // namespace gather_detail

// The orientations whose records start at q[at[0..count)] into the columns w, x, y, z (w's column
// and the three after it) of `out`, a view of block scratch, the vector part in the link axes of
// `axis` (link_frame.h: a reordering of the columns). Four at a time: four whole
// quaternion loads and a 4x4 transpose, where index loads would take one instruction or two per
// number.
template <class View>
[[gnu::always_inline]] inline void gather_orientations(const double* __restrict q, const int32_t* __restrict at,
                                                       int count, const AxisMap& axis, View out,
                                                       typename View::Column w) {
  static_assert(View::kRows % 4 == 0, "the last group of four must fit the block");
  double* const c[4] = {out[w], out[column_after(w, 1 + axis.to[0])], out[column_after(w, 1 + axis.to[1])],
                        out[column_after(w, 1 + axis.to[2])]};
  lanes::for_groups_of_four(
      count, [&](int k, int a, int b, int e, int d) { gather_detail::gather4(q, at[a], at[b], at[e], at[d], c, k); });
}

}  // namespace evovox::physics
