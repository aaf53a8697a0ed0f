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
using Float2 = float __attribute__((vector_size(8)));
using Float4 = float __attribute__((vector_size(16)));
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
  const Double4 t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const Double4 t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5), r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7), r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// Rows k..k+7 of six float columns into fields 0..5 of eight records (record j at rec + j *
// stride gets row k + j); the records' other fields are left alone. Cheaper than a whole 8x8
// transpose: fields 0..3 are a 4x4 transpose in each 128-bit half, 4..5 one interleave, stored as
// 128- and 64-bit pieces. Only the first n records are written.
[[gnu::always_inline]] inline void columns_to_records(const std::array<const float*, 6>& col, int k, float* rec, int stride, int n) {
  Float8 c[6];
  for (int j = 0; j < 6; ++j) c[j] = load<Float8>(col[j] + k);
  const Float8 ab_lo = __builtin_shufflevector(c[0], c[1], 0, 8, 1, 9, 4, 12, 5, 13);
  const Float8 ab_hi = __builtin_shufflevector(c[0], c[1], 2, 10, 3, 11, 6, 14, 7, 15);
  const Float8 cd_lo = __builtin_shufflevector(c[2], c[3], 0, 8, 1, 9, 4, 12, 5, 13);
  const Float8 cd_hi = __builtin_shufflevector(c[2], c[3], 2, 10, 3, 11, 6, 14, 7, 15);
  // Row j's four first fields: the low half of quad[j % 4] for j < 4, its high half for j >= 4.
  const Float8 quad[4] = {__builtin_shufflevector(ab_lo, cd_lo, 0, 1, 8, 9, 4, 5, 12, 13),
                          __builtin_shufflevector(ab_lo, cd_lo, 2, 3, 10, 11, 6, 7, 14, 15),
                          __builtin_shufflevector(ab_hi, cd_hi, 0, 1, 8, 9, 4, 5, 12, 13),
                          __builtin_shufflevector(ab_hi, cd_hi, 2, 3, 10, 11, 6, 7, 14, 15)};
  // Rows 0, 1, 4, 5 then 2, 3, 6, 7 of fields 4 and 5, in pairs.
  const Float8 pair[2] = {__builtin_shufflevector(c[4], c[5], 0, 8, 1, 9, 4, 12, 5, 13),
                          __builtin_shufflevector(c[4], c[5], 2, 10, 3, 11, 6, 14, 7, 15)};
  const auto store_row = [&](int j) {
    const Float8 q = quad[j % 4], p = pair[(j / 2) % 2];
    const Float4 first = j < 4 ? __builtin_shufflevector(q, q, 0, 1, 2, 3) : __builtin_shufflevector(q, q, 4, 5, 6, 7);
    const int at = 2 * (j % 2) + 4 * (j / 4);  // the pair's place in p
    const Float2 second = {p[at], p[at + 1]};
    store(rec + j * stride, first);
    store(rec + j * stride + 4, second);
  };
  if (n == 8) {  // a whole group: stores at fixed offsets, no count checks
    for (int j = 0; j < 8; ++j) store_row(j);
  } else {
    for (int j = 0; j < n; ++j) store_row(j);
  }
}

// The same for double columns: per four rows, a 4x4 transpose of fields 0..3 and one of 4..5
// (the double build is for checking, not speed).
[[gnu::always_inline]] inline void columns_to_records(const std::array<const double*, 6>& col, int k, double* rec, int stride,
                                                      int n) {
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
