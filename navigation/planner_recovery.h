// What the planner controllers do when the belief holds no path to the goal,
// after Nav2's recovery behaviours: forget the belief around the robot, along
// the last route, or entirely (Nav2's costmap clearing), back off, or wait;
// each followed by a fresh scan and a new plan. The behaviours are taken in
// turn, round robin, at most `tries` times in a run (Nav2's
// number_of_retries); when none leads to a path, the run has failed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/serialize.h"
#include "mapping/change_detector.h"

namespace volohm::navigation {

class NavWorld;

enum class RecoveryBehaviour {
  kClearAround,  // forget the belief within clear_radius of the robot
  kClearRoute,   // forget it along the last route, a robot radius wide
  kClearAll,     // forget it all (Nav2's ClearEntireCostmap)
  kBackUp,       // drive backup_distance back the way it came, at most to where
                 // the last motion began (Nav2's BackUp)
  kWait,         // stand still for wait seconds (Nav2's Wait)
};

// "clear-around", "clear-route", "clear-all", "backup", "wait".
const core::EnumNames<RecoveryBehaviour>& RecoveryBehaviourNames();
const char* RecoveryBehaviourName(RecoveryBehaviour behaviour);

struct RecoveryOptions {
  std::vector<RecoveryBehaviour> behaviours = {
      RecoveryBehaviour::kClearAround, RecoveryBehaviour::kClearRoute,
      RecoveryBehaviour::kClearAll, RecoveryBehaviour::kBackUp,
      RecoveryBehaviour::kWait};
  int tries = 6;                 // behaviours run per run at most; 0: none
  double clear_radius = 1.5;     // metres: half of Nav2's 3 m local costmap
  double backup_distance = 0.3;  // metres, Nav2's BackUp default
  double wait = 5.0;             // seconds, Nav2's Wait default
  void Validate() const;
  // "clear-around,clear-route,...", or "none".
  std::string BehavioursText() const;
  // Throws InputError naming an unknown entry and the known ones.
  static std::vector<RecoveryBehaviour> ParseBehaviours(
      const std::string& list);
};

// One behaviour run, for the timeline and summary.json.
struct NavRecoveryRecord {
  double time = 0;  // simulated seconds when it began (from the run's start)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // where, world metres
  std::string behaviour;
  long voxels_forgotten = 0;
  bool path_found = false;  // whether the plan after it found a path
};

// Runs `behaviour` on `world`, then scans; Om events of the scans go to
// `events`. `last_route` is the path that was being followed (world metres),
// `came_from` the robot's previous position (for backing off). Returns the
// record with path_found still false.
NavRecoveryRecord RunRecoveryBehaviour(
    RecoveryBehaviour behaviour, const RecoveryOptions& options,
    const std::vector<Eigen::Vector2d>& last_route,
    const Eigen::Vector2d& came_from, NavWorld& world,
    std::vector<mapping::OmEvent>* events);

}  // namespace volohm::navigation
