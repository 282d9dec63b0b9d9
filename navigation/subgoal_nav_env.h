// The learner's view of navigation: its states are the abstract cells, and an
// action picks a neighbouring cell (4 or 8 neighbours) as the next subgoal,
// which the robot drives to in the continuous world (a straight motion
// checked on its belief), scanning on arrival so that the belief keeps
// updating. A subgoal that turns out blocked is a hazard: infeasible on the
// belief once the robot looks at the motion, or stopped by a collision; it
// ends the episode with the hazard reward, as a hole does in FrozenLake. A
// subgoal the robot already knows to be blocked (its abstract cell is) is
// refused, as is one off the grid: the robot stays where it is and the
// decision is spent, as at FrozenLake's edges. The goal cell ends it with the
// goal reward. The belief persists across episodes: the robot remembers its
// map.
#pragma once

#include <vector>

#include "learning/environment.h"
#include "navigation/nav_world.h"

namespace volohm::navigation {

struct SubgoalNavOptions {
  double goal_reward = 1.0;
  double hazard_reward = 0.0;
  double step_reward = 0.0;  // per subgoal reached that is not the goal
  void Validate() const;
};

enum class SubgoalOutcome {
  kReached,
  kGoal,
  kOffGrid,       // the subgoal is outside the abstract grid: no move
  kKnownBlocked,  // refused: the belief's abstraction says blocked
  kInfeasible,    // hazard: the straight motion collides on the belief
  kCollision,     // hazard: the ground truth stopped the robot
};
const char* SubgoalOutcomeName(SubgoalOutcome outcome);
bool IsHazard(SubgoalOutcome outcome);

// A subgoal's step as the learner sees it, on the ground or in flight: the
// goal ends the episode with the goal reward, a hazard with the hazard
// reward, anything else earns the step reward; the episode is truncated at
// `max_steps` subgoals.
learning::StepResult SubgoalStep(SubgoalOutcome outcome, int state, int steps,
                                 int max_steps, const SubgoalNavOptions& r);

class SubgoalNavEnv : public learning::Environment {
 public:
  // Borrows `world`, which must outlive the environment.
  SubgoalNavEnv(NavWorld& world, const SubgoalNavOptions& options = {});

  // The robot back at the start cell's centre, and one scan.
  int Reset(core::Rng& rng) override;
  learning::StepResult Step(int action, core::Rng& rng) override;
  int NumActions() const override { return eight_ ? 8 : 4; }
  int NumStates() const override {
    return world_.frame().rows * world_.frame().cols;
  }

  int StateOf(core::Cell cell) const {
    return cell.row * world_.frame().cols + cell.col;
  }
  core::Cell CellOf(int state) const {
    return {state / world_.frame().cols, state % world_.frame().cols};
  }
  // The cell action `action` aims at from `cell` (possibly off the grid).
  // Actions 0-3 are FrozenLake's left, down, right, up (down is row + 1);
  // 4-7 the diagonals.
  core::Cell Target(core::Cell cell, int action) const;

  SubgoalOutcome last_outcome() const { return last_outcome_; }
  // Om events confirmed since the last call.
  std::vector<mapping::OmEvent> TakeEvents();

  NavWorld& world() { return world_; }
  const NavWorld& world() const { return world_; }
  const SubgoalNavOptions& options() const { return options_; }

 private:
  NavWorld& world_;
  SubgoalNavOptions options_;
  bool eight_;
  int steps_ = 0;
  core::Cell cell_;
  SubgoalOutcome last_outcome_ = SubgoalOutcome::kReached;
  std::vector<mapping::OmEvent> events_;
};

}  // namespace volohm::navigation
