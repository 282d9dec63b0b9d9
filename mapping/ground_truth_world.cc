#include "mapping/ground_truth_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "mapping/internal/box_grid.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

void GridWorldOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(cell_size) && cell_size > 0,
      "cell_size = " << cell_size << " is invalid; expected metres > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(obstacle_height) && obstacle_height > 0,
      "obstacle_height = " << obstacle_height
                           << " is invalid; expected metres > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(floor_z),
      "floor_z = " << floor_z << " is invalid; expected finite metres");
}

Box CellBox(core::Cell cell, const GridWorldOptions& o) {
  return {Eigen::Vector3d(cell.col * o.cell_size, cell.row * o.cell_size,
                          o.floor_z),
          Eigen::Vector3d((cell.col + 1) * o.cell_size,
                          (cell.row + 1) * o.cell_size,
                          o.floor_z + o.obstacle_height)};
}

GroundTruthWorld GroundTruthWorld::FromGrid(const core::Grid<uint8_t>& blocked,
                                            const GridWorldOptions& options) {
  options.Validate();
  GroundTruthWorld world;
  world.SetFloor(options.floor_z);
  for (int r = 0; r < blocked.rows(); ++r) {
    int c = 0;
    while (c < blocked.cols()) {
      if (!blocked.at({r, c})) {
        ++c;
        continue;
      }
      const int first = c;
      while (c < blocked.cols() && blocked.at({r, c})) ++c;
      Box box = CellBox({r, first}, options);
      box.max.x() = c * options.cell_size;
      world.AddBox(box);
    }
  }
  return world;
}

GroundTruthWorld::GroundTruthWorld()
    : grid_(std::make_unique<internal::BoxGrid>()) {}
GroundTruthWorld::~GroundTruthWorld() = default;
GroundTruthWorld::GroundTruthWorld(const GroundTruthWorld& other)
    : boxes_(other.boxes_),
      grid_(std::make_unique<internal::BoxGrid>(*other.grid_)),
      floor_z_(other.floor_z_),
      octree_(other.octree_),
      goal_(other.goal_),
      pending_(other.pending_) {}
GroundTruthWorld& GroundTruthWorld::operator=(const GroundTruthWorld& other) {
  if (this != &other) *this = GroundTruthWorld(other);
  return *this;
}
GroundTruthWorld::GroundTruthWorld(GroundTruthWorld&&) noexcept = default;
GroundTruthWorld& GroundTruthWorld::operator=(GroundTruthWorld&&) noexcept =
    default;

int GroundTruthWorld::AddBox(const Box& box) {
  VOLOHM_THROW_UNLESS(
      box.min.allFinite() && box.max.allFinite() &&
          (box.min.array() < box.max.array()).all(),
      "box [" << box.min.transpose() << "] to [" << box.max.transpose()
              << "] is invalid; expected finite corners, min < max on every "
                 "axis");
  boxes_.push_back({box, true});
  const int id = static_cast<int>(boxes_.size()) - 1;
  grid_->Add(id, box.min.head<2>(), box.max.head<2>());
  return id;
}

void GroundTruthWorld::RemoveBox(int id) {
  VOLOHM_THROW_UNLESS(
      id >= 0 && id < static_cast<int>(boxes_.size()) && boxes_[id].present,
      "box " << id << " does not exist; expected the id of a present box");
  boxes_[id].present = false;
}

int GroundTruthWorld::num_boxes() const {
  return static_cast<int>(std::count_if(
      boxes_.begin(), boxes_.end(), [](const Entry& e) { return e.present; }));
}

std::optional<double> RayBoxEntry(const Box& box, const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& direction,
                                  double max_range) {
  // The entry distance is the largest of the per-axis entries.
  double t_near = 0, t_far = max_range;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = direction[axis];
    if (std::fabs(d) < 1e-15) {
      if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) {
        return std::nullopt;
      }
      continue;
    }
    double t0 = (box.min[axis] - origin[axis]) / d;
    double t1 = (box.max[axis] - origin[axis]) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::nullopt;
  }
  return t_near;
}

std::optional<double> GroundTruthWorld::CastRay(
    const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
    double max_range) const {
  double best = std::numeric_limits<double>::infinity();
  grid_->Along(origin, direction, max_range,
               [&](const std::vector<int>& ids, double t_exit) {
                 for (const int id : ids) {
                   if (!boxes_[id].present) continue;
                   if (const auto t = RayBoxEntry(boxes_[id].box, origin,
                                                  direction, max_range)) {
                     best = std::min(best, *t);
                   }
                 }
                 return best <= t_exit;  // no box beyond is entered sooner
               });
  if (floor_z_ && direction.z() < -1e-15) {
    const double t = (*floor_z_ - origin.z()) / direction.z();
    if (t >= 0) best = std::min(best, t);
  }
  if (octree_) {
    if (const auto hit =
            octree_->CastRay(origin, direction, std::min(best, max_range))) {
      best = std::min(best, *hit);
    }
  }
  if (best <= max_range) return best;
  return std::nullopt;
}

bool GroundTruthWorld::Occupied(const Eigen::Vector3d& point) const {
  return std::any_of(boxes_.begin(), boxes_.end(), [&](const Entry& e) {
    return e.present && e.box.Contains(point);
  });
}

namespace {

// Distance in the plane from `p` to the rectangle [lo, hi].
double DistanceToRectangle(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                           const Eigen::Vector2d& hi) {
  const Eigen::Vector2d outside =
      (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector2d::Zero());
  return outside.norm();
}

}  // namespace

