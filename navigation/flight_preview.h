// `volohm navigate --dry-run` in flight: a flight scenario checked and shown
// before it runs. The volume and its task, the truth's fewest subgoals and
// shortest flight before and after the events, and what a run costs at most,
// from scans and flights timed on this machine in the scenario's own volume.
// The 3D counterpart of navigation/scenario_preview.h.
#pragma once

#include <cstdint>
#include <string>

#include "navigation/flight_scenario.h"

namespace volohm::navigation {

struct FlightPreview {
  FlightScenario scenario;
  int episodes = 0;  // the post-event budget the run would have
  // Cubes the truth blocks (the drone's sphere at the centre collides).
  int blocked_before = 0;
  int blocked_after = 0;
  // The learners' optimum (FlightTruths: the fewest subgoals by moves that
  // keep a voxel more clearance than the drone's radius; -1: none) and the
  // planner's (the truth's 26-connected A* over 0.2 m cubes from the start,
  // metres; infinite: none).
  int subgoals_before = -1;
  int subgoals_after = -1;
  double length_before = 0;
  double length_after = 0;
  double scan_ms = 0;    // one lidar sweep into the belief, measured
  double motion_ms = 0;  // one subgoal's flight (one cube, its scans)
  // Each learner's subgoals at most: every pre-event and post-event episode
  // run to max_steps.
  long max_learner_decisions = 0;
  // Why navigate, compare and tune would refuse to fly it (FlightRefusal),
  // or empty.
  std::string refusal;
};

// Builds the volume (as a run would, seeded with `seed`), applies the events
// to a copy, and times `samples` scans and flights. `episodes` is the
// post-event budget (0: the scenario's).
FlightPreview PreviewFlight(const FlightScenario& scenario, int episodes,
                            uint64_t seed, int samples = 8);

std::string FormatFlightPreview(const FlightPreview& preview);

}  // namespace volohm::navigation
