#include "mapping/cell_frame_3d.h"

#include <cmath>

#include "core/check.h"

namespace volohm::mapping {

void CellFrame3d::Validate() const {
  VOLOHM_THROW_UNLESS(origin.allFinite(), "frame origin ["
                                              << origin.transpose()
                                              << "] is invalid; expected "
                                                 "finite metres");
  VOLOHM_THROW_UNLESS(
      std::isfinite(cell_size) && cell_size > 0,
      "cell_size = " << cell_size << " is invalid; expected metres > 0");
  VOLOHM_THROW_UNLESS(
      layers > 0 && rows > 0 && cols > 0 &&
          static_cast<long long>(layers) * rows * cols <=
              core::Grid3<char>::kMaxCells,
      "cell grid " << layers << "x" << rows << "x" << cols
                   << " is invalid; expected layers, rows and cols > 0 and at "
                      "most "
                   << core::Grid3<char>::kMaxCells << " cells");
}

std::optional<core::Cell3> CellFrame3d::CellAt(
    const Eigen::Vector3d& point) const {
  const Eigen::Vector3d at = (point - origin) / cell_size;
  if (!at.allFinite()) return std::nullopt;
  const double col = std::floor(at.x()), row = std::floor(at.y()),
               layer = std::floor(at.z());
  if (col < 0 || col >= cols || row < 0 || row >= rows || layer < 0 ||
      layer >= layers) {
    return std::nullopt;
  }
  return core::Cell3{static_cast<int>(layer), static_cast<int>(row),
                     static_cast<int>(col)};
}

Eigen::Vector3d CellFrame3d::Centre(core::Cell3 cell) const {
  return origin + cell_size * Eigen::Vector3d(cell.col + 0.5, cell.row + 0.5,
                                              cell.layer + 0.5);
}

}  // namespace volohm::mapping
