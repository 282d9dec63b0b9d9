#include "navigation/internal/controller_support.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace volohm::navigation::internal {

planning::Connectivity ConnectivityOf(const NavScenario& s) {
  return s.eight_connected ? planning::Connectivity::kEight
                           : planning::Connectivity::kFour;
}

void CopyFinalState(const NavWorld& world, NavControllerResult& result) {
  result.sensing_ms = world.timings().sensing_ms;
  result.mapping_ms = world.timings().mapping_ms;
  result.checking_ms = world.timings().checking_ms;
  result.belief_after = world.abstraction().projection();
  result.belief_column_size = world.abstraction().column_size();
  result.belief_changes = world.belief_log();
}

double OptimalLength(const NavWorld& world) {
  const auto r =
      planning::GridAStar(world.TrueBlockedCells(), world.scenario().start,
                          world.goal(), ConnectivityOf(world.scenario()));
  return r.found ? r.length * world.frame().cell_size : NAN;
}

std::vector<Eigen::Vector2d> Centres(const NavWorld& world,
                                     const std::vector<core::Cell>& cells) {
  std::vector<Eigen::Vector2d> points;
  for (const core::Cell& c : cells) points.push_back(world.Centre(c));
  return points;
}

NavEventRecord Record(const mapping::OmEvent& event) {
  NavEventRecord record;
  record.source = "map";
  record.detected_time = event.detected_time;
  for (const mapping::CellChange& c : event.cells) {
    record.cells.push_back(c.cell);
    record.turned_blocked.push_back(c.blocked);
  }
  return record;
}

AnyAngleOptimum::AnyAngleOptimum(const NavWorld& world)
    : goal_(world.Centre(world.goal())) {
  const mapping::CellFrame& f = world.frame();
  const NavScenario& s = world.scenario();
  origin_ = {f.origin_x, f.origin_y};
  const double width = f.cols * f.cell_size, height = f.rows * f.cell_size;
  // Fine enough that corners are resolved to a few centimetres, coarse
  // enough for a few million cells.
  h_ = std::max(std::min(0.05, s.voxel_size / 2),
                std::sqrt(width * height / 4e6));
  const int cols = std::max(1, static_cast<int>(std::ceil(width / h_)));
  const int rows = std::max(1, static_cast<int>(std::ceil(height / h_)));
  // A cell is blocked only where the robot collides at every point of it:
  // a disk smaller by half the cell's diagonal collides at its centre.
  const double radius = std::max(0.0, s.robot_radius - h_ * std::sqrt(0.5));
  blocked_ = world.truth().CollisionGrid(origin_, h_, rows, cols, radius,
                                         s.z_min, s.z_max);
}

double AnyAngleOptimum::LengthFrom(const Eigen::Vector2d& from) const {
  const auto r = planning::AnyAnglePath(blocked_, (from - origin_) / h_,
                                        (goal_ - origin_) / h_);
  return r.found ? r.length * h_ : NAN;
}

GridOptimum::GridOptimum(const NavWorld& world)
    : blocked_(world.TrueBlockedCells()),
      frame_(world.frame()),
      goal_(world.goal()),
      connectivity_(ConnectivityOf(world.scenario())) {}

double GridOptimum::LengthFrom(const Eigen::Vector2d& from) const {
  const auto cell = frame_.CellAt(from.x(), from.y());
  if (!cell) return NAN;
  const auto r = planning::GridAStar(blocked_, *cell, goal_, connectivity_);
  return r.found ? r.length * frame_.cell_size : NAN;
}

std::shared_ptr<const mapping::WorldModel> KeptBelief(const NavOptions& options,
                                                      const NavWorld& world) {
  if (!options.keep_beliefs) return nullptr;
  return std::make_shared<const mapping::WorldModel>(world.belief());
}

planning::OmplPlannerOptions PlannerOptions(const NavOptions& options,
                                            const NavWorld& world,
                                            uint64_t seed) {
  planning::OmplPlannerOptions ompl;
  const mapping::CellFrame& f = world.frame();
  ompl.bounds_min = {f.origin_x, f.origin_y};
  ompl.bounds_max =
      ompl.bounds_min + Eigen::Vector2d(f.cols, f.rows) * f.cell_size;
  ompl.motion_resolution = world.motion_resolution();
  ompl.time_limit = options.planner_time_limit;
  ompl.max_iterations = options.planner_iterations;
  ompl.seed = seed;
  return ompl;
}

std::vector<core::Cell> CellsAlong(const std::vector<Eigen::Vector2d>& path,
                                   const NavWorld& world) {
  std::vector<core::Cell> cells;
  const double step = world.frame().cell_size / 8;
  const auto add = [&](const Eigen::Vector2d& p) {
    const auto cell = world.CellAt(p);
    if (!cell || (!cells.empty() && cells.back() == *cell)) return;
    if (!cells.empty() && !world.scenario().eight_connected) {
      const core::Cell prev = cells.back();
      if (prev.row != cell->row && prev.col != cell->col) {
        const core::Cell a{cell->row, prev.col}, b{prev.row, cell->col};
        const bool a_free =
            world.abstraction().cells().at(a) != mapping::CellState::kBlocked;
        cells.push_back(a_free ? a : b);
      }
    }
    cells.push_back(*cell);
  };
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k < n; ++k)
      add(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
  }
  if (!path.empty()) add(path.back());
  return cells;
}

}  // namespace volohm::navigation::internal
