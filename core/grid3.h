// Layered 3D grids and their cells, for flight: layer 0 is the lowest, and
// within a layer rows and columns run as in Grid (a 2D map is the one-layer
// case). A cell's linear index is (layer * rows + row) * cols + col.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/check.h"

namespace volohm::core {

struct Cell3 {
  int layer = 0;  // z
  int row = 0;    // y
  int col = 0;    // x
  friend bool operator==(const Cell3& a, const Cell3& b) {
    return a.layer == b.layer && a.row == b.row && a.col == b.col;
  }
  friend bool operator!=(const Cell3& a, const Cell3& b) { return !(a == b); }
  friend std::ostream& operator<<(std::ostream& os, const Cell3& c) {
    return os << "(" << c.layer << "," << c.row << "," << c.col << ")";
  }
};

// "[layer, row, col]": a 3D cell as scenario files write it.
inline std::string CellText(Cell3 c) {
  return "[" + std::to_string(c.layer) + ", " + std::to_string(c.row) + ", " +
         std::to_string(c.col) + "]";
}

template <typename T>
class Grid3 {
  static_assert(!std::is_same_v<T, bool>,
                "std::vector<bool> has no references; use Grid3<uint8_t>");

 public:
  static constexpr long long kMaxCells = 1LL << 30;  // indices stay ints

  Grid3() = default;
  Grid3(int layers, int rows, int cols, T fill)
      : layers_(layers), rows_(rows), cols_(cols) {
    VOLOHM_THROW_UNLESS(layers > 0 && rows > 0 && cols > 0,
                        "grid size " << layers << "x" << rows << "x" << cols
                                     << " is invalid; expected positive "
                                        "layers, rows and cols");
    VOLOHM_THROW_UNLESS(
        static_cast<long long>(layers) * rows * cols <= kMaxCells,
        "grid size " << layers << "x" << rows << "x" << cols
                     << " is invalid; expected at most " << kMaxCells
                     << " cells");
    cells_.assign(static_cast<size_t>(layers) * rows * cols, fill);
  }

  int layers() const { return layers_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return static_cast<int>(cells_.size()); }

  bool Contains(Cell3 c) const {
    return c.layer >= 0 && c.layer < layers_ && c.row >= 0 && c.row < rows_ &&
           c.col >= 0 && c.col < cols_;
  }
  int Index(Cell3 c) const { return (c.layer * rows_ + c.row) * cols_ + c.col; }
  Cell3 CellOf(int index) const {
    return {index / (rows_ * cols_), index / cols_ % rows_, index % cols_};
  }

  const T& operator[](int index) const { return cells_[index]; }
  T& operator[](int index) { return cells_[index]; }
  const T& at(Cell3 c) const { return cells_[Index(c)]; }
  T& at(Cell3 c) { return cells_[Index(c)]; }

  friend bool operator==(const Grid3& a, const Grid3& b) {
    return a.layers_ == b.layers_ && a.rows_ == b.rows_ && a.cols_ == b.cols_ &&
           a.cells_ == b.cells_;
  }

 private:
  int layers_ = 0;
  int rows_ = 0;
  int cols_ = 0;
  std::vector<T> cells_;
};

// A step to a neighbouring cell: each component -1, 0 or 1, not all 0.
struct Move3 {
  int dl = 0, dr = 0, dc = 0;
  int axes() const { return (dl != 0) + (dr != 0) + (dc != 0); }
  double cost() const;  // its length in cells: 1, sqrt(2) or sqrt(3)
  Cell3 From(Cell3 c) const { return {c.layer + dl, c.row + dr, c.col + dc}; }
};

// The 6 face moves (6-connected), or those then the 12 edge and 8 corner
// diagonals (26-connected).
const std::vector<Move3>& Moves3(bool with_diagonals);

// Whether move `m` from `from` keeps to free cells: the cell it reaches and
// every other cell of its bounding box (each component kept or zeroed), so
// that no edge or corner is cut. `is_free(Cell3)` says whether a cell is on
// the grid and free.
template <class IsFree>
bool MoveIsClear(Cell3 from, const Move3& m, IsFree&& is_free) {
  for (int kept = 1; kept < 8; ++kept) {
    const Cell3 c{from.layer + (kept & 1 ? m.dl : 0),
                  from.row + (kept & 2 ? m.dr : 0),
                  from.col + (kept & 4 ? m.dc : 0)};
    if (!is_free(c)) return false;
  }
  return true;
}

}  // namespace volohm::core
