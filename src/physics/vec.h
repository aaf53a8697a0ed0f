// Small 3-vector and quaternion value types for the engine (header-only, inlined), of any
// floating type: the integration state is double, the link stage is `Real` (real.h).
#pragma once
// Laid out by hand: one-line operator templates and requires-clauses, which clang-format 14 would split.
// clang-format off
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace evovox::physics {

// State flags are int32_t, not uint8_t: a store through a char type may alias anything, which
// stops the compiler from keeping array pointers in registers across the hot loops.
using Flag = int32_t;

template <class T>
struct Vec3T {
  T x = 0, y = 0, z = 0;
};
using Vec3 = Vec3T<double>;

// A scalar argument of the vector's own type, not deduced: 0.5 * v works for a float v.
template <class T>
using Same = std::type_identity_t<T>;

template <class T> inline Vec3T<T> operator+(Vec3T<T> a, Vec3T<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline Vec3T<T> operator-(Vec3T<T> a, Vec3T<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> inline Vec3T<T> operator-(Vec3T<T> a) { return {-a.x, -a.y, -a.z}; }
template <class T> inline Vec3T<T> operator*(Same<T> s, Vec3T<T> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> inline Vec3T<T> operator*(Vec3T<T> a, Same<T> s) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> inline Vec3T<T>& operator+=(Vec3T<T>& a, Vec3T<T> b) { a = a + b; return a; }
template <class T> inline Vec3T<T>& operator-=(Vec3T<T>& a, Vec3T<T> b) { a = a - b; return a; }
template <class T> inline T dot(Vec3T<T> a, Vec3T<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> inline Vec3T<T> cross(Vec3T<T> a, Vec3T<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> inline T length(Vec3T<T> a) { return std::sqrt(dot(a, a)); }

// Unit quaternion w + (x, y, z); rotates body -> world.
template <class T>
struct QuatT {
  T w = 1, x = 0, y = 0, z = 0;
};
using Quat = QuatT<double>;

// Conversions between precisions.
template <class To, class From> inline Vec3T<To> cast(Vec3T<From> v) { return {To(v.x), To(v.y), To(v.z)}; }
template <class To, class From> inline QuatT<To> cast(QuatT<From> q) { return {To(q.w), To(q.x), To(q.y), To(q.z)}; }

template <class T> inline QuatT<T> operator*(QuatT<T> a, QuatT<T> b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <class T> inline QuatT<T> conjugate(QuatT<T> q) { return {q.w, -q.x, -q.y, -q.z}; }

template <class T> inline Vec3T<T> rotate(QuatT<T> q, Vec3T<T> v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u the vector part.
  const Vec3T<T> u{q.x, q.y, q.z};
  const Vec3T<T> t = T(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}
template <class T> inline Vec3T<T> rotate_inv(QuatT<T> q, Vec3T<T> v) { return rotate(conjugate(q), v); }

template <class T> inline QuatT<T> normalized(QuatT<T> q) {
  const T n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// Normalises a quaternion that is already unit to rounding error (a product of unit ones): one
// Newton step for 1/|q| instead of a square root and a division. Error O((|q|^2 - 1)^2).
template <class T> inline QuatT<T> renormalized(QuatT<T> q) {
  const T k = T(1.5) - T(0.5) * (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {k * q.w, k * q.x, k * q.y, k * q.z};
}

// atan(r)/r as its series in r^2, times 2: error below r^10/11 < 1e-11 for r^2 < 0.01.
template <class T> inline T atan_series(T r2) {
  return T(1) + r2 * (T(-1.0 / 3) + r2 * (T(1.0 / 5) + r2 * (T(-1.0 / 7) + r2 * T(1.0 / 9))));
}

// The largest r^2 = tan^2(angle / 2) that atan_series covers (angles below ~0.2 rad).
inline constexpr double kAtanSeriesLimit = 0.01;

// rotation_vector by the series alone, without branches, so that vectorised loops use it: the
// vector, and r^2, which says whether the series holds (r2 < kAtanSeriesLimit). Taking the shorter
// of q and -q is a multiplication by the sign of w, exact.
template <class T>
struct SeriesRotation {
  Vec3T<T> v;
  T r2;
};
template <class T> [[gnu::always_inline]] inline SeriesRotation<T> rotation_vector_series(QuatT<T> q) {
  const T sign = std::copysign(T(1), q.w);
  const T inv_w = T(1) / (sign * q.w);  // one division, not two: they are slow in SIMD
  const T r2 = (q.x * q.x + q.y * q.y + q.z * q.z) * (inv_w * inv_w);
  const T k = sign * (T(2) * inv_w) * atan_series(r2);
  return {{k * q.x, k * q.y, k * q.z}, r2};
}

// Rotation vector (axis * angle) of q, taking the shorter of q and -q. angle = 2 atan2(s, w) with
// s = |q.xyz|, and we need angle / s. Link rotations are nearly always small, where the series
// of atan(r)/r in r = s/w replaces a costly atan2.
template <class T> inline Vec3T<T> rotation_vector(QuatT<T> q) {
  const SeriesRotation<T> series = rotation_vector_series(q);
  if (series.r2 < T(kAtanSeriesLimit)) return series.v;
  if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
  const T s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const T k = T(2) * std::atan2(s, q.w) / s;
  return {k * q.x, k * q.y, k * q.z};
}

// Quaternion of the rotation by vector r (axis * angle).
// Below this squared angle (a < 0.1 rad) a rotation vector's quaternion is its series.
inline constexpr double kRotationSeriesLimit = 1e-2;
// The quaternion of rotation vector r with a2 = |r|^2 < kRotationSeriesLimit: Taylor terms to a^8
// are exact in double there (the first left out is below 3e-20 at a = 0.1 rad). An integration
// step turns a voxel by less than that, so the voxel stage never calls sin and cos.
template <class T> inline QuatT<T> rotation_series(Vec3T<T> r, T a2) {
  const T c = T(1) + a2 * (T(-1.0 / 8) + a2 * (T(1.0 / 384) + a2 * (T(-1.0 / 46080) + a2 * T(1.0 / 10321920))));
  const T s = T(0.5) + a2 * (T(-1.0 / 48) + a2 * (T(1.0 / 3840) + a2 * (T(-1.0 / 645120) + a2 * T(1.0 / 185794560))));
  return {c, s * r.x, s * r.y, s * r.z};  // cos(a/2), sin(a/2) / a times r
}
template <class T> inline QuatT<T> from_rotation_vector(Vec3T<T> r) {
  const T a2 = dot(r, r);
  if (a2 < T(kRotationSeriesLimit)) return rotation_series(r, a2);
  const T a = std::sqrt(a2);
  const T s = std::sin(T(0.5) * a) / a;
  return {std::cos(T(0.5) * a), s * r.x, s * r.y, s * r.z};
}

// The shortest rotation taking direction d onto +x. Selects, not early returns, for the
// vectorised large-angle pass (the lanes of the two special cases compute NaNs they discard).
template <class T> [[gnu::always_inline]] inline QuatT<T> rotation_onto_x(Vec3T<T> d) {
  const T n = length(d);
  const Vec3T<T> u = (T(1) / n) * d;
  // axis = u x (1,0,0) = (0, u.z, -u.y); cos(angle) = u.x
  const T c = u.x;
  // 1 - 1e-15 in double; in float, where that is 1, the number just below 1.
  const T near_one = std::min(T(1) - T(1e-15), T(1) - std::numeric_limits<T>::epsilon() / 2);
  const bool along = c > near_one, against = c < -near_one;  // identity; 180 degrees about z
  const T half = std::sqrt(T(0.5) * (T(1) + c));  // cos(angle/2)
  const T k = T(1) / (T(2) * half);                 // sin(angle/2) / sin(angle)
  return {along ? T(1) : against ? T(0) : half, T(0), along | against ? T(0) : k * u.z,
          along ? T(0) : against ? T(1) : -k * u.y};
}

// Plain double overloads beside the templates: they accept what converts to a Vec3 or a Quat (a
// Vec3Columns::Ref, a braced list), which template argument deduction does not.
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return operator+<double>(a, b); }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return operator-<double>(a, b); }
inline Vec3 operator-(const Vec3& a) { return operator-<double>(a); }
inline Vec3 operator*(double s, const Vec3& a) { return operator*<double>(s, a); }
inline Vec3 operator*(const Vec3& a, double s) { return operator*<double>(a, s); }
inline Vec3& operator+=(Vec3& a, const Vec3& b) { return operator+=<double>(a, b); }
inline Vec3& operator-=(Vec3& a, const Vec3& b) { return operator-=<double>(a, b); }
inline double dot(const Vec3& a, const Vec3& b) { return dot<double>(a, b); }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return cross<double>(a, b); }
inline double length(const Vec3& a) { return length<double>(a); }
inline Vec3 rotate(const Quat& q, const Vec3& v) { return rotate<double>(q, v); }
inline Vec3 rotate_inv(const Quat& q, const Vec3& v) { return rotate_inv<double>(q, v); }
inline Quat from_rotation_vector(const Vec3& r) { return from_rotation_vector<double>(r); }
inline Vec3 rotation_vector(const Quat& q) { return rotation_vector<double>(q); }

}  // namespace evovox::physics
// clang-format on
