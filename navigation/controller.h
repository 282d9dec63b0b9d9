// The one shape of the three controllers of `volohm navigate`: each runs on
// its own copy of the world from where it stands (the start, or mastery for
// a learner) through the scenario's change to recovery or the budget, and
// returns what it did.
//  - PlannerController (navigation/planner_controller.h): OMPL on the
//    belief's octree or D* Lite on its cells, the remaining path re-checked
//    after every scan and replanned when it turns invalid and at 1 Hz, with
//    recovery behaviours when the belief holds no path.
//  - LearnerController (navigation/learner_controller.h): subgoal Q-learning
//    with an exploration rule, pre-trained to mastery.
//  - HybridController (the same header): a learner whose values the
//    planner's new route re-seeds at the first Om event after the change.
#pragma once

#include <functional>

#include "navigation/run_navigation.h"

namespace volohm::navigation {

class Controller {
 public:
  virtual ~Controller() = default;
  // `progress(units)` as RunNavigation's (navigation/run_navigation.h). `spec`
  // names the controller in the result.
  virtual NavControllerResult Run(
      const NavController& spec, const std::function<void(long)>& progress) = 0;
};

}  // namespace volohm::navigation
