// The planner controllers of `volohm navigate`: a planner from start to goal
// on the belief (OMPL's on the octree, RRTConnect by default, or a grid
// search on its abstraction: `dstar` is D* Lite), the remaining path
// re-checked after every scan and replanned when it became invalid, and, as
// Nav2 does, periodically, keeping a new path only when it is shorter by a
// margin (planning/replanner.h). When the belief holds no path, recovery
// behaviours run (navigation/planner_recovery.h). The world changes once
// the robot has covered `timing.route_fraction` of its first route; it has
// recovered when a (re)planned path is clear on the truth and within the
// recovery tolerance of the optimum from where it stands, in its own
// motions (any-angle for OMPL's planners, the cells' neighbours for grids).
// After the change's trip it drives the mission again from the start until
// a trip is within that tolerance of the optimum from the start
// (NavOptions::planner_trips): how a shortcut gets taken.
#pragma once

#include <functional>

#include "navigation/controller.h"

namespace volohm::navigation {

class PlannerController final : public Controller {
 public:
  explicit PlannerController(const NavOptions& options) : options_(options) {}

  // Runs `spec.planner`; its seed is derived from `spec.name`.
  NavControllerResult Run(const NavController& spec,
                          const std::function<void(long)>& progress) override;

 private:
  NavOptions options_;
};

}  // namespace volohm::navigation
