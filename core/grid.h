// Row-major 2D grids and their cells. Row 0 is the top line of a map; a cell's
// linear index is row * cols + col (Gymnasium's state numbering).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/check.h"

namespace volohm::core {

struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(const Cell& a, const Cell& b) {
    return a.row == b.row && a.col == b.col;
  }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
  friend std::ostream& operator<<(std::ostream& os, const Cell& c) {
    return os << "(" << c.row << "," << c.col << ")";
  }
};

// "[row, col]": a cell as scenario files write it and messages quote it.
inline std::string CellText(Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

template <typename T>
class Grid {
  static_assert(!std::is_same_v<T, bool>,
                "std::vector<bool> has no references; use Grid<uint8_t>");

 public:
  Grid() = default;
  Grid(int rows, int cols, T fill)
      : rows_(rows),
        cols_(cols),
        cells_(static_cast<size_t>(rows) * cols, fill) {
    VOLOHM_THROW_UNLESS(rows > 0 && cols > 0,
                        "grid size "
                            << rows << "x" << cols
                            << " is invalid; expected positive rows and cols");
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }

  bool Contains(Cell c) const {
    return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_;
  }
  int Index(Cell c) const { return c.row * cols_ + c.col; }
  Cell CellOf(int index) const { return {index / cols_, index % cols_}; }

  const T& operator[](int index) const { return cells_[index]; }
  T& operator[](int index) { return cells_[index]; }
  const T& at(Cell c) const { return cells_[Index(c)]; }
  T& at(Cell c) { return cells_[Index(c)]; }

  friend bool operator==(const Grid& a, const Grid& b) {
    return a.rows_ == b.rows_ && a.cols_ == b.cols_ && a.cells_ == b.cells_;
  }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<T> cells_;
};

}  // namespace volohm::core
