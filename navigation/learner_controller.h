// The learners of `volohm navigate`: subgoal Q-learning over the abstract
// cells with an exploration rule (default volitional, triggered by the map's
// Om events; volitional-local spikes only within `local_radius` cells of the
// event's), pre-trained to mastery; then the world changes and the episodes
// to re-converge are counted. The hybrid is a learner whose values the
// planner's new route over the belief re-seeds at the first Om event after
// the change (navigation/value_prior.h): every value the belief no longer
// allows is lowered and the greedy policy put on the route; learning goes on
// from there.
//
// Pre-training depends on the rule alone, so learners and hybrids with one
// rule share it: each goes on from its own fork of the pre-trained learner
// (the same belief, values and random streams), and the difference after the
// change is the controller's alone.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/grid.h"
#include "core/rng.h"
#include "learning/agent.h"
#include "mapping/change_detector.h"
#include "navigation/controller.h"
#include "navigation/nav_world.h"
#include "navigation/subgoal_nav_env.h"

namespace volohm::navigation {

class LearnerController : public Controller {
 public:
  // A learner with the exploration rule `rule` (MakeAgent's names) on its
  // own copy of the scenario's world.
  LearnerController(const NavOptions& options, const std::string& rule);
  // A fork: everything copied, the environment rebuilt on the copied world.
  LearnerController(const LearnerController& other);
  LearnerController& operator=(const LearnerController&) = delete;
  ~LearnerController() override;

  // Before the change: episodes until mastery, within the scenario's
  // [min, max] pre-event episodes.
  void Pretrain(const std::function<void(long)>& progress);

  // The change, then episodes until the greedy route is a shortest path of
  // the changed world `mastery_streak` times in a row, or the budget.
  NavControllerResult Run(const NavController& spec,
                          const std::function<void(long)>& progress) override;

 protected:
  // At each Om event after the change, once the rule has seen it; told
  // nothing (NotifyLevel::kNone), when its rule's detector fires.
  virtual void OnEventAfterChange() {}

  const NavOptions& options() const { return options_; }
  NavWorld& world() { return *world_; }
  SubgoalNavEnv& env() { return *env_; }
  learning::Agent& agent() { return agent_; }
  NavControllerResult& result() { return result_; }

 private:
  enum class Phase { kBeforeChange, kAfterChange };
  struct GreedyRoute {
    std::vector<core::Cell> cells;
    bool reached = false;
    double length = 0;  // metres
    // Reaches the goal by a path of length `optimum` (metres).
    bool IsShortestFor(double optimum) const {
      return reached && std::isfinite(optimum) &&
             std::abs(length - optimum) < 1e-6;
    }
  };

  // The greedy policy's route from the start (first-index ties) on the
  // `blocked` cells: it ends at the goal, at an obstacle, at a repeated
  // cell, or off the grid.
  GreedyRoute Greedy(const core::Grid<uint8_t>& blocked) const;
  NavEpisodeRecord RunEpisode(Phase phase,
                              const std::function<void(long)>& progress);
  // The states within `local_radius` cells (Chebyshev) of the event's.
  std::vector<int> StatesNear(const mapping::OmEvent& event) const;

  NavOptions options_;
  std::unique_ptr<NavWorld> world_;
  std::unique_ptr<SubgoalNavEnv> env_;
  learning::Agent agent_;
  core::Rng rng_;
  NavControllerResult result_;
  int episode_ = 0;
  int triggers_seen_ = 0;  // the rule's detector firings, at the last look
  double pretrain_ms_ = 0;
  double odometer_at_change_ = 0;
};

class HybridController final : public LearnerController {
 public:
  // Goes on from a fork of `pretrained`.
  explicit HybridController(const LearnerController& pretrained)
      : LearnerController(pretrained) {}

 protected:
  // The first time the planner finds a route over the belief: the value
  // prior from it.
  void OnEventAfterChange() override;

 private:
  // The value prior from the planner's route over the belief, from the
  // start; false when the planner finds none.
  bool ApplyPlannerPrior();

  bool reseeded_ = false;
};

}  // namespace volohm::navigation
