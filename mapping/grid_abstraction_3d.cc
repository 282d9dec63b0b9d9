#include "mapping/grid_abstraction_3d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace volohm::mapping {
namespace {

// The voxel index holding coordinate `x` ([i, i + 1) times the resolution),
// in double: the sample box's bounds, which also take in the centre's voxel
// as OctoMap places it (VoxelIndexOf, in float), so the two cannot disagree
// about what the box holds.
int VoxelOf(double x, double resolution) {
  return static_cast<int>(std::floor(x * (1.0 / resolution)));
}

}  // namespace

void GridAbstraction3dOptions::Validate() const {
  frame.Validate();
  VOLOHM_THROW_UNLESS(std::isfinite(drone_radius) && drone_radius >= 0 &&
                          drone_radius < frame.cell_size,
                      "drone_radius = " << drone_radius
                                        << " m is invalid; expected 0 <= it < "
                                           "the cell size "
                                        << frame.cell_size << " m");
}

GridAbstraction3d::GridAbstraction3d(const WorldModel& model,
                                     const GridAbstraction3dOptions& options)
    : options_(options) {
  options_.Validate();
  const CellFrame3d& f = options_.frame;
  cells_ =
      core::Grid3<CellState>(f.layers, f.rows, f.cols, CellState::kUnknown);
  stamps_.assign(cells_.size(), 0);
  for (int i = 0; i < cells_.size(); ++i) {
    cells_[i] = Judge(model, cells_.CellOf(i));
  }
}

CellState GridAbstraction3d::Judge(const WorldModel& model,
                                   core::Cell3 cell) const {
  const double res = model.resolution(), r = options_.drone_radius;
  const Eigen::Vector3d c = options_.frame.Centre(cell);
  const std::optional<Eigen::Vector3i> centre = model.VoxelIndexOf(c);
  if (!centre) return CellState::kUnknown;  // beyond the octree's reach
  Eigen::Vector3i lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = std::min(VoxelOf(c[axis] - r, res), (*centre)[axis]);
    hi[axis] = std::max(VoxelOf(c[axis] + r, res), (*centre)[axis]);
  }
  const auto in_sample = [&](int i, int j, int k) {
    const Eigen::Vector3d v =
        (Eigen::Vector3d(i, j, k).array() + 0.5).matrix() * res;
    return (v - c).squaredNorm() <= r * r ||
           Eigen::Vector3i(i, j, k) == *centre;
  };
  long sample = 0;
  for (int i = lo.x(); i <= hi.x(); ++i) {
    for (int j = lo.y(); j <= hi.y(); ++j) {
      for (int k = lo.z(); k <= hi.z(); ++k) sample += in_sample(i, j, k);
    }
  }
  long known_free = 0;
  bool occupied = false;
  model.ForEachKnownBlock(
      lo, hi, [&](const Eigen::Vector3i& first, int n, bool block_occupied) {
        if (occupied) return;
        const Eigen::Vector3i a = first.cwiseMax(lo);
        const Eigen::Vector3i b =
            (first + Eigen::Vector3i::Constant(n - 1)).cwiseMin(hi);
        for (int i = a.x(); i <= b.x(); ++i) {
          for (int j = a.y(); j <= b.y(); ++j) {
            for (int k = a.z(); k <= b.z(); ++k) {
              if (!in_sample(i, j, k)) continue;
              if (block_occupied) {
                occupied = true;
                return;
              }
              ++known_free;
            }
          }
        }
      });
  if (occupied) return CellState::kBlocked;
  return 2 * known_free >= sample ? CellState::kFree : CellState::kUnknown;
}

std::vector<core::Cell3> GridAbstraction3d::Update(
    const WorldModel& model, const VoxelChanges& changes) {
  if (stamp_ == std::numeric_limits<int>::max()) {
    std::fill(stamps_.begin(), stamps_.end(), 0);
    stamp_ = 0;
  }
  ++stamp_;
  cells_recomputed_ = 0;
  std::vector<core::Cell3> changed;
  const CellFrame3d& f = options_.frame;
  // A voxel lies in the samples of cells whose centres are within the radius
  // of it, or within half a voxel (the cell it centres): reach covers both.
  const double reach = options_.drone_radius + model.resolution();
  const auto visit = [&](const Eigen::Vector3d& voxel) {
    int first[3], last[3];
    const int size[3] = {f.cols, f.rows, f.layers};
    for (int axis = 0; axis < 3; ++axis) {
      const double at = (voxel[axis] - f.origin[axis]) / f.cell_size - 0.5;
      first[axis] =
          std::max(0, static_cast<int>(std::ceil(at - reach / f.cell_size)));
      last[axis] =
          std::min(size[axis] - 1,
                   static_cast<int>(std::floor(at + reach / f.cell_size)));
    }
    for (int l = first[2]; l <= last[2]; ++l) {
      for (int r = first[1]; r <= last[1]; ++r) {
        for (int c = first[0]; c <= last[0]; ++c) {
          const core::Cell3 cell{l, r, c};
          const int index = cells_.Index(cell);
          if (stamps_[index] == stamp_) continue;
          stamps_[index] = stamp_;
          ++cells_recomputed_;
          const CellState state = Judge(model, cell);
          if (state != cells_[index]) {
            cells_[index] = state;
            changed.push_back(cell);
          }
        }
      }
    }
  };
  for (const auto* list : {&changes.occupied, &changes.freed,
                           &changes.discovered, &changes.newly_free}) {
    for (const Eigen::Vector3d& voxel : *list) visit(voxel);
  }
  return changed;
}

}  // namespace volohm::mapping
