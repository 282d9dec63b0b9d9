#include "mapping/change_detector.h"

#include <algorithm>

#include "core/check.h"

namespace volohm::mapping {

void CellFrame::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(cell_size) && cell_size > 0,
      "cell_size = " << cell_size << " is invalid; expected metres > 0");
  VOLOHM_THROW_UNLESS(rows > 0 && cols > 0, "cell grid "
                                                << rows << "x" << cols
                                                << " is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(z_min < z_max,
                      "height band [" << z_min << ", " << z_max
                                      << "] is empty; expected z_min < z_max");
}

std::optional<core::Cell> CellFrame::CellAt(double x, double y) const {
  const int col = static_cast<int>(std::floor((x - origin_x) / cell_size));
  const int row = static_cast<int>(std::floor((y - origin_y) / cell_size));
  if (row < 0 || row >= rows || col < 0 || col >= cols) return std::nullopt;
  return core::Cell{row, col};
}

bool OmEvent::Intersects(const std::vector<core::Cell>& route) const {
  return std::any_of(cells.begin(), cells.end(), [&](const CellChange& c) {
    return std::find(route.begin(), route.end(), c.cell) != route.end();
  });
}

bool OmEvent::IntersectsPath(const std::vector<Eigen::Vector2d>& path,
                             const CellFrame& frame) const {
  std::vector<core::Cell> route;
  const auto add = [&](const Eigen::Vector2d& p) {
    if (const auto cell = frame.CellAt(p.x(), p.y())) route.push_back(*cell);
  };
  for (size_t i = 0; i < path.size(); ++i) {
    add(path[i]);
    if (i + 1 == path.size()) break;
    const double length = (path[i + 1] - path[i]).norm();
    const int steps =
        static_cast<int>(std::ceil(length / (frame.cell_size / 4)));
    for (int k = 1; k < steps; ++k)
      add(path[i] + (path[i + 1] - path[i]) * k / steps);
  }
  return Intersects(route);
}

namespace {

core::Grid<char> NumberingOf(const CellFrame& frame) {
  frame.Validate();
  return core::Grid<char>(frame.rows, frame.cols, 0);
}

}  // namespace

ChangeDetector::ChangeDetector(const CellFrame& frame,
                               const ChangeDetectorOptions& options)
    : frame_(frame), grid_(NumberingOf(frame)), logic_(grid_.size(), options) {}

CellChangeLogic::Measurement ChangeDetector::Measure(const WorldModel& model,
                                                     core::Cell cell,
                                                     CellState current) const {
  // The footprint stops just short of the next cell, so that a voxel on a
  // boundary counts once.
  const double s = frame_.cell_size, edge = 1e-6;
  const Eigen::Vector3d lo(frame_.origin_x + cell.col * s + edge,
                           frame_.origin_y + cell.row * s + edge, frame_.z_min);
  const Eigen::Vector3d hi(frame_.origin_x + (cell.col + 1) * s - edge,
                           frame_.origin_y + (cell.row + 1) * s - edge,
                           frame_.z_max);
  return logic_.Classify(model.CountVoxels(lo, hi), current);
}

void ChangeDetector::Forget(const std::vector<core::Cell>& cells) {
  for (const core::Cell& cell : cells) {
    if (grid_.Contains(cell)) logic_.Forget(grid_.Index(cell));
  }
}

std::optional<OmEvent> ChangeDetector::Observe(const WorldModel& model,
                                               const VoxelChanges& changes,
                                               double time) {
  // The cells under a voxel of the height band that changed, with the
  // voxels that turned occupied or free as evidence; cells that only learnt
  // something new are looked at too.
  const double resolution = model.resolution();
  logic_.AddChanges(changes, resolution,
                    [&](const Eigen::Vector3d& v) -> std::optional<int> {
                      if (v.z() < frame_.z_min || v.z() > frame_.z_max) {
                        return std::nullopt;
                      }
                      const auto cell = frame_.CellAt(v.x(), v.y());
                      if (!cell) return std::nullopt;
                      return grid_.Index(*cell);
                    });
  const double side = frame_.cell_size / resolution;
  OmEvent event;
  const auto confirmed = logic_.Decide(
      [&](int index, CellState current) {
        return Measure(model, grid_.CellOf(index), current);
      },
      side, event.voxels);
  for (const auto& [index, blocked] : confirmed) {
    event.cells.push_back({grid_.CellOf(index), blocked});
  }
  if (event.cells.empty()) return std::nullopt;
  event.detected_time = time;
  event.true_change_time = true_change_time_;
  return event;
}

}  // namespace volohm::mapping
