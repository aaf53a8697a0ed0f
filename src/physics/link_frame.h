// Co-rotational kinematics of one link (docs/model.md §2.2), shared by the force stage and the energy
// measure so both see the same u, theta1, theta2.
#pragma once
#include <cmath>
#include <cstdint>

#include "vec.h"

namespace evovox::physics {

// The link axis is turned onto +x by a cyclic permutation: x-link unchanged, y-link
// (x,y,z)->(y,z,x), z-link (x,y,z)->(z,x,y). docs/model.md words the frame with (y,-x,z) and
// (z,y,-x); the two differ by a quarter turn about the link axis, which changes no load: the beam's
// square section makes its formulas (beam.h) and the mode test symmetric under that turn
// (Links.CyclicAxesGiveTheModelsLoads checks it). A cyclic map is a pure reordering, so the link
// stage moves its columns by it without changing a sign. Both are proper rotations, so
// quaternion vector parts map the same.
template <class T>
inline Vec3T<T> to_link_axis(int axis, Vec3T<T> v) {
  if (axis == 1) return {v.y, v.z, v.x};
  if (axis == 2) return {v.z, v.x, v.y};
  return v;
}
template <class T>
inline Vec3T<T> from_link_axis(int axis, Vec3T<T> v) {
  if (axis == 1) return {v.z, v.x, v.y};
  if (axis == 2) return {v.y, v.z, v.x};
  return v;
}
template <class T>
inline QuatT<T> to_link_axis(int axis, QuatT<T> q) {
  const Vec3T<T> v = to_link_axis(axis, Vec3T<T>{q.x, q.y, q.z});
  return {q.w, v.x, v.y, v.z};
}
// to_link_axis as a permutation: world component i is the link frame's component to[i], so
// from_link_axis takes world component i from link component to[i]. The link stage applies it
// where it moves data in and out (its gather, its records), so that one compiled loop serves all
// three axes.
struct AxisMap {
  int to[3];
};
inline AxisMap axis_map(int axis) {
  AxisMap a{};
  const Vec3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = to_link_axis(axis, unit[i]);
    a.to[i] = e.x != 0 ? 0 : e.y != 0 ? 1 : 2;
  }
  return a;
}

// Small-angle mode thresholds with hysteresis.
inline constexpr double kSmallTurnEnter = 0.05, kSmallTurnLeave = 0.06;
inline constexpr double kExtendEnter = 0.5, kExtendLeave = 0.6;

template <class T>
struct LinkFrame {
  Vec3T<T> u, theta1, theta2;
  QuatT<T> to_neg_frame;  // link frame -> neg voxel frame is the inverse of this (q_a)
  QuatT<T> to_pos_frame;  // link frame -> pos voxel frame is the inverse of this (q_a * q_rel)
};

// The pos voxel's offset d and relative rotation q_rel in the neg voxel's frame, from the offset
// and both orientations already in the link's axes (to_link_axis), as the link stage gathers them.
template <class T>
struct LinkRelative {
  Vec3T<T> d;
  QuatT<T> q_rel;
};

template <class T>
[[gnu::always_inline]] inline LinkRelative<T> link_relative(Vec3T<T> offset, QuatT<T> q_neg, QuatT<T> q_pos) {
  const QuatT<T> q_neg_inv = conjugate(q_neg);
  return {rotate(q_neg_inv, offset), q_neg_inv * q_pos};
}

// The link mode after this step's hysteresis test (1 small-angle, 0 large-angle). Written with
// bitwise logic so that the vectorised link loop has no branches, and without divisions (slow
// in SIMD): turn = lateral / d.x and extend = stretch / rest, with d.x > 0 and rest > 0.
template <class T>
[[gnu::always_inline]] inline bool next_link_mode(bool small_angle, Vec3T<T> d, T rest_length) {
  const T lateral = std::abs(d.y) + std::abs(d.z);
  const T stretch = std::abs(rest_length - d.x);
  const bool ahead = d.x > 0;
  const bool enter = ahead & (lateral < T(kSmallTurnEnter) * d.x) & (stretch < T(kExtendEnter) * rest_length);
  const bool leave = !ahead | (lateral > T(kSmallTurnLeave) * d.x) | (stretch > T(kExtendLeave) * rest_length);
  return (small_angle & !leave) | (!small_angle & enter);
}

// Updates `small_angle` by the hysteresis test and returns the link's frame in that mode; offset
// is the pos voxel's position minus the neg voxel's (world frame). The world data is turned into
// the link's axes first, as the link stage's gather does, so that every path rounds alike.
template <class T>
[[gnu::always_inline]] inline LinkFrame<T> link_frame(int axis, Vec3T<T> offset, QuatT<T> q_neg, QuatT<T> q_pos,
                                                      T rest_length, Flag& small_angle) {
  const auto [d, q_rel] =
      link_relative(to_link_axis(axis, offset), to_link_axis(axis, q_neg), to_link_axis(axis, q_pos));
  small_angle = next_link_mode(small_angle, d, rest_length);
  LinkFrame<T> f;
  if (small_angle) {
    f.u = {d.x - rest_length, d.y, d.z};
    f.theta1 = {};
    f.theta2 = rotation_vector(q_rel);
    f.to_neg_frame = QuatT<T>{};
    f.to_pos_frame = q_rel;
  } else {
    const QuatT<T> q_a = rotation_onto_x(d);
    const QuatT<T> q2 = q_a * q_rel;
    f.u = {length(d) - rest_length, T(0), T(0)};
    f.theta1 = rotation_vector(q_a);
    f.theta2 = rotation_vector(q2);
    f.to_neg_frame = q_a;
    f.to_pos_frame = q2;
  }
  return f;
}

}  // namespace evovox::physics
