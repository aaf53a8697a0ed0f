// Per-voxel 3-vectors stored as three columns (every x, then every y, then every z), and
// quaternions as four, so that the loops across voxels load and store whole SIMD lanes instead of
// shuffling components apart and back. Element access reads a Vec3 (a Quat), or (non-const) gives
// a proxy with references to the components that assigns from one, so code that touches one
// voxel reads as it would with std::vector<Vec3>.
#pragma once
// Laid out by hand: one-line operator templates and requires-clauses, which clang-format 14 would split.
// clang-format off
#include <algorithm>
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "vec.h"

namespace evovox::physics {

// The three columns as restrict pointers, for a loop across voxels; [i] reads element i. Pointers
// to double convert to pointers to const double.
template <class T>
struct Vec3Pointers {
  T *__restrict x, *__restrict y, *__restrict z;
  Vec3 operator[](int i) const { return {x[i], y[i], z[i]}; }
  operator Vec3Pointers<const T>() const
    requires(!std::is_const_v<T>)
  {
    return {x, y, z};
  }
};

// The four columns of quaternions the same way.
template <class T>
struct QuatPointers {
  T *__restrict w, *__restrict x, *__restrict y, *__restrict z;
  Quat operator[](int i) const { return {w[i], x[i], y[i], z[i]}; }
};

// The storage of K per-voxel columns: every voxel's first component, then every second, ...
template <int K>
class ComponentColumns {
 public:
  int size() const { return size_; }
  double* column(int k) { return data_.data() + k * static_cast<size_t>(size_); }
  const double* column(int k) const { return data_.data() + k * static_cast<size_t>(size_); }
  // All K columns as one array of K * size() doubles (to compare or copy states whole).
  const std::vector<double>& values() const { return data_; }

 protected:
  // n rows, each component k set to v[k] (the subclasses' assign and fill).
  void assign_components(int n, const std::array<double, K>& v) {
    size_ = n;
    data_.resize(K * static_cast<size_t>(n));
    fill_components(v);
  }
  void fill_components(const std::array<double, K>& v) {
    for (int k = 0; k < K; ++k) std::fill_n(column(k), size_, v[k]);
  }

 private:
  std::vector<double> data_;
  int size_ = 0;
};

class Vec3Columns : public ComponentColumns<3> {
 public:
  // One element, by reference. Copies of it alias the element: read it into a Vec3 to keep a value.
  struct Ref {
    double &x, &y, &z;
    operator Vec3() const { return {x, y, z}; }
    const Ref& operator=(Vec3 v) const {
      x = v.x, y = v.y, z = v.z;
      return *this;
    }
    const Ref& operator=(const Ref& r) const { return *this = Vec3(r); }
    const Ref& operator+=(Vec3 v) const { return *this = Vec3(*this) + v; }
    const Ref& operator-=(Vec3 v) const { return *this = Vec3(*this) - v; }
  };

  Vec3Columns() = default;
  explicit Vec3Columns(const std::vector<Vec3>& values) {
    assign(static_cast<int>(values.size()), Vec3{});
    for (int i = 0; i < size(); ++i) (*this)[i] = values[i];
  }
  void assign(int n, Vec3 v) { assign_components(n, {v.x, v.y, v.z}); }
  void fill(Vec3 v) { fill_components({v.x, v.y, v.z}); }

  Ref operator[](int i) { return {x()[i], y()[i], z()[i]}; }
  Vec3 operator[](int i) const { return {x()[i], y()[i], z()[i]}; }

  // The columns, for loops across voxels.
  double* x() { return column(0); }
  double* y() { return column(1); }
  double* z() { return column(2); }
  const double* x() const { return column(0); }
  const double* y() const { return column(1); }
  const double* z() const { return column(2); }
  Vec3Pointers<double> pointers() { return {x(), y(), z()}; }
  Vec3Pointers<const double> pointers() const { return {x(), y(), z()}; }
};

// Per-voxel quaternions as four columns (w, x, y, z), the same way.
class QuatColumns : public ComponentColumns<4> {
 public:
  struct Ref {
    double &w, &x, &y, &z;
    operator Quat() const { return {w, x, y, z}; }
    const Ref& operator=(Quat q) const {
      w = q.w, x = q.x, y = q.y, z = q.z;
      return *this;
    }
    const Ref& operator=(const Ref& r) const { return *this = Quat(r); }
  };

  void assign(int n, Quat q) { assign_components(n, {q.w, q.x, q.y, q.z}); }
  void fill(Quat q) { fill_components({q.w, q.x, q.y, q.z}); }

  Ref operator[](int i) { return {w()[i], x()[i], y()[i], z()[i]}; }
  Quat operator[](int i) const { return {w()[i], x()[i], y()[i], z()[i]}; }

  double* w() { return column(0); }
  double* x() { return column(1); }
  double* y() { return column(2); }
  double* z() { return column(3); }
  const double* w() const { return column(0); }
  const double* x() const { return column(1); }
  const double* y() const { return column(2); }
  const double* z() const { return column(3); }
  QuatPointers<double> pointers() { return {w(), x(), y(), z()}; }
};

}  // namespace evovox::physics
// clang-format on
