// Fixed-width vectors of 256 bits (GCC's vector extension, lowered to whatever the target has),
// their unaligned loads and stores, and the transposes that turn rows of a record (AoS) into
// columns (SoA) and back where a stage needs both: orientations into the link stage's columns
// (block_gather.h), link forces from columns into per-end records and face sums from records into
// columns (docs/engine.md, "The link stage, laid out for SIMD").
#pragma once
#include <algorithm>
#include <array>
#include <cstring>

namespace evovox::physics::lanes {

using Double4 = double __attribute__((vector_size(32)));
using Float8 = float __attribute__((vector_size(32)));

template <class V, class T>
[[gnu::always_inline]] inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V, class T>
[[gnu::always_inline]] inline void store(T* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// Groups of four rows of [0, count), the last one made up by repeating the last row: the caller
// writes four rows per group, so its output has room for count rounded up to 4 (the link
// stage's block scratch, the voxel stage's face sums), and the repeated rows are never read:
// cheaper than a scalar remainder loop. f(k, a, b, e, d) gets the first row k and the four rows.
template <class F>
[[gnu::always_inline]] inline void for_groups_of_four(int count, F f) {
  int k = 0;
  for (; k + 4 <= count; k += 4) f(k, k, k + 1, k + 2, k + 3);
  if (k < count) {
    const int last = count - 1;
    f(k, k, std::min(k + 1, last), std::min(k + 2, last), last);
  }
}

// Four doubles at p, or four floats widened (exact).
[[gnu::always_inline]] inline Double4 load_double4(const double* p) { return load<Double4>(p); }
[[gnu::always_inline]] inline Double4 load_double4(const float* p) {
  return Double4{p[0], p[1], p[2], p[3]};  // one widening load (__builtin_convertvector takes three)
}

// A 4x4 transpose in place: r[j][k] becomes r[k][j].
[[gnu::always_inline]] inline void transpose(Double4 (&r)[4]) {
  const Double4 t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6),
                t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const Double4 t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6),
                t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5), r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7), r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// Rows k..k+7 of six float columns into eight whole records of eight floats (record j at rec + j *
// stride gets row k + j in fields 0..5, and in fields 6 and 7 copies of two others: the records'
// pads, which nothing reads). An 8x8 transpose with two of its columns left as they fall: 20
// shuffles, and one 256-bit store a record. Only the first n records are written.
[[gnu::always_inline]] inline void columns_to_records(const std::array<const float*, 6>& col, int k, float* rec,
                                                      int stride, int n) {
  Float8 c[6];
  for (int j = 0; j < 6; ++j) c[j] = load<Float8>(col[j] + k);
  // Pairs of fields 0-1, 2-3, 4-5, interleaved: rows 0, 1, 4, 5 (lo), rows 2, 3, 6, 7 (hi).
  Float8 lo[3], hi[3];
  for (int j = 0; j < 3; ++j) {
    lo[j] = __builtin_shufflevector(c[2 * j], c[2 * j + 1], 0, 8, 1, 9, 4, 12, 5, 13);
    hi[j] = __builtin_shufflevector(c[2 * j], c[2 * j + 1], 2, 10, 3, 11, 6, 14, 7, 15);
  }
  // Fields 0..3 of rows j and j + 4 in quad[j]'s halves; fields 4, 5 of rows j and j + 4 first in
  // pair[j]'s halves (then a copy of another row's, in the pads).
  const Float8 quad[4] = {__builtin_shufflevector(lo[0], lo[1], 0, 1, 8, 9, 4, 5, 12, 13),
                          __builtin_shufflevector(lo[0], lo[1], 2, 3, 10, 11, 6, 7, 14, 15),
                          __builtin_shufflevector(hi[0], hi[1], 0, 1, 8, 9, 4, 5, 12, 13),
                          __builtin_shufflevector(hi[0], hi[1], 2, 3, 10, 11, 6, 7, 14, 15)};
  const Float8 pair[4] = {lo[2], __builtin_shufflevector(lo[2], lo[2], 2, 3, 0, 1, 6, 7, 4, 5), hi[2],
                          __builtin_shufflevector(hi[2], hi[2], 2, 3, 0, 1, 6, 7, 4, 5)};
  const auto row = [&](int j) {
    const Float8 q = quad[j % 4], p = pair[j % 4];
    return j < 4 ? __builtin_shufflevector(q, p, 0, 1, 2, 3, 8, 9, 10, 11)
                 : __builtin_shufflevector(q, p, 4, 5, 6, 7, 12, 13, 14, 15);
  };
  if (n == 8) {  // a whole group: stores at fixed offsets, no count checks
    for (int j = 0; j < 8; ++j) store(rec + j * stride, row(j));
  } else {
    for (int j = 0; j < n; ++j) store(rec + j * stride, row(j));
  }
}

// The same for double columns: per four rows, a 4x4 transpose of fields 0..3 and one of 4..5
// (the double build is for checking, not speed).
[[gnu::always_inline]] inline void columns_to_records(const std::array<const double*, 6>& col, int k, double* rec,
                                                      int stride, int n) {
  using Double2 = double __attribute__((vector_size(16)));
  for (int g = 0; g < n; g += 4) {
    Double4 quad[4], pair[4] = {};
    for (int j = 0; j < 4; ++j) quad[j] = load<Double4>(col[j] + k + g);
    for (int j = 0; j < 2; ++j) pair[j] = load<Double4>(col[4 + j] + k + g);
    transpose(quad), transpose(pair);
    for (int j = 0; j < 4 && g + j < n; ++j) {
      store(rec + (g + j) * stride, quad[j]);
      store(rec + (g + j) * stride + 4, Double2{pair[j][0], pair[j][1]});
    }
  }
}

}  // namespace evovox::physics::lanes
