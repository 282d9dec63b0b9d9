// The cells of flight: a box of cubes of one size over the world, in layers
// (z) of rows (y) and columns (x), the 3D counterpart of CellFrame.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/grid3.h"

namespace volohm::mapping {

struct CellFrame3d {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // cell (0, 0, 0)'s corner
  double cell_size = 1.0;                            // metres, > 0
  int layers = 1;
  int rows = 1;
  int cols = 1;
  void Validate() const;

  // The cell holding `point` (a point on a face belongs to the cell above
  // it), or none outside the frame.
  std::optional<core::Cell3> CellAt(const Eigen::Vector3d& point) const;
  Eigen::Vector3d Centre(core::Cell3 cell) const;
  // Metres along x, y and z; the far corner is origin + Size().
  Eigen::Vector3d Size() const {
    return Eigen::Vector3d(cols, rows, layers) * cell_size;
  }
};

}  // namespace volohm::mapping
