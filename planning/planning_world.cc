#include "planning/planning_world.h"

#include <cmath>

#include "core/check.h"
#include "mapping/grid_abstraction.h"
#include "mapping/map_files.h"
#include "mapping/world_model.h"
#include "planning/grid_planner.h"

namespace volohm::planning {

void PlanningWorldOptions::Validate() const {
  robot.Validate();
  // Grids become octrees of one voxel per cell.
  mapping::CheckOctreeResolution(cell_size, "cell size");
}

PlanningWorld PlanningWorld::Load(const std::string& path,
                                  const PlanningWorldOptions& options) {
  options.Validate();
  PlanningWorld world;
  const mapping::MapFormat format = mapping::DetectMapFormat(path);
  mapping::SliceOptions band;
  band.z_min = options.robot.z_min;
  band.z_max = options.robot.z_max;
  if (format == mapping::MapFormat::kOctree) {
    world.grid_units_ = false;
    world.unit_ = 1.0;
    world.model_ =
        std::make_unique<mapping::WorldModel>(mapping::WorldModel::Load(path));
    world.top_down_ = mapping::OctreeTopDown(*world.model_, band);
    mapping::GridAbstractionOptions abstraction;
    abstraction.frame = mapping::OctreeColumnFrame(*world.model_, band);
    abstraction.robot_radius = options.robot.radius;
    world.astar_frame_ = abstraction.frame;
    world.astar_grid_ = BlockedCells(
        mapping::GridAbstraction(*world.model_, abstraction).cells());
  } else {
    world.grid_units_ = true;
    world.unit_ = options.cell_size;
    world.astar_grid_ = mapping::LoadBlockedGrid(path);
    // Only the obstacles: a voxel per cell, tall enough to meet the robot's
    // band. Space the planner has not been told about is free to FCL anyway.
    mapping::GridWorldOptions grid;
    grid.cell_size = options.cell_size;
    grid.obstacle_height = options.robot.z_max + options.cell_size;
    std::vector<mapping::Box> obstacles;
    for (int i = 0; i < world.astar_grid_.size(); ++i) {
      if (world.astar_grid_[i]) {
        obstacles.push_back(
            mapping::CellBox(world.astar_grid_.CellOf(i), grid));
      }
    }
    mapping::RequireGridFitsOctree(world.astar_grid_.rows(),
                                   world.astar_grid_.cols(), grid,
                                   options.cell_size);
    mapping::WorldModelOptions model;
    model.resolution = options.cell_size;
    world.model_ = std::make_unique<mapping::WorldModel>(model);
    world.model_->FillBoxes(obstacles, mapping::WorldModel::Fill::kOccupied);
    world.top_down_ = mapping::LoadTopDown(path, band);
    // Grid units from (0, 0), whatever the file's own frame (a map_server
    // map's origin and resolution).
    world.top_down_.cell_size = options.cell_size;
    world.top_down_.origin = Eigen::Vector2d::Zero();
    world.astar_frame_.cell_size = options.cell_size;
    world.astar_frame_.rows = world.astar_grid_.rows();
    world.astar_frame_.cols = world.astar_grid_.cols();
  }
  const mapping::CellFrame& frame = world.astar_frame_;
  world.bounds_min_ = {frame.origin_x, frame.origin_y};
  world.bounds_max_ = world.bounds_min_ +
                      Eigen::Vector2d(frame.cols, frame.rows) * frame.cell_size;
  return world;
}

Eigen::Vector2d PlanningWorld::ToWorld(const Eigen::Vector2d& point) const {
  if (!grid_units_) return point;
  return (point + Eigen::Vector2d::Constant(0.5)) * unit_;
}

}  // namespace volohm::planning
