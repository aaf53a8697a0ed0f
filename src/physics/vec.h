// Small 3-vector and quaternion value types for the engine (header-only, inlined).
#pragma once
#include <cmath>
#include <cstdint>

namespace evovox::physics {

// State flags are int32_t, not uint8_t: a store through a char type may alias anything, which
// stops the compiler from keeping array pointers in registers across the hot loops.
using Flag = int32_t;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3& operator+=(Vec3& a, Vec3 b) { a = a + b; return a; }
inline Vec3& operator-=(Vec3& a, Vec3 b) { a = a - b; return a; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }

// Unit quaternion w + (x, y, z); rotates body -> world.
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Vec3 rotate(Quat q, Vec3 v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u the vector part.
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
inline Vec3 rotate_inv(Quat q, Vec3 v) { return rotate(conjugate(q), v); }

inline Quat normalized(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// Normalises a quaternion that is already unit to rounding error (a product of unit ones): one
// Newton step for 1/|q| instead of a square root and a division. Error O((|q|^2 - 1)^2).
inline Quat renormalized(Quat q) {
  const double k = 1.5 - 0.5 * (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {k * q.w, k * q.x, k * q.y, k * q.z};
}

// Rotation vector (axis * angle) of q, taking the shorter of q and -q.
inline Vec3 rotation_vector(Quat q) {
  if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
  const double s2 = q.x * q.x + q.y * q.y + q.z * q.z;
  // angle = 2 atan2(s, w) and we need angle / s. Link rotations are nearly always small, where
  // the series of atan(r)/r in r = s/w (error below r^10/11 < 1e-11 for r < 0.1) replaces a
  // costly atan2.
  double k;
  const double inv_w = 1.0 / q.w;  // one division, not two: they are slow in SIMD
  const double r2 = s2 * (inv_w * inv_w);
  if (r2 < 0.01) {
    k = (2.0 * inv_w) * (1.0 + r2 * (-1.0 / 3 + r2 * (1.0 / 5 + r2 * (-1.0 / 7 + r2 * (1.0 / 9)))));
  } else {
    const double s = std::sqrt(s2);
    k = 2.0 * std::atan2(s, q.w) / s;
  }
  return {k * q.x, k * q.y, k * q.z};
}

// Quaternion of the rotation by vector r (axis * angle).
// Below this squared angle (a < 1e-3 rad) a rotation vector's quaternion is its series.
inline constexpr double kRotationSeriesLimit = 1e-6;
// The quaternion of rotation vector r with a2 = |r|^2 < kRotationSeriesLimit: Taylor terms to a^4
// are exact there (a < 1e-3 rad, as in every integration step).
inline Quat rotation_series(Vec3 r, double a2) {
  const double c = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;   // cos(a/2)
  const double s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;  // sin(a/2) / a
  return {c, s * r.x, s * r.y, s * r.z};
}
inline Quat from_rotation_vector(Vec3 r) {
  const double a2 = dot(r, r);
  if (a2 < kRotationSeriesLimit) return rotation_series(r, a2);
  const double a = std::sqrt(a2);
  const double s = std::sin(0.5 * a) / a;
  return {std::cos(0.5 * a), s * r.x, s * r.y, s * r.z};
}

// The shortest rotation taking direction d onto +x.
inline Quat rotation_onto_x(Vec3 d) {
  const double n = length(d);
  const Vec3 u = (1.0 / n) * d;
  // axis = u x (1,0,0) = (0, u.z, -u.y); cos(angle) = u.x
  const double c = u.x;
  if (c > 1.0 - 1e-15) return Quat{};
  if (c < -1.0 + 1e-15) return Quat{0, 0, 0, 1};  // 180 degrees about z
  const double half = std::sqrt(0.5 * (1.0 + c));  // cos(angle/2)
  const double k = 1.0 / (2.0 * half);              // sin(angle/2) / sin(angle)
  return {half, 0.0, k * u.z, -k * u.y};
}

}  // namespace evovox::physics
