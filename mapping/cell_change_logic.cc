#include "mapping/cell_change_logic.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace volohm::mapping {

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

namespace {

// A voxel's key for evidence sets, from its centre: 21 bits per axis (OctoMap's
// keys are 16 bits, so every voxel fits).
uint64_t EvidenceKey(const Eigen::Vector3d& centre, double resolution) {
  const auto axis = [&](double v) {
    return static_cast<uint64_t>(std::llround(v / resolution - 0.5) +
                                 (1 << 20)) &
           ((uint64_t{1} << 21) - 1);
  };
  return axis(centre.x()) << 42 | axis(centre.y()) << 21 | axis(centre.z());
}

}  // namespace

CellChangeLogic::CellChangeLogic(int cells,
                                 const ChangeDetectorOptions& options)
    : options_(options),
      reported_(cells, CellState::kUnknown),
      known_since_(cells, 0),
      free_seen_(cells, 0) {
  options_.Validate();
}

void CellChangeLogic::AddChanges(
    const VoxelChanges& changes, double resolution,
    const std::function<std::optional<int>(const Eigen::Vector3d&)>& cell_of) {
  const auto touch = [&](const std::vector<Eigen::Vector3d>& voxels,
                         VoxelSets* evidence) {
    for (const Eigen::Vector3d& v : voxels) {
      const std::optional<int> index = cell_of(v);
      if (!index) continue;
      touched_.insert(*index);
      if (evidence != nullptr) {
        (*evidence)[*index].insert(EvidenceKey(v, resolution));
      }
    }
  };
  touch(changes.occupied, &occupied_since_);
  touch(changes.freed, &freed_since_);
  touch(changes.discovered, nullptr);
  touch(changes.newly_free, nullptr);
}

CellChangeLogic::Measurement CellChangeLogic::Classify(
    const VoxelCounts& counts, CellState current) const {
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

void CellChangeLogic::Settle(int index, CellState state) {
  reported_[index] = state;
  if (state != CellState::kFree) free_seen_[index] = 0;
  occupied_since_.erase(index);
  freed_since_.erase(index);
  pending_.erase(index);
}

std::vector<std::pair<int, bool>> CellChangeLogic::Decide(
    const std::function<Measurement(int, CellState)>& measure,
    double side_voxels, int& voxels) {
  const double free_needed =
      options_.min_free_fraction * side_voxels * side_voxels;
  for (const auto& [index, p] : pending_) {
    if (!p.waiting) touched_.insert(index);
  }
  ++insertions_;
  std::vector<std::pair<int, bool>> confirmed;
  for (const int index : touched_) {
    const CellState before = reported_[index];
    const Measurement m = measure(index, before);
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
      confirmed.emplace_back(index, now == CellState::kBlocked);
      voxels += supporting;
      Settle(index, now);
    } else {
      p.waiting = true;  // until its voxels change again
    }
  }
  touched_.clear();
  return confirmed;
}

}  // namespace volohm::mapping
