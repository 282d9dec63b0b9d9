// The controllers of `volohm navigate` in flight (navigation/run_flight.h):
// the planner (OMPL in R3 on the belief), the learners (subgoal Q-learning
// over the cubes) and the hybrid (a learner the planner's route re-seeds),
// each on its own FlightWorld. Pre-training depends on the rule alone, so a
// learner and a hybrid with one rule go on from forks of one pre-trained
// learner, as on the ground (navigation/learner_controller.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/grid3.h"
#include "core/rng.h"
#include "learning/agent.h"
#include "navigation/flight_optima.h"
#include "navigation/flight_world.h"
#include "navigation/run_flight.h"
#include "navigation/subgoal_flight_env.h"

namespace volohm::navigation {

// The truth before and after the change, computed once per run and shared
// by its controllers: the learner's moves as they truly fly, the fewest
// subgoals to the goal by moves that keep a voxel more clearance than the
// drone's radius (FlightEdges with a margin of one voxel: a belief's
// occupied voxels stand up to a voxel beyond the true surface, so these are
// the moves a learner that has mapped its volume can trust), and the
// planner's optimum after the change.
struct FlightTruths {
  FlightTruths(const FlightWorld& before_change,
               const FlightWorld& after_change);
  FlightEdges before;
  FlightEdges after;
  int fewest_before = -1;
  int fewest_after = -1;
  FineOptimum optimum_after;
  // Whether an Om event's cube lies within one cube of a cube the change
  // turned.
  bool NearChange(core::Cell3 cell) const;
};

class FlightPlanner {
 public:
  FlightPlanner(const FlightOptions& options, const FlightTruths& truths);
  ~FlightPlanner();
  FlightControllerResult Run(const NavController& spec,
                             const std::function<void(long)>& progress);

 private:
  const FlightOptions& options_;
  const FlightTruths& truths_;
};

class FlightLearner {
 public:
  FlightLearner(const FlightOptions& options, const std::string& rule,
                const FlightTruths& truths);
  FlightLearner(const FlightLearner& other);  // a fork
  FlightLearner& operator=(const FlightLearner&) = delete;
  virtual ~FlightLearner();

  // Episodes until the greedy route is a fewest-subgoal flight
  // `mastery_streak` times in a row, within [min, max] episodes.
  void Pretrain(const std::function<void(long)>& progress);
  // The change, then episodes until the same holds on the changed truth, or
  // the budget.
  FlightControllerResult Run(const NavController& spec,
                             const std::function<void(long)>& progress);

 protected:
  // At each Om event after the change, once the rule has seen it.
  virtual void OnEventAfterChange() {}
  const FlightOptions& options() const { return options_; }
  FlightWorld& world() { return *world_; }
  SubgoalFlightEnv& env() { return *env_; }
  learning::Agent& agent() { return agent_; }
  FlightControllerResult& result() { return result_; }

 private:
  struct GreedyRoute {
    std::vector<core::Cell3> cells;
    bool reached = false;
    double length = 0;  // metres
  };
  // The greedy policy's route from the start (first-index ties) by the
  // truth's clear moves: it ends at the goal, at a move that is not clear,
  // or at a repeated cube.
  GreedyRoute Greedy(const FlightEdges& edges) const;
  // A route that flies to the goal in at most `fewest` subgoals.
  static bool Masters(const GreedyRoute& route, int fewest) {
    return route.reached && fewest >= 0 &&
           static_cast<int>(route.cells.size()) - 1 <= fewest;
  }
  NavEpisodeRecord RunEpisode(bool after_change,
                              const std::function<void(long)>& progress);
  // The states within `local_radius` cubes (Chebyshev) of the event's.
  std::vector<int> StatesNear(const mapping::OmEvent3d& event) const;
  std::vector<Eigen::Vector3d> Centres(
      const std::vector<core::Cell3>& cells) const;

  const FlightOptions& options_;
  const FlightTruths& truths_;
  std::unique_ptr<FlightWorld> world_;
  std::unique_ptr<SubgoalFlightEnv> env_;
  learning::Agent agent_;
  core::Rng rng_;
  FlightControllerResult result_;
  int episode_ = 0;
  int triggers_seen_ = 0;
  double pretrain_ms_ = 0;
};

class FlightHybrid final : public FlightLearner {
 public:
  explicit FlightHybrid(const FlightLearner& pretrained)
      : FlightLearner(pretrained) {}

 protected:
  void OnEventAfterChange() override;

 private:
  // The value prior from the planner's route over the belief, from the
  // start; false when the planner finds none.
  bool ApplyPlannerPrior();
  bool reseeded_ = false;
};

}  // namespace volohm::navigation
