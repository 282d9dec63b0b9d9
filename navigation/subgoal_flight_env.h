// The learner's view of flight (issue 20), SubgoalNavEnv's rules in 3D: its
// states are the cubes of the abstraction, and an action picks a neighbouring
// cube (26 neighbours, or the 6 faces: core::Moves3) as the next subgoal,
// which the drone flies to straight, scanning on arrival. A subgoal is
// refused (the drone stays; the decision is spent) when it lies off the
// frame, on a cube the belief knows to be blocked, or when the belief
// forbids the straight flight to it. That last differs from the ground,
// where a motion the belief forbids is a hazard: in a forest most blocked
// flights run between two free cubes (a trunk between their centres), and
// as hazards they ended 95% of drone-forest's pre-training episodes before
// the goal (one goal in 400 episodes). A collision with the truth is the
// hazard, and ends the episode; the goal cube ends it with the goal reward.
// The belief persists across episodes.
#pragma once

#include <vector>

#include "core/grid3.h"
#include "learning/environment.h"
#include "navigation/flight_world.h"
#include "navigation/subgoal_nav_env.h"
#include "navigation/value_prior.h"

namespace volohm::navigation {

class SubgoalFlightEnv : public learning::Environment {
 public:
  // Borrows `world`, which must outlive the environment.
  SubgoalFlightEnv(FlightWorld& world, const SubgoalNavOptions& options = {});

  // The drone back at the start cube's centre, and one scan.
  int Reset(core::Rng& rng) override;
  learning::StepResult Step(int action, core::Rng& rng) override;
  int NumActions() const override { return static_cast<int>(moves_.size()); }
  int NumStates() const override;

  int StateOf(core::Cell3 cell) const;
  core::Cell3 CellOf(int state) const;
  // The cube action `action` aims at from `cell` (possibly off the frame):
  // core::Moves3(diagonal)[action].
  core::Cell3 Target(core::Cell3 cell, int action) const {
    return moves_[action].From(cell);
  }
  bool InFrame(core::Cell3 cell) const;

  // The states, actions and goal as the value prior reads them, over the
  // belief's cubes now.
  SubgoalGraph Graph() const;

  SubgoalOutcome last_outcome() const { return last_outcome_; }
  // Om events confirmed since the last call.
  std::vector<mapping::OmEvent3d> TakeEvents();

  FlightWorld& world() { return world_; }
  const FlightWorld& world() const { return world_; }
  const SubgoalNavOptions& options() const { return options_; }

 private:
  FlightWorld& world_;
  SubgoalNavOptions options_;
  const std::vector<core::Move3>& moves_;
  int steps_ = 0;
  core::Cell3 cell_;
  SubgoalOutcome last_outcome_ = SubgoalOutcome::kReached;
  std::vector<mapping::OmEvent3d> events_;
};

}  // namespace volohm::navigation
