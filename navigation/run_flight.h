// `volohm navigate` in flight (issue 20): one flight scenario, its Om event in
// mid-air, and the controllers that must recover from it, each on its own
// copy of the volume with the same seed and sensor. The 3D counterpart of
// RunNavigation (navigation/run_navigation.h), with the same controllers'
// names, settings and recovery rules:
//  - the planner: OMPL in R3 on the belief's octree (a sphere in FCL), the
//    remaining path re-checked after every scan and replanned when it turns
//    invalid; it has recovered once a trip to the goal after the change is
//    flown within the recovery tolerance of the optimum from where the trip
//    began (the truth's 26-connected A* over 0.2 m cubes), trips after the
//    first starting again from the start;
//  - the learners: subgoal Q-learning over the cubes, pre-trained to mastery;
//    recovered once the greedy route flies from the start to the goal on the
//    truth in at most the fewest subgoals a belief of the scenario's
//    resolution can prove clear, `mastery_streak` evaluations in a row;
//  - the hybrid: a learner whose values the planner's route over the belief
//    re-seeds at the first Om event after the change (navigation/
//    value_prior.h).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mapping/world_model.h"
#include "navigation/belief_cube_change.h"
#include "navigation/flight_scenario.h"
#include "navigation/run_navigation.h"

namespace volohm::navigation {

class FlightWorld;

struct FlightOptions {
  FlightScenario scenario;
  // Everything else, as `navigate` takes it on the ground (its scenario is
  // not read). Planner controllers take OMPL's planners; the recovery
  // behaviours and the periodic replan are the ground's only.
  NavOptions settings;
  void Validate() const;
  int EpisodeBudget() const;
  // As NavOptions::ProgressUnits: each rule's pre-training at most, and
  // every controller's budget.
  long ProgressUnits() const;
};

struct FlightTrajectoryPoint {
  double time = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int episode = -1;  // learners: the episode; planners: the trip (0: the
                     // change's)
};

// An Om event in flight and its verdict: a detection when one of its cubes
// is within one cube of a cube the change turned (after the change), a false
// alarm otherwise.
struct FlightEventRecord {
  double time = 0;  // simulated seconds
  bool after_change = false;
  bool detection = false;
  std::vector<core::Cell3> cells;
  std::vector<uint8_t> turned_blocked;  // per cube: 1 blocked, 0 free
};

struct FlightControllerResult {
  NavController controller;
  bool mastered = false;  // learners: before the change (planners: true)
  int pre_episodes = 0;
  bool recovered = false;
  double change_time = NAN;    // simulated seconds
  double recovery_time = NAN;  // simulated seconds from the change
  double post_time = NAN;      // from the change to the end of the run
  int recovery_episodes = -1;  // learners
  int hazards = 0;             // learners, after the change
  long collisions = 0;         // after the change
  // Metres, at recovery (or at the end): learners, the greedy route from the
  // start; planners, the trip that recovered (or the last). Against the
  // truth's optimum from where that route began.
  double path_length = NAN;
  double optimal_length = NAN;
  // Om events: the first detection's latency (NaN: none), false alarms
  // before and after the change.
  double detection_latency = NAN;
  int detections = 0;
  int false_alarms_before = 0;
  int false_alarms_after = 0;
  long scans_before = 0;  // scans of the static volume
  double compute_ms = 0;
  double sensing_ms = 0;
  double mapping_ms = 0;
  double checking_ms = 0;
  double planning_ms = 0;
  int decisions = 0;  // subgoals chosen (learners), pieces flown (planners)
  int replans = 0;    // planners, after the change
  int trips = 0;      // planners: trips flown after the change
  std::vector<NavEpisodeRecord> episodes;
  std::vector<FlightEventRecord> events;
  std::vector<FlightTrajectoryPoint> trajectory;
  std::vector<Eigen::Vector3d> route_before;  // world metres
  std::vector<Eigen::Vector3d> route_after;
  std::vector<BeliefCubeChange> belief_changes;  // the world's belief_log()
  // The belief at the end, when NavOptions::keep_beliefs asks for it.
  std::shared_ptr<const mapping::WorldModel> belief_after;
};

struct FlightResult {
  FlightOptions options;
  // The truth's optimum from the start, metres (26-connected A* over 0.2 m
  // cubes), and in the learner's subgoals (fewest cube moves a belief of the
  // scenario's resolution can prove clear: navigation/flight_controllers.h),
  // before and after the change.
  double optimal_before = NAN;
  double optimal_after = NAN;
  int subgoals_before = -1;
  int subgoals_after = -1;
  Eigen::Vector3d start_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_point = Eigen::Vector3d::Zero();
  // The cubes the truth blocks (FlightWorld::TrueBlockedCells).
  core::Grid3<uint8_t> truth_before;
  core::Grid3<uint8_t> truth_after;
  std::vector<FlightControllerResult> controllers;
};

// Throws InputError, naming the scenario, when its start or goal cube is not
// free on the truth, or no route of cubes leads from one to the other before
// the events (or after them, unless the scenario says expect_recovery: false):
// a run that could not succeed, refused before anything runs (navigate,
// compare and tune; RequireFeasible's counterpart).
void RequireFlyable(const FlightScenario& scenario);
// Why RequireFlyable refuses the scenario of `before` (`after`: a fork of it
// with the events applied), or nothing. The dry run prints it.
std::optional<std::string> FlightRefusal(const FlightWorld& before,
                                         const FlightWorld& after);

// As RunNavigation: progress in episodes, controllers on up to `threads`
// threads with results that do not depend on it.
FlightResult RunFlight(const FlightOptions& options,
                       const std::function<void(long)>& progress = {},
                       int threads = 1);

}  // namespace volohm::navigation
