#include "mapping/grid_abstraction.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/check.h"

namespace volohm::mapping {

void GridAbstractionOptions::Validate() const {
  frame.Validate();
  VOLOHM_THROW_UNLESS(
      std::isfinite(robot_radius) && robot_radius >= 0,
      "robot_radius = " << robot_radius << " is invalid; expected metres >= 0");
}

GridAbstraction::GridAbstraction(const WorldModel& model,
                                 const GridAbstractionOptions& options)
    : options_(options), column_size_(model.resolution()) {
  options_.Validate();
  const CellFrame& f = options_.frame;
  const int rows =
      static_cast<int>(std::ceil(f.rows * f.cell_size / column_size_ - 1e-9));
  const int cols =
      static_cast<int>(std::ceil(f.cols * f.cell_size / column_size_ - 1e-9));
  projection_ = core::Grid<CellState>(rows, cols, CellState::kUnknown);
  // One pass over the leaves in the band; a pruned leaf covers several columns.
  const Eigen::Vector3d lo(f.origin_x, f.origin_y, f.z_min);
  const Eigen::Vector3d hi(f.origin_x + cols * column_size_,
                           f.origin_y + rows * column_size_, f.z_max);
  model.ForEachLeaf(
      lo, hi, [&](const Eigen::Vector3d& center, double size, bool occupied) {
        // The columns whose centres lie in the leaf's cube. Leaf centres come
        // from floats, so they are off by ~1e-6 columns: rounding at half a
        // column absorbs that.
        const auto first = [&](double lo, double origin) {
          return static_cast<int>(
              std::ceil((lo - origin) / column_size_ - 0.5));
        };
        const auto last = [&](double hi, double origin) {
          return static_cast<int>(
              std::floor((hi - origin) / column_size_ - 0.5));
        };
        const int c0 = std::max(0, first(center.x() - size / 2, f.origin_x));
        const int c1 =
            std::min(cols - 1, last(center.x() + size / 2, f.origin_x));
        const int r0 = std::max(0, first(center.y() - size / 2, f.origin_y));
        const int r1 =
            std::min(rows - 1, last(center.y() + size / 2, f.origin_y));
        for (int r = r0; r <= r1; ++r) {
          for (int c = c0; c <= c1; ++c) {
            CellState& s = projection_.at({r, c});
            if (occupied) {
              s = CellState::kBlocked;
            } else if (s == CellState::kUnknown) {
              s = CellState::kFree;
            }
          }
        }
      });
  cells_ = core::Grid<CellState>(f.rows, f.cols, CellState::kUnknown);
  for (int i = 0; i < cells_.size(); ++i) cells_[i] = Coarsen(cells_.CellOf(i));
}

CellState GridAbstraction::ProjectColumn(const WorldModel& model, int row,
                                         int col) const {
  const CellFrame& f = options_.frame;
  const double x = f.origin_x + (col + 0.5) * column_size_;
  const double y = f.origin_y + (row + 0.5) * column_size_;
  const VoxelCounts counts =
      model.CountVoxels({x, y, f.z_min}, {x, y, f.z_max});
  if (counts.occupied > 0) return CellState::kBlocked;
  return counts.free > 0 ? CellState::kFree : CellState::kUnknown;
}

void GridAbstraction::ColumnRange(core::Cell cell, double pad, int& r0, int& r1,
                                  int& c0, int& c1) const {
  const double s = options_.frame.cell_size;
  const auto index = [&](double metres) {
    return static_cast<int>(std::floor(metres / column_size_ + 1e-9));
  };
  c0 = std::max(0, index(cell.col * s - pad));
  c1 = std::min(projection_.cols() - 1, index((cell.col + 1) * s + pad - 1e-9));
  r0 = std::max(0, index(cell.row * s - pad));
  r1 = std::min(projection_.rows() - 1, index((cell.row + 1) * s + pad - 1e-9));
}

bool GridAbstraction::IsBoundarySmear(int r, int c, int r0, int r1, int c0,
                                      int c1) const {
  const auto state = [&](int rr, int cc) {
    return projection_.Contains({rr, cc}) ? projection_.at({rr, cc})
                                          : CellState::kUnknown;
  };
  // (outward step, inward step) for each side of the footprint this column lies
  // on.
  const int sides[4][3] = {
      {c == c0, 0, -1}, {c == c1, 0, 1}, {r == r0, -1, 0}, {r == r1, 1, 0}};
  for (const auto& side : sides) {
    if (!side[0]) continue;
    const int dr = side[1], dc = side[2];
    if (state(r + dr, c + dc) == CellState::kBlocked &&
        state(r - dr, c - dc) != CellState::kUnknown) {
      return true;
    }
  }
  return false;
}

CellState GridAbstraction::Coarsen(core::Cell cell) const {
  const double s = options_.frame.cell_size, radius = options_.robot_radius;
  // The footprint's columns, then those within the radius of the centre.
  int r0, r1, c0, c1;
  ColumnRange(cell, 0.0, r0, r1, c0, c1);
  int known = 0, total = 0;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const CellState state = projection_.at({r, c});
      ++total;
      known += state != CellState::kUnknown;
      if (state == CellState::kBlocked &&
          !IsBoundarySmear(r, c, r0, r1, c0, c1)) {
        return CellState::kBlocked;
      }
    }
  }
  if (radius > 0) {
    const double cx = (cell.col + 0.5) * s, cy = (cell.row + 0.5) * s;
    int rr0, rr1, cc0, cc1;
    ColumnRange(cell, radius - s / 2 > 0 ? radius - s / 2 : 0.0, rr0, rr1, cc0,
                cc1);
    for (int r = rr0; r <= rr1; ++r) {
      for (int c = cc0; c <= cc1; ++c) {
        if (projection_.at({r, c}) != CellState::kBlocked) continue;
        const double dx = (c + 0.5) * column_size_ - cx,
                     dy = (r + 0.5) * column_size_ - cy;
        if (dx * dx + dy * dy <= radius * radius) return CellState::kBlocked;
      }
    }
  }
  return known > 0 && 2 * known >= total ? CellState::kFree
                                         : CellState::kUnknown;
}