bool GroundTruthWorld::Collides(const Eigen::Vector2d& xy, double radius,
                                double z_min, double z_max) const {
  bool hit = false;
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(radius);
  grid_->Overlapping(xy - reach, xy + reach, [&](int id) {
    const Entry& e = boxes_[id];
    if (hit || !e.present || e.box.max.z() < z_min || e.box.min.z() > z_max) {
      return;
    }
    hit = DistanceToRectangle(xy, e.box.min.head<2>(), e.box.max.head<2>()) <
          radius;
  });
  if (hit || !octree_) return hit;
  const Eigen::Vector3d lo(xy.x() - radius, xy.y() - radius, z_min);
  const Eigen::Vector3d hi(xy.x() + radius, xy.y() + radius, z_max);
  octree_->ForEachLeaf(
      lo, hi, [&](const Eigen::Vector3d& centre, double size, bool occupied) {
        if (!occupied || hit) return;
        const Eigen::Vector2d half = Eigen::Vector2d::Constant(size / 2);
        hit = DistanceToRectangle(xy, centre.head<2>() - half,
                                  centre.head<2>() + half) < radius;
      });
  return hit;
}

bool GroundTruthWorld::CollidesSphere(const Eigen::Vector3d& centre,
                                      double radius) const {
  // Distance from the centre to the cube or box [lo, hi].
  const auto distance = [&](const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
    return (lo - centre)
        .cwiseMax(centre - hi)
        .cwiseMax(Eigen::Vector3d::Zero())
        .norm();
  };
  if (floor_z_ && centre.z() - radius < *floor_z_) return true;
  bool hit = false;
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(radius);
  grid_->Overlapping(centre.head<2>() - reach, centre.head<2>() + reach,
                     [&](int id) {
                       const Entry& e = boxes_[id];
                       if (!hit && e.present) {
                         hit = distance(e.box.min, e.box.max) < radius;
                       }
                     });
  if (hit || !octree_) return hit;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
  octree_->ForEachLeaf(
      centre - r, centre + r,
      [&](const Eigen::Vector3d& c, double size, bool occupied) {
        if (!occupied || hit) return;
        const Eigen::Vector3d half = Eigen::Vector3d::Constant(size / 2);
        hit = distance(c - half, c + half) < radius;
      });
  return hit;
}

core::Grid<uint8_t> GroundTruthWorld::CollisionGrid(
    const Eigen::Vector2d& origin, double h, int rows, int cols, double radius,
    double z_min, double z_max) const {
  core::Grid<uint8_t> grid(rows, cols, 0);
  // Marks the cells whose centres lie within `radius` of the rectangle.
  const auto draw = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    const auto first = [&](double v, double o) {
      return std::max(0, static_cast<int>(std::floor((v - radius - o) / h)));
    };
    const auto last = [&](double v, double o, int n) {
      return std::min(n - 1,
                      static_cast<int>(std::floor((v + radius - o) / h)));
    };
    for (int r = first(lo.y(), origin.y()); r <= last(hi.y(), origin.y(), rows);
         ++r) {
      for (int c = first(lo.x(), origin.x());
           c <= last(hi.x(), origin.x(), cols); ++c) {
        const Eigen::Vector2d centre =
            origin + Eigen::Vector2d(c + 0.5, r + 0.5) * h;
        // A centre inside the obstacle collides whatever the radius.
        const double d = DistanceToRectangle(centre, lo, hi);
        if (d < radius || d == 0) grid.at({r, c}) = 1;
      }
    }
  };
  for (const Entry& e : boxes_) {
    if (!e.present || e.box.max.z() < z_min || e.box.min.z() > z_max) continue;
    draw(e.box.min.head<2>(), e.box.max.head<2>());
  }
  if (octree_) {
    const Eigen::Vector3d lo(origin.x() - radius, origin.y() - radius, z_min);
    const Eigen::Vector3d hi(origin.x() + cols * h + radius,
                             origin.y() + rows * h + radius, z_max);
    octree_->ForEachLeaf(
        lo, hi, [&](const Eigen::Vector3d& centre, double size, bool occupied) {
          if (!occupied) return;
          const Eigen::Vector2d half = Eigen::Vector2d::Constant(size / 2);
          draw(centre.head<2>() - half, centre.head<2>() + half);
        });
  }
  return grid;
}

void GroundTruthWorld::Schedule(const WorldChange& change) {
  VOLOHM_THROW_UNLESS(
      std::isfinite(change.time),
      "change time " << change.time << " is invalid; expected finite seconds");
  const auto at = std::upper_bound(
      pending_.begin(), pending_.end(), change.time,
      [](double t, const WorldChange& c) { return t < c.time; });
  pending_.insert(at, change);
}

std::vector<WorldChange> GroundTruthWorld::AdvanceTo(double time) {
  std::vector<WorldChange> applied;
  size_t i = 0;
  for (; i < pending_.size() && pending_[i].time <= time; ++i) {
    WorldChange change = pending_[i];
    switch (change.kind) {
      case WorldChange::Kind::kAddBox:
        change.box_id = AddBox(change.box);
        break;
      case WorldChange::Kind::kRemoveBox:
        RemoveBox(change.box_id);
        break;
      case WorldChange::Kind::kMoveGoal:
        SetGoal(change.goal);
        break;
    }
    applied.push_back(change);
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(i));
  return applied;
}

}  // namespace volohm::mapping
