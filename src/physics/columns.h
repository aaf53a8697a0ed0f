// A layout of columns (SoA): one array of T per member of an enum, stored one after another. The
// State's per-link and per-voxel arrays and the stages' block scratch are each one such layout
// (docs/engine.md, "Shape"). The enum names the columns; its last member, the template argument
// kCount, is their number, so a layout's width is declared once, beside its names.
#pragma once
// Laid out by hand: one-line operator templates and requires-clauses, which clang-format 14 would split.
// clang-format off
#include <cstddef>
#include <type_traits>
#include <vector>

namespace evovox::physics {

// The row count of a layout whose length is known only at run time (one row per voxel or link).
inline constexpr int kRowsAtRunTime = 0;

// The columns for one loop, as restrict pointers (no aliasing reloads; docs/engine.md, "The link
// stage, laid out for SIMD"). With the rows fixed at compile time (block scratch): one base
// pointer and constant offsets, which leave the registers to the loop; otherwise one pointer per
// column, from the first row of a block on. A view of T converts to one of const T.
template <class T, auto kCount, int kRowCount>
struct ColumnsView {
  using Column = decltype(kCount);
  static constexpr int kRows = kRowCount;
  T* __restrict base;
  T* operator[](Column c) const { return base + static_cast<std::ptrdiff_t>(c) * kRows; }
  operator ColumnsView<const T, kCount, kRows>() const
    requires(!std::is_const_v<T>)
  {
    return {base};
  }
};
template <class T, auto kCount>
struct ColumnsView<T, kCount, kRowsAtRunTime> {
  using Column = decltype(kCount);
  static constexpr int kRows = kRowsAtRunTime;
  T* __restrict column[static_cast<int>(kCount)];
  T* operator[](Column c) const { return column[c]; }
  operator ColumnsView<const T, kCount, kRowsAtRunTime>() const
    requires(!std::is_const_v<T>)
  {
    ColumnsView<const T, kCount, kRowsAtRunTime> v;
    for (int c = 0; c < static_cast<int>(kCount); ++c) v.column[c] = column[c];
    return v;
  }
};

// The column k after `first` in the same layout: the y and z after an x.
template <class Column>
constexpr Column column_after(Column first, int k) {
  return static_cast<Column>(static_cast<int>(first) + k);
}

template <class T, auto kCount, int kRows = kRowsAtRunTime>
class Columns {
 public:
  using Column = decltype(kCount);
  using View = ColumnsView<T, kCount, kRows>;
  using ConstView = ColumnsView<const T, kCount, kRows>;
  static constexpr int kColumns = static_cast<int>(kCount);
  static_assert(kColumns > 0, "kCount is the enum's last member: the number of columns");

  // Sizes the columns and zeroes them: `rows` rows, or the fixed kRows.
  void resize(int rows)
    requires(kRows == kRowsAtRunTime)
  {
    assign(rows);
  }
  void resize()
    requires(kRows != kRowsAtRunTime)
  {
    assign(kRows);
  }
  int rows() const { return kRows == kRowsAtRunTime ? rows_ : kRows; }

  T* operator[](Column c) { return data_.data() + offset(c); }
  const T* operator[](Column c) const { return data_.data() + offset(c); }
  View view(int first = 0) { return make_view<View>(*this, first); }
  ConstView view(int first = 0) const { return make_view<ConstView>(*this, first); }

 private:
  void assign(int rows) {
    rows_ = rows;
    data_.assign(static_cast<std::size_t>(kColumns) * rows, T(0));
  }
  std::size_t offset(Column c) const { return static_cast<std::size_t>(c) * rows(); }
  template <class V, class Self>
  static V make_view(Self& self, int first) {
    if constexpr (kRows != kRowsAtRunTime) {
      return {self.data_.data() + first};
    } else {
      V v;
      for (int c = 0; c < kColumns; ++c) v.column[c] = self[static_cast<Column>(c)] + first;
      return v;
    }
  }

  std::vector<T> data_;
  int rows_ = 0;
};

}  // namespace evovox::physics
// clang-format on
