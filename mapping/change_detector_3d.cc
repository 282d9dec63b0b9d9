#include "mapping/change_detector_3d.h"

namespace volohm::mapping {
namespace {

core::Grid3<char> NumberingOf(const CellFrame3d& frame) {
  frame.Validate();
  return core::Grid3<char>(frame.layers, frame.rows, frame.cols, 0);
}

}  // namespace

ChangeDetector3d::ChangeDetector3d(const CellFrame3d& frame,
                                   const ChangeDetectorOptions& options)
    : frame_(frame), grid_(NumberingOf(frame)), logic_(grid_.size(), options) {}

void ChangeDetector3d::Forget(const std::vector<core::Cell3>& cells) {
  for (const core::Cell3& cell : cells) {
    if (grid_.Contains(cell)) logic_.Forget(grid_.Index(cell));
  }
}

std::optional<OmEvent3d> ChangeDetector3d::Observe(const WorldModel& model,
                                                   const VoxelChanges& changes,
                                                   double time) {
  const double resolution = model.resolution();
  logic_.AddChanges(changes, resolution,
                    [&](const Eigen::Vector3d& v) -> std::optional<int> {
                      const std::optional<core::Cell3> cell = frame_.CellAt(v);
                      if (!cell) return std::nullopt;
                      return grid_.Index(*cell);
                    });
  // A cube stops just short of the next, so that a voxel on a face counts
  // once.
  const double s = frame_.cell_size, edge = 1e-6;
  const auto measure = [&](int index, CellState current) {
    const Eigen::Vector3d corner =
        frame_.Centre(grid_.CellOf(index)) - Eigen::Vector3d::Constant(s / 2);
    return logic_.Classify(
        model.CountVoxels(corner + Eigen::Vector3d::Constant(edge),
                          corner + Eigen::Vector3d::Constant(s - edge)),
        current);
  };
  const double side = s / resolution;
  OmEvent3d event;
  for (const auto& [index, blocked] :
       logic_.Decide(measure, side, event.voxels)) {
    event.cells.push_back({grid_.CellOf(index), blocked});
  }
  if (event.cells.empty()) return std::nullopt;
  event.detected_time = time;
  event.true_change_time = true_change_time_;
  return event;
}

}  // namespace volohm::mapping
