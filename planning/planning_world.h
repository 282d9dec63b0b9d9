// A map loaded for planning: the octree that the FCL checker reads, the grid
// that the A* reference runs on, and the top-down map for pictures.
//  - Grids (FrozenLake, Moving AI): problems are in cells, x the column and y
//    the row (Moving AI's convention); a cell is `cell_size` metres, and a
//    point (x, y) stands for the centre of its cell. A* runs on the grid
//    itself, so its length is the benchmark's optimum.
//  - Octrees (.bt, .ot): problems are in metres. A* runs on the projection of
//    the robot's height band at the octree's resolution, with every column
//    within the robot's radius of an occupied one blocked.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/grid.h"
#include "mapping/change_detector.h"
#include "mapping/map_files.h"
#include "mapping/world_model.h"
#include "planning/state_validity.h"

namespace volohm::planning {

struct PlanningWorldOptions {
  RobotShape robot;
  double cell_size = 1.0;  // grids only: metres per cell, > 0
  void Validate() const;
};

class PlanningWorld {
 public:
  // Throws InputError naming the file when it is missing or malformed.
  static PlanningWorld Load(const std::string& path,
                            const PlanningWorldOptions& options);

  // Problems are in cells (grids) or metres (octrees).
  bool grid_units() const { return grid_units_; }
  const char* units() const { return grid_units_ ? "cells" : "m"; }
  // A problem's point, in its units, as world metres.
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& point) const;
  // A length in metres, in the problem's units.
  double ToUnits(double metres) const { return metres / unit_; }

  const mapping::WorldModel& model() const { return *model_; }
  // For changing the belief in place (a box the sensor would have seen); the
  // A* grid and the picture do not follow.
  mapping::WorldModel& mutable_model() { return *model_; }
  const mapping::TopDownMap& top_down() const { return top_down_; }
  // Blocked cells for A*, in `astar_frame()`.
  const core::Grid<uint8_t>& astar_grid() const { return astar_grid_; }
  const mapping::CellFrame& astar_frame() const { return astar_frame_; }
  // The region planners sample from, metres.
  const Eigen::Vector2d& bounds_min() const { return bounds_min_; }
  const Eigen::Vector2d& bounds_max() const { return bounds_max_; }
  // The octree's voxel size, metres.
  double resolution() const { return model_->resolution(); }

 private:
  PlanningWorld() = default;
  bool grid_units_ = true;
  double unit_ = 1.0;  // metres per problem unit
  std::unique_ptr<mapping::WorldModel> model_;
  mapping::TopDownMap top_down_;
  core::Grid<uint8_t> astar_grid_;
  mapping::CellFrame astar_frame_;
  Eigen::Vector2d bounds_min_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d bounds_max_ = Eigen::Vector2d::Zero();
};

}  // namespace volohm::planning
