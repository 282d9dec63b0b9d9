#include "navigation/flight_cube_route.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <tuple>

namespace volohm::navigation {

std::vector<Eigen::Vector3d> CubeRouteOnBelief(const FlightWorld& world,
                                               const Eigen::Vector3d& from) {
  const mapping::CellFrame3d& frame = world.frame();
  const core::Grid3<mapping::CellState>& cubes = world.abstraction().cells();
  const std::optional<core::Cell3> holding = frame.CellAt(from);
  if (!holding) return {};
  const core::Cell3 goal = world.goal();
  const Eigen::Vector3d goal_centre = world.Centre(goal);
  const auto open = [&](core::Cell3 c) {
    return cubes.Contains(c) && cubes.at(c) != mapping::CellState::kBlocked;
  };
  if (!open(goal)) return {};
  // The route starts at the nearest open cube among the one holding the
  // drone and its neighbours that it can fly to straight: a drone stopped
  // short of a new obstacle may hover in a cube the belief now blocks.
  std::optional<core::Cell3> start;
  {
    std::vector<std::pair<double, int>> near;
    for (const core::Move3& m : core::Moves3(true)) {
      const core::Cell3 c = m.From(*holding);
      if (open(c))
        near.push_back({(world.Centre(c) - from).norm(), cubes.Index(c)});
    }
    if (open(*holding)) {
      near.push_back(
          {(world.Centre(*holding) - from).norm(), cubes.Index(*holding)});
    }
    std::sort(near.begin(), near.end());
    for (const auto& [distance, index] : near) {
      const core::Cell3 c = cubes.CellOf(index);
      if (distance < 1e-9 || world.FeasibleOnBelief(from, world.Centre(c))) {
        start = c;
        break;
      }
    }
  }
  if (!start) return {};
  const std::vector<core::Move3>& moves =
      core::Moves3(world.scenario().diagonal);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(cubes.size(), kInf);
  std::vector<int> parent(cubes.size(), -1);
  std::vector<uint8_t> closed(cubes.size(), 0);
  // (estimate, index): ties go to the lower index, so a route repeats.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier;
  const int first = cubes.Index(*start);
  cost[first] = 0;
  frontier.push({(world.Centre(*start) - goal_centre).norm(), first});
  const int target = cubes.Index(goal);
  while (!frontier.empty()) {
    const int here = frontier.top().second;
    frontier.pop();
    if (closed[here]) continue;
    closed[here] = 1;
    if (here == target) break;
    const core::Cell3 cell = cubes.CellOf(here);
    const Eigen::Vector3d centre = world.Centre(cell);
    for (const core::Move3& m : moves) {
      const core::Cell3 next = m.From(cell);
      if (!open(next)) continue;
      const int there = cubes.Index(next);
      if (closed[there]) continue;
      const Eigen::Vector3d next_centre = world.Centre(next);
      const double g = cost[here] + (next_centre - centre).norm();
      if (g >= cost[there]) continue;
      // The belief's check last: it is the costly part.
      if (!world.FeasibleOnBelief(centre, next_centre)) continue;
      cost[there] = g;
      parent[there] = here;
      frontier.push({g + (next_centre - goal_centre).norm(), there});
    }
  }
  if (!closed[target]) return {};
  std::vector<Eigen::Vector3d> route;
  for (int i = target; i != -1; i = parent[i]) {
    route.push_back(world.Centre(cubes.CellOf(i)));
  }
  if ((route.back() - from).norm() > 1e-9) route.push_back(from);
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace volohm::navigation
