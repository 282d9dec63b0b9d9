// The planner of `volohm navigate`: OMPL RRTConnect from start to goal on
// the belief, the remaining path re-checked after every scan and replanned
// when it became invalid (planning/replanner.h). The world changes once the
// robot has covered `timing.route_fraction` of its first route; it has
// recovered when a replanned path is clear on the truth.
#pragma once

#include <functional>

#include "navigation/controller.h"

namespace volohm::navigation {

class PlannerController final : public Controller {
 public:
  explicit PlannerController(const NavOptions& options) : options_(options) {}

  // The planner's seed is derived from `spec.name`.
  NavControllerResult Run(const NavController& spec,
                          const std::function<void(long)>& progress) override;

 private:
  NavOptions options_;
};

}  // namespace volohm::navigation
