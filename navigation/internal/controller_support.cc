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

double OctileLengthFrom(const NavWorld& world, const Eigen::Vector2d& from) {
  const auto cell = world.CellAt(from);
  if (!cell) return NAN;
  const auto r =
      planning::GridAStar(world.TrueBlockedCells(), *cell, world.goal(),
                          planning::Connectivity::kEight);
  return r.found ? r.length * world.frame().cell_size : NAN;
}

std::vector<Eigen::Vector2d> Centres(const NavWorld& world,
                                     const std::vector<core::Cell>& cells) {
  std::vector<Eigen::Vector2d> points;
  for (const core::Cell& c : cells) points.push_back(world.Centre(c));
  return points;
}

NavEventRecord Record(const mapping::OmEvent& event, const NavWorld& world) {
  NavEventRecord record;
  record.source = "map";
  record.detected_time = event.detected_time;
  if (world.events_applied()) {
    std::string type;
    for (const NavEvent& e : world.scenario().events) {
      const std::string name = NavEventKindName(e.kind);
      if (type.find(name) == std::string::npos) {
        type += (type.empty() ? "" : "+") + name;
      }
    }
    record.type = type;
    record.true_time = event.true_change_time;
    record.latency = event.latency();
  } else {
    record.type = "false_alarm";  // no change has happened yet
  }
  for (const mapping::CellChange& c : event.cells)
    record.cells.push_back(c.cell);
  return record;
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
