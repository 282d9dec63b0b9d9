// The simulated drone in its volume (issue 20), the 3D counterpart of
// NavWorld (navigation/nav_world.h): the ground truth it never reads (trunks,
// boxes, a scanned octree, the floor), its 3D lidar or depth camera, the
// OctoMap belief with 3D change detection, the cubes of the abstraction over
// the belief, and the FCL sphere checker that plans against the belief.
// Flights are straight: checked on the belief first, then flown against the
// ground truth, where a collision stops the drone and is counted.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "core/grid3.h"
#include "core/rng.h"
#include "mapping/change_detector_3d.h"
#include "mapping/grid_abstraction_3d.h"
#include "mapping/ground_truth_world.h"
#include "mapping/world_model.h"
#include "navigation/belief_cube_change.h"
#include "navigation/flight_scenario.h"
#include "planning/state_validity.h"

namespace volohm::navigation {

struct FlightMoveResult {
  enum class Outcome {
    kArrived,
    kInfeasible,  // the belief says the flight collides: not attempted
    kCollision,   // the ground truth stopped the drone on the way
  };
  Outcome outcome = Outcome::kArrived;
  double distance = 0;                     // metres flown
  std::vector<mapping::OmEvent3d> events;  // confirmed by this flight's scans
};

class FlightWorld {
 public:
  // The belief starts empty: the drone knows only what it will scan. Throws
  // InputError when the start or goal cube is not free on the truth.
  FlightWorld(const FlightScenario& scenario, uint64_t seed);
  ~FlightWorld();
  FlightWorld& operator=(const FlightWorld&) = delete;

  // An independent copy of everything (truth, belief, noise stream, clocks).
  std::unique_ptr<FlightWorld> Fork() const;

  const FlightScenario& scenario() const { return scenario_; }
  const mapping::CellFrame3d& frame() const { return scenario_.frame; }
  Eigen::Vector3d Centre(core::Cell3 cell) const {
    return frame().Centre(cell);
  }

  const Eigen::Vector3d& position() const { return position_; }
  double time() const { return time_; }          // simulated seconds
  double odometer() const { return odometer_; }  // metres flown so far
  // Puts the drone at `p`, facing the goal (an episode's or a trip's start).
  void Teleport(const Eigen::Vector3d& p);

  // One sweep of the sensor from where the drone hovers, into the belief; the
  // abstraction and the change detector see its changes.
  std::optional<mapping::OmEvent3d> Scan();
  // Flies straight to `target`, scanning every `scan_spacing` metres and on
  // arrival; simulated time advances by distance over speed.
  FlightMoveResult MoveTo(const Eigen::Vector3d& target);
  // Whether the straight flight is clear on the belief.
  bool FeasibleOnBelief(const Eigen::Vector3d& from,
                        const Eigen::Vector3d& to) const;

  // Applies the scenario's events to the ground truth, now.
  void ApplyEvents();
  bool events_applied() const { return events_applied_; }
  core::Cell3 goal() const { return goal_; }

  // The cubes as they truly are (1: the drone's sphere at the centre
  // collides), for optima.
  core::Grid3<uint8_t> TrueBlockedCells() const;
  // The truth at `h`-metre cubes over the frame (1: the sphere at the centre
  // collides), for the planner's optimum; `h` divides the cell size.
  core::Grid3<uint8_t> TrueBlockedFine(double h) const;

  const mapping::WorldModel& belief() const { return belief_; }
  const mapping::GridAbstraction3d& abstraction() const {
    return *abstraction_;
  }
  // Every change of the abstraction's cubes so far, in time order, from all
  // unknown: enough to rebuild it at any moment (the replay).
  const std::vector<BeliefCubeChange>& belief_log() const {
    return belief_log_;
  }
  const planning::StateValidityChecker3d& checker() const { return *checker_; }
  const mapping::GroundTruthWorld& truth() const { return truth_; }
  double motion_resolution() const { return motion_resolution_; }
  long scans() const { return scans_; }
  long collisions() const { return collisions_; }

  // Wall time by stage, as NavWorld::Timings.
  struct Timings {
    double sensing_ms = 0;
    double mapping_ms = 0;
    double checking_ms = 0;
  };
  const Timings& timings() const { return timings_; }

 private:
  FlightWorld(const FlightWorld& other);  // for Fork
  void MakeChecker();
  // The lidar's sweep from where the drone hovers.
  mapping::Scan LidarSweep();
  // Turns the heading towards `point`, unless it lies straight above or
  // below.
  void FaceTowards(const Eigen::Vector3d& point);

  FlightScenario scenario_;
  core::Rng rng_;
  mapping::GroundTruthWorld truth_;
  std::shared_ptr<const mapping::WorldModel> static_octree_;
  std::vector<int> box_ids_;  // the truth's id of each scenario box
  mapping::WorldModel belief_;
  std::vector<BeliefCubeChange> belief_log_;
  // The lidar's true ranges by where it hovered, since the truth last
  // changed; bounded as NavWorld's.
  std::map<std::tuple<double, double, double>, mapping::TrueRanges>
      true_ranges_;
  mapping::ChangeDetector3d detector_;
  std::unique_ptr<mapping::GridAbstraction3d> abstraction_;
  std::unique_ptr<planning::StateValidityChecker3d> checker_;
  double motion_resolution_ = 0.1;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  double heading_ = 0;  // radians: where a depth camera looks
  double time_ = 0;
  double odometer_ = 0;
  core::Cell3 goal_;
  bool events_applied_ = false;
  long scans_ = 0;
  long collisions_ = 0;
  Timings timings_;
};

}  // namespace volohm::navigation
