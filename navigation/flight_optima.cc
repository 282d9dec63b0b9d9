#include "navigation/flight_optima.h"

#include <cmath>
#include <deque>

#include "planning/grid_astar_3d.h"

namespace volohm::navigation {

FlightEdges::FlightEdges(const FlightWorld& world, double margin)
    : blocked_(world.TrueBlockedCells()) {
  const std::vector<core::Move3>& moves =
      core::Moves3(world.scenario().diagonal);
  actions_ = static_cast<int>(moves.size());
  clear_.assign(static_cast<size_t>(blocked_.size()) * actions_, 0);
  const double radius = world.scenario().drone_radius + margin;
  const double step = world.motion_resolution();
  for (int s = 0; s < blocked_.size(); ++s) {
    const core::Cell3 from = blocked_.CellOf(s);
    if (blocked_[s]) continue;
    for (int a = 0; a < actions_; ++a) {
      const core::Cell3 to = moves[a].From(from);
      if (!blocked_.Contains(to) || blocked_.at(to)) continue;
      const int t = blocked_.Index(to);
      // Each flight is checked once, from the lower-numbered cube; its
      // reverse is the same segment.
      if (t < s) {
        for (int b = 0; b < actions_; ++b) {
          if (moves[b].From(to) == from) {
            clear_[static_cast<size_t>(s) * actions_ + a] =
                clear_[static_cast<size_t>(t) * actions_ + b];
          }
        }
        continue;
      }
      const Eigen::Vector3d p = world.Centre(from), q = world.Centre(to);
      const int n =
          std::max(1, static_cast<int>(std::ceil((q - p).norm() / step)));
      bool clear = true;
      for (int i = 0; i <= n && clear; ++i) {
        clear = !world.truth().CollidesSphere(p + (q - p) * (double(i) / n),
                                              radius);
      }
      clear_[static_cast<size_t>(s) * actions_ + a] = clear;
    }
  }
}

int FlightEdges::FewestSubgoals(core::Cell3 from, core::Cell3 to) const {
  if (!blocked_.Contains(from) || !blocked_.Contains(to)) return -1;
  const std::vector<core::Move3>& moves = core::Moves3(actions_ == 26);
  std::vector<int> subgoals(blocked_.size(), -1);
  std::deque<int> open{blocked_.Index(from)};
  subgoals[open.front()] = 0;
  const int goal = blocked_.Index(to);
  while (!open.empty()) {
    const int s = open.front();
    open.pop_front();
    if (s == goal) return subgoals[s];
    for (int a = 0; a < actions_; ++a) {
      if (!Clear(s, a)) continue;
      const int t = blocked_.Index(moves[a].From(blocked_.CellOf(s)));
      if (subgoals[t] >= 0) continue;
      subgoals[t] = subgoals[s] + 1;
      open.push_back(t);
    }
  }
  return -1;
}

namespace {

double FineCubeOf(double cell_size) {
  return cell_size / std::ceil(cell_size / 0.2 - 1e-9);
}

}  // namespace

FineOptimum::FineOptimum(const FlightWorld& world)
    : origin_(world.frame().origin),
      h_(FineCubeOf(world.frame().cell_size)),
      blocked_(world.TrueBlockedFine(h_)),
      goal_(world.Centre(world.goal())) {}

double FineOptimum::LengthFrom(const Eigen::Vector3d& from) const {
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d k = (p - origin_) / h_;
    return core::Cell3{static_cast<int>(std::floor(k.z())),
                       static_cast<int>(std::floor(k.y())),
                       static_cast<int>(std::floor(k.x()))};
  };
  const core::Cell3 start = cell_of(from), goal = cell_of(goal_);
  if (!blocked_.Contains(start) || !blocked_.Contains(goal)) return NAN;
  const planning::GridPath3dResult path =
      planning::GridAStar3d(blocked_, start, goal);
  return path.found ? path.length * h_ : NAN;
}

}  // namespace volohm::navigation
