// The world as it really is, which the robot never reads directly: axis-aligned
// boxes and an optional floor plane, with changes scheduled at given times.
// Frame: metres, z up; a grid cell (row, col) of size s covers x in [col s,
// (col + 1) s) and y in [row s, (row + 1) s).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/grid.h"

namespace volohm::mapping {

class WorldModel;
namespace internal {
class BoxGrid;
}

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool Contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

// A vertical cylinder (a tree trunk, a pole): metres.
struct Cylinder {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
  double z_min = 0;
  double z_max = 0;
};

// Where the ray from `origin` along the unit `direction` enters `box` (0 when
// it starts inside), if it does within `max_range`: the slab test.
std::optional<double> RayBoxEntry(const Box& box, const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& direction,
                                  double max_range);

struct GridWorldOptions {
  double cell_size = 1.0;        // metres per grid cell, > 0
  double obstacle_height = 1.0;  // metres, > 0
  double floor_z = 0.0;  // the floor plane and the base of every obstacle
  void Validate() const;
};

// The box of grid cell (row, col) under `options`.
Box CellBox(core::Cell cell, const GridWorldOptions& options);

struct WorldChange {
  enum class Kind { kAddBox, kRemoveBox, kMoveGoal };
  double time = 0;  // seconds of simulated time
  Kind kind = Kind::kAddBox;
  Box box;          // kAddBox
  int box_id = -1;  // kRemoveBox; for kAddBox, the id once applied
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // kMoveGoal
};

class GroundTruthWorld {
 public:
  GroundTruthWorld();
  ~GroundTruthWorld();
  GroundTruthWorld(const GroundTruthWorld& other);
  GroundTruthWorld& operator=(const GroundTruthWorld& other);
  GroundTruthWorld(GroundTruthWorld&&) noexcept;
  GroundTruthWorld& operator=(GroundTruthWorld&&) noexcept;

  // One box per horizontal run of blocked cells in each row (fewer boxes, same
  // shape).
  static GroundTruthWorld FromGrid(const core::Grid<uint8_t>& blocked,
                                   const GridWorldOptions& options);

  // A scanned world as static geometry (an octree loaded from .bt/.ot, say);
  // boxes and scheduled changes come on top of it. Rays stop at its occupied
  // voxels.
  void SetStaticOctree(std::shared_ptr<const WorldModel> octree) {
    octree_ = std::move(octree);
  }

  int AddBox(const Box& box);  // returns the box's id
  void RemoveBox(int id);      // throws InputError for an unknown or removed id
  void SetFloor(std::optional<double> z) { floor_z_ = z; }
  void SetGoal(const Eigen::Vector2d& goal) { goal_ = goal; }
  const Eigen::Vector2d& goal() const { return goal_; }

  // Distance along the unit direction `direction` from `origin` to the nearest
  // surface within `max_range` (RayBoxEntry against the boxes the ray passes
  // near, the floor, and the static octree), or nothing.
  std::optional<double> CastRay(const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction,
                                double max_range) const;
  bool Occupied(const Eigen::Vector3d& point) const;  // boxes only

  // Whether a vertical cylinder of `radius` at `xy`, spanning [z_min, z_max],
  // touches a present box or an occupied voxel of the static octree: the
  // robot's true collision, which the executor counts.
  bool Collides(const Eigen::Vector2d& xy, double radius, double z_min,
                double z_max) const;

  // Whether a drone's sphere of `radius` at `centre` touches a present box, an
  // occupied voxel of the static octree, or the floor: its true collision.
  bool CollidesSphere(const Eigen::Vector3d& centre, double radius) const;

  // Collides at the centre of every cell of a grid (or the centre lies in an
  // obstacle, for a radius of 0) whose cell (row, col)
  // covers x in [x0 + col h, x0 + (col + 1) h) and y in [y0 + row h, y0 +
  // (row + 1) h), `origin` = (x0, y0): 1 where it collides. Each obstacle is
  // drawn into the cells it reaches, so the cost grows with the obstacles'
  // area, not with the grid's.
  core::Grid<uint8_t> CollisionGrid(const Eigen::Vector2d& origin, double h,
                                    int rows, int cols, double radius,
                                    double z_min, double z_max) const;

  // Schedules a change; changes apply in time order.
  void Schedule(const WorldChange& change);
  // Applies every scheduled change with time <= `time` and returns them as
  // applied.
  std::vector<WorldChange> AdvanceTo(double time);

  int num_boxes() const;  // present boxes

 private:
  struct Entry {
    Box box;
    bool present = true;
  };
  std::vector<Entry> boxes_;
  // Every box ever added, by id, filed over the plane (a copy is a copy).
  std::unique_ptr<internal::BoxGrid> grid_;
  std::optional<double> floor_z_;
  std::shared_ptr<const WorldModel> octree_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  std::vector<WorldChange> pending_;  // sorted by time
};

}  // namespace volohm::mapping