std::vector<core::Cell> GridAbstraction::Update(const WorldModel& model,
                                                const VoxelChanges& changes) {
  const CellFrame& f = options_.frame;
  std::set<int> columns;
  const auto collect = [&](const std::vector<Eigen::Vector3d>& voxels) {
    for (const auto& v : voxels) {
      if (v.z() < f.z_min || v.z() > f.z_max) continue;
      const int c =
          static_cast<int>(std::floor((v.x() - f.origin_x) / column_size_));
      const int r =
          static_cast<int>(std::floor((v.y() - f.origin_y) / column_size_));
      if (projection_.Contains({r, c}))
        columns.insert(projection_.Index({r, c}));
    }
  };
  collect(changes.occupied);
  collect(changes.freed);
  collect(changes.discovered);
  collect(changes.newly_free);
  columns_recomputed_ = static_cast<int>(columns.size());
  std::set<int> reached;
  // A column can matter to its own cell, to the cells beside it (the smear test
  // looks one column across), and to cells whose centre lies within the robot
  // radius.
  const int reach = std::max(
      1, static_cast<int>(std::ceil(options_.robot_radius / f.cell_size)));
  for (const int index : columns) {
    const core::Cell column = projection_.CellOf(index);
    const CellState state = ProjectColumn(model, column.row, column.col);
    if (state == projection_[index]) continue;
    projection_[index] = state;
    const auto cell = f.CellAt(f.origin_x + (column.col + 0.5) * column_size_,
                               f.origin_y + (column.row + 0.5) * column_size_);
    if (!cell) continue;
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        const core::Cell n{cell->row + dr, cell->col + dc};
        if (cells_.Contains(n)) reached.insert(cells_.Index(n));
      }
    }
  }
  cells_recomputed_ = static_cast<int>(reached.size());
  std::vector<core::Cell> changed;
  for (const int index : reached) {
    const CellState state = Coarsen(cells_.CellOf(index));
    if (state == cells_[index]) continue;
    cells_[index] = state;
    changed.push_back(cells_.CellOf(index));
  }
  return changed;
}

}  // namespace volohm::mapping
