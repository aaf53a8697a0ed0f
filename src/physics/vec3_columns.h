// Per-voxel 3-vectors stored as three columns (every x, then every y, then every z), so that the
// loops across voxels load and store whole SIMD lanes instead of shuffling x, y, z apart and back.
// Element access reads a Vec3, or (non-const) gives a proxy with x, y, z references that assigns
// from a Vec3, so code that touches one voxel reads as it would with std::vector<Vec3>.
#pragma once
#include <algorithm>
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

class Vec3Columns {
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
    for (int i = 0; i < size_; ++i) (*this)[i] = values[i];
  }
  void assign(int n, Vec3 v) {
    size_ = n;
    data_.resize(3 * static_cast<size_t>(n));
    fill(v);
  }
  void fill(Vec3 v) {
    std::fill_n(x(), size_, v.x);
    std::fill_n(y(), size_, v.y);
    std::fill_n(z(), size_, v.z);
  }

  int size() const { return size_; }
  Ref operator[](int i) { return {x()[i], y()[i], z()[i]}; }
  Vec3 operator[](int i) const { return {x()[i], y()[i], z()[i]}; }

  // The columns, for loops across voxels.
  double* x() { return data_.data(); }
  double* y() { return data_.data() + size_; }
  double* z() { return data_.data() + 2 * static_cast<size_t>(size_); }
  const double* x() const { return data_.data(); }
  const double* y() const { return data_.data() + size_; }
  const double* z() const { return data_.data() + 2 * static_cast<size_t>(size_); }
  Vec3Pointers<double> pointers() { return {x(), y(), z()}; }
  Vec3Pointers<const double> pointers() const { return {x(), y(), z()}; }
  // All three columns as one array of 3 * size() doubles (to compare or copy states whole).
  const std::vector<double>& values() const { return data_; }

 private:
  std::vector<double> data_;
  int size_ = 0;
};

}  // namespace evovox::physics
