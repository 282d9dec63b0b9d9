#include "mapping/change_detector.h"

#include <algorithm>
#include <set>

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

void ChangeDetectorOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      min_voxels >= 1,
      "min_voxels = " << min_voxels << " is invalid; expected >= 1");
  VOLOHM_THROW_UNLESS(
      max_free_voxels >= 0 && max_free_voxels < min_voxels,
      "max_free_voxels = " << max_free_voxels
                           << " is invalid; expected 0 <= it < min_voxels = "
                           << min_voxels);
  VOLOHM_THROW_UNLESS(min_changed_voxels >= 1,
                      "min_changed_voxels = " << min_changed_voxels
                                              << " is invalid; expected >= 1");
  VOLOHM_THROW_UNLESS(min_free_fraction >= 0 && min_free_fraction <= 1,
                      "min_free_fraction = " << min_free_fraction
                                             << " is invalid; expected a "
                                                "share in [0, 1]");
  VOLOHM_THROW_UNLESS(settle >= 0,
                      "settle = " << settle << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(
      persistence >= 1,
      "persistence = " << persistence << " is invalid; expected >= 1");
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

ChangeDetector::ChangeDetector(const CellFrame& frame,
                               const ChangeDetectorOptions& options)
    : frame_(frame), options_(options) {
  frame_.Validate();
  options_.Validate();
  reported_ =
      core::Grid<CellState>(frame_.rows, frame_.cols, CellState::kUnknown);
  known_since_ = core::Grid<long>(frame_.rows, frame_.cols, 0);
  free_seen_ = core::Grid<long>(frame_.rows, frame_.cols, 0);
}

ChangeDetector::Measurement ChangeDetector::Measure(const WorldModel& model,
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
  const VoxelCounts counts = model.CountVoxels(lo, hi);
  Measurement m;
  m.free_voxels = counts.free;
  if (counts.free + counts.occupied == 0) {
    m.state = CellState::kUnknown;
  } else if (counts.occupied >= options_.min_voxels ||
             (current == CellState::kBlocked &&
              counts.occupied > options_.max_free_voxels)) {
    m.state = CellState::kBlocked;
  } else {
    m.state = CellState::kFree;
  }
  return m;
}

void ChangeDetector::Settle(int index, CellState state) {
  reported_[index] = state;
  if (state != CellState::kFree) free_seen_[index] = 0;
  occupied_since_.erase(index);
  freed_since_.erase(index);
  pending_.erase(index);
}

void ChangeDetector::Forget(const std::vector<core::Cell>& cells) {
  for (const core::Cell& cell : cells) {
    if (reported_.Contains(cell))
      Settle(reported_.Index(cell), CellState::kUnknown);
  }
}

uint64_t ChangeDetector::VoxelKey(const Eigen::Vector3d& centre,
                                  double resolution) {
  // 21 bits per axis: OctoMap's keys are 16 bits, so every voxel fits.
  const auto axis = [&](double v) {
    return static_cast<uint64_t>(std::llround(v / resolution - 0.5) +
                                 (1 << 20)) &
           ((uint64_t{1} << 21) - 1);
  };
  return axis(centre.x()) << 42 | axis(centre.y()) << 21 | axis(centre.z());
}

std::optional<OmEvent> ChangeDetector::Observe(const WorldModel& model,
                                               const VoxelChanges& changes,
                                               double time) {
  // The cells under a voxel of the height band that changed, and per cell
  // the distinct voxels that turned occupied, and free, since its state was
  // set: a voxel that flickers with range noise counts once, however often
  // it flips. Cells that only learnt something new are looked at too.
  const double resolution = model.resolution();
  std::set<int> touched;
  const auto touch = [&](const std::vector<Eigen::Vector3d>& voxels,
                         VoxelSets* evidence) {
    for (const auto& v : voxels) {
      if (v.z() < frame_.z_min || v.z() > frame_.z_max) continue;
      const auto cell = frame_.CellAt(v.x(), v.y());
      if (!cell) continue;
      const int index = reported_.Index(*cell);
      touched.insert(index);
      if (evidence != nullptr)
        (*evidence)[index].insert(VoxelKey(v, resolution));
    }
  };
  touch(changes.occupied, &occupied_since_);
  touch(changes.freed, &freed_since_);
  touch(changes.discovered, nullptr);
  touch(changes.newly_free, nullptr);
  for (const auto& [index, p] : pending_) {
    if (!p.waiting) touched.insert(index);
  }

  ++insertions_;
  const double side = frame_.cell_size / resolution;
  const double free_needed = options_.min_free_fraction * side * side;
  OmEvent event;
  for (const int index : touched) {
    const CellState before = reported_[index];
    const Measurement m = Measure(model, reported_.CellOf(index), before);
    const CellState now = m.state;
    if (now == CellState::kFree) {
      free_seen_[index] = std::max(free_seen_[index], m.free_voxels);
    }
    const auto pending = pending_.find(index);
    if (now == before || now == CellState::kUnknown) {
      if (pending != pending_.end()) pending_.erase(pending);
      continue;
    }
    const VoxelSets& evidence =
        now == CellState::kBlocked ? occupied_since_ : freed_since_;
    const auto found = evidence.find(index);
    const int supporting =
        found == evidence.end() ? 0 : static_cast<int>(found->second.size());
    if (before == CellState::kUnknown) known_since_[index] = insertions_;
    const bool settled = insertions_ - known_since_[index] >= options_.settle;
    const bool face_seen_late = before == CellState::kFree &&
                                now == CellState::kBlocked &&
                                free_seen_[index] < free_needed;
    if (before == CellState::kUnknown || !settled || face_seen_late) {
      Settle(index, now);  // learning the map, not a change of it
      continue;
    }
    if (pending == pending_.end() || pending->second.state != now) {
      pending_[index] = {now, 0};
    }
    Pending& p = pending_[index];
    p.streak += 1;
    if (p.streak < options_.persistence) continue;
    if (supporting >= options_.min_changed_voxels) {
      event.cells.push_back(
          {reported_.CellOf(index), now == CellState::kBlocked});
      event.voxels += supporting;
      Settle(index, now);
    } else {
      p.waiting = true;  // until its voxels change again
    }
  }
  if (event.cells.empty()) return std::nullopt;
  event.detected_time = time;
  event.true_change_time = true_change_time_;
  return event;
}

}  // namespace volohm::mapping
