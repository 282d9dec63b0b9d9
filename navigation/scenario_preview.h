// `volohm navigate --dry-run`: a scenario checked and shown before it runs.
// The world and its task, the true shortest routes before and after the
// events, and what a run costs at most, from scans and motions timed on this
// machine in the scenario's own world.
#pragma once

#include <cstdint>
#include <string>

#include "core/grid.h"
#include "navigation/scenario.h"
#include "planning/grid_astar.h"

namespace volohm::navigation {

struct ScenarioPreview {
  NavScenario scenario;
  int episodes = 0;  // the post-event budget the run would have
  // The true cells (1: obstacle; for scanned worlds as a robot of the
  // scenario's radius sees them) before and after the events.
  core::Grid<uint8_t> truth_before;
  core::Grid<uint8_t> truth_after;
  core::Cell goal_after;
  // A* on those cells, with the scenario's neighbours; lengths in metres.
  planning::GridPathResult route_before;
  planning::GridPathResult route_after;
  double scan_ms = 0;    // one lidar scan into the belief, measured
  double motion_ms = 0;  // one subgoal's motion (one cell, its scans)
  // Each learner's subgoals at most: every pre-event and post-event episode
  // run to max_steps.
  long max_learner_decisions = 0;
};

// Builds the world (as a run would, seeded with `seed`), applies the events
// to a copy, and times `samples` scans and motions. `episodes` is the
// post-event budget (0: the scenario's).
ScenarioPreview PreviewScenario(const NavScenario& scenario, int episodes,
                                uint64_t seed, int samples = 8);

// Throws InputError, naming the scenario, the events and the cells, when
// no route leads from the start to the goal on the true cells before the
// events, or after them while `expect_recovery` is true: a run that could
// not succeed, refused before anything runs (navigate and compare).
void RequireFeasible(const NavScenario& scenario);

// The preview as text: the world, the task and events, both routes (drawn
// as text when the grid is at most 100 x 60 cells), and the cost.
std::string FormatScenarioPreview(const ScenarioPreview& preview);

}  // namespace volohm::navigation
