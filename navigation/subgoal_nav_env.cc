#include "navigation/subgoal_nav_env.h"

#include <cmath>

#include "core/check.h"

namespace volohm::navigation {

void SubgoalNavOptions::Validate() const {
  VOLOHM_THROW_UNLESS(std::isfinite(goal_reward) &&
                          std::isfinite(hazard_reward) &&
                          std::isfinite(step_reward),
                      "subgoal rewards must be finite");
}

const char* SubgoalOutcomeName(SubgoalOutcome outcome) {
  switch (outcome) {
    case SubgoalOutcome::kReached:
      return "reached";
    case SubgoalOutcome::kGoal:
      return "goal";
    case SubgoalOutcome::kOffGrid:
      return "off_grid";
    case SubgoalOutcome::kKnownBlocked:
      return "known_blocked";
    case SubgoalOutcome::kInfeasible:
      return "infeasible";
    case SubgoalOutcome::kCollision:
      return "collision";
  }
  return "?";
}

bool IsHazard(SubgoalOutcome outcome) {
  return outcome != SubgoalOutcome::kReached &&
         outcome != SubgoalOutcome::kGoal &&
         outcome != SubgoalOutcome::kOffGrid &&
         outcome != SubgoalOutcome::kKnownBlocked;
}

learning::StepResult SubgoalStep(SubgoalOutcome outcome, int state, int steps,
                                 int max_steps, const SubgoalNavOptions& r) {
  learning::StepResult result;
  result.state = state;
  if (outcome == SubgoalOutcome::kGoal) {
    result.reward = r.goal_reward;
    result.terminated = true;
  } else if (IsHazard(outcome)) {
    result.reward = r.hazard_reward;
    result.terminated = true;
  } else {
    result.reward = r.step_reward;
  }
  result.truncated = !result.terminated && steps >= max_steps;
  return result;
}

SubgoalNavEnv::SubgoalNavEnv(NavWorld& world, const SubgoalNavOptions& options)
    : world_(world),
      options_(options),
      eight_(world.scenario().eight_connected),
      cell_(world.scenario().start) {
  options_.Validate();
}

core::Cell SubgoalNavEnv::Target(core::Cell cell, int action) const {
  static constexpr int kDr[8] = {0, 1, 0, -1, -1, -1, 1, 1};
  static constexpr int kDc[8] = {-1, 0, 1, 0, -1, 1, -1, 1};
  VOLOHM_DEMAND(action >= 0 && action < NumActions());
  return {cell.row + kDr[action], cell.col + kDc[action]};
}

int SubgoalNavEnv::Reset(core::Rng& /*rng*/) {
  steps_ = 0;
  cell_ = world_.scenario().start;
  world_.Teleport(world_.Centre(cell_));
  if (auto event = world_.Scan()) events_.push_back(*event);
  return StateOf(cell_);
}

learning::StepResult SubgoalNavEnv::Step(int action, core::Rng& /*rng*/) {
  ++steps_;
  const core::Cell target = Target(cell_, action);
  const mapping::CellFrame& frame = world_.frame();
  const bool inside = target.row >= 0 && target.row < frame.rows &&
                      target.col >= 0 && target.col < frame.cols;
  if (!inside) {
    last_outcome_ = SubgoalOutcome::kOffGrid;
  } else if (world_.abstraction().cells().at(target) ==
             mapping::CellState::kBlocked) {
    last_outcome_ = SubgoalOutcome::kKnownBlocked;
  } else {
    MoveResult move = world_.MoveTo(world_.Centre(target));
    for (mapping::OmEvent& event : move.events)
      events_.push_back(std::move(event));
    switch (move.outcome) {
      case MoveResult::Outcome::kInfeasible:
        last_outcome_ = SubgoalOutcome::kInfeasible;
        break;
      case MoveResult::Outcome::kCollision:
        last_outcome_ = SubgoalOutcome::kCollision;
        break;
      case MoveResult::Outcome::kArrived:
        cell_ = target;
        last_outcome_ = target == world_.goal() ? SubgoalOutcome::kGoal
                                                : SubgoalOutcome::kReached;
        break;
    }
  }
  return SubgoalStep(last_outcome_, StateOf(cell_), steps_,
                     world_.scenario().max_steps, options_);
}

std::vector<mapping::OmEvent> SubgoalNavEnv::TakeEvents() {
  std::vector<mapping::OmEvent> events;
  events.swap(events_);
  return events;
}

}  // namespace volohm::navigation
