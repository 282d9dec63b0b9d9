#include "navigation/subgoal_flight_env.h"

namespace volohm::navigation {

SubgoalFlightEnv::SubgoalFlightEnv(FlightWorld& world,
                                   const SubgoalNavOptions& options)
    : world_(world),
      options_(options),
      moves_(core::Moves3(world.scenario().diagonal)),
      cell_(world.scenario().start) {
  options_.Validate();
}

int SubgoalFlightEnv::NumStates() const {
  return world_.abstraction().cells().size();
}

int SubgoalFlightEnv::StateOf(core::Cell3 cell) const {
  return world_.abstraction().cells().Index(cell);
}

core::Cell3 SubgoalFlightEnv::CellOf(int state) const {
  return world_.abstraction().cells().CellOf(state);
}

bool SubgoalFlightEnv::InFrame(core::Cell3 cell) const {
  return world_.abstraction().cells().Contains(cell);
}

SubgoalGraph SubgoalFlightEnv::Graph() const {
  SubgoalGraph graph;
  graph.num_states = NumStates();
  graph.num_actions = NumActions();
  graph.goal = StateOf(world_.goal());
  graph.target = [this](int s, int a) {
    const core::Cell3 target = Target(CellOf(s), a);
    return InFrame(target) ? StateOf(target) : -1;
  };
  graph.known_blocked = [this](int s) {
    return world_.abstraction().cells()[s] == mapping::CellState::kBlocked;
  };
  return graph;
}

int SubgoalFlightEnv::Reset(core::Rng& /*rng*/) {
  steps_ = 0;
  cell_ = world_.scenario().start;
  world_.Teleport(world_.Centre(cell_));
  if (auto event = world_.Scan()) events_.push_back(*event);
  return StateOf(cell_);
}

learning::StepResult SubgoalFlightEnv::Step(int action, core::Rng& /*rng*/) {
  ++steps_;
  const core::Cell3 target = Target(cell_, action);
  if (!InFrame(target)) {
    last_outcome_ = SubgoalOutcome::kOffGrid;
  } else if (world_.abstraction().cells().at(target) ==
             mapping::CellState::kBlocked) {
    last_outcome_ = SubgoalOutcome::kKnownBlocked;
  } else {
    FlightMoveResult move = world_.MoveTo(world_.Centre(target));
    for (mapping::OmEvent3d& event : move.events) {
      events_.push_back(std::move(event));
    }
    switch (move.outcome) {
      // MoveTo checks the flight on the belief first and does not fly one it
      // forbids: refused, as a known-blocked cube (see the header).
      case FlightMoveResult::Outcome::kInfeasible:
        last_outcome_ = SubgoalOutcome::kKnownBlocked;
        break;
      case FlightMoveResult::Outcome::kCollision:
        last_outcome_ = SubgoalOutcome::kCollision;
        break;
      case FlightMoveResult::Outcome::kArrived:
        cell_ = target;
        last_outcome_ = target == world_.goal() ? SubgoalOutcome::kGoal
                                                : SubgoalOutcome::kReached;
        break;
    }
  }
  return SubgoalStep(last_outcome_, StateOf(cell_), steps_,
                     world_.scenario().max_steps, options_);
}

std::vector<mapping::OmEvent3d> SubgoalFlightEnv::TakeEvents() {
  std::vector<mapping::OmEvent3d> events;
  events.swap(events_);
  return events;
}

}  // namespace volohm::navigation
