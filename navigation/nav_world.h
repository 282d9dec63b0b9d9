// The simulated robot in its world: the ground truth it never reads, the
// lidar, the OctoMap belief with change detection, the grid abstraction over
// the belief, and the FCL checker that plans against the belief. Motions are
// straight: checked on the belief first, then executed against the ground
// truth, where a collision stops the robot and is counted.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/grid.h"
#include "core/rng.h"
#include "mapping/change_detector.h"
#include "mapping/grid_abstraction.h"
#include "mapping/ground_truth_world.h"
#include "mapping/world_model.h"
#include "navigation/scenario.h"
#include "planning/state_validity.h"

namespace volohm::navigation {

struct MoveResult {
  enum class Outcome {
    kArrived,
    kInfeasible,  // the belief says the motion collides: not attempted
    kCollision,   // the ground truth stopped the robot on the way
  };
  Outcome outcome = Outcome::kArrived;
  double distance = 0;  // metres driven
  // Om events confirmed by the scans of this motion.
  std::vector<mapping::OmEvent> events;
};

// One abstract cell of the belief taking a new state, at a simulated time.
struct BeliefCellChange {
  double time = 0;
  core::Cell cell;
  mapping::CellState state = mapping::CellState::kUnknown;
};

class NavWorld {
 public:
  // The most lidar ranges a world keeps (16 bytes each), for the places it
  // scans from again, and the most places (a map node each).
  static constexpr long kMaxKeptBeams = 1 << 20;
  static constexpr long kMaxKeptPlaces = 1 << 14;
  static constexpr long kBytesPerKeptPlace = 128;

  // The belief starts empty: the robot knows only what it will scan.
  NavWorld(const NavScenario& scenario, uint64_t seed);
  ~NavWorld();
  NavWorld& operator=(const NavWorld&) = delete;

  // An independent copy of everything (truth, belief, sensor noise stream,
  // clocks, counters): two controllers can go on from one pre-trained state.
  std::unique_ptr<NavWorld> Fork() const;

  const NavScenario& scenario() const { return scenario_; }
  const mapping::CellFrame& frame() const { return frame_; }
  Eigen::Vector2d Centre(core::Cell cell) const;
  std::optional<core::Cell> CellAt(const Eigen::Vector2d& xy) const;

  const Eigen::Vector2d& position() const { return position_; }
  double time() const { return time_; }          // simulated seconds
  double odometer() const { return odometer_; }  // metres driven so far
  // Puts the robot at `xy` (an episode's start); no time passes.
  void Teleport(const Eigen::Vector2d& xy) { position_ = xy; }

  // One lidar scan from where the robot stands, into the belief; the
  // abstraction and the change detector see its changes. Returns the Om event
  // when one is confirmed.
  std::optional<mapping::OmEvent> Scan();

  // Drives straight to `target`, scanning every `scan_spacing` metres and on
  // arrival; simulated time advances by distance over speed.
  MoveResult MoveTo(const Eigen::Vector2d& target);

  // A recovery behaviour's clearing: the belief forgets what it knew within
  // `margin` metres of these cells' footprints, and the abstraction and the
  // change detector with it (what is seen there again is learnt, not a
  // change). No time passes. Returns the voxels forgotten.
  long Forget(const std::vector<core::Cell>& cells, double margin);
  // The same for the whole belief.
  long ForgetAll();
  // Time passes where the robot stands, without a scan.
  void Wait(double seconds) { time_ += seconds; }

  // Applies the scenario's events to the ground truth, now; the change
  // detector is told the true change time (for latencies only).
  void ApplyEvents();
  bool events_applied() const { return events_applied_; }
  // The goal cell, after a move_goal event if one was applied.
  core::Cell goal() const { return goal_; }

  // The abstract cells as they truly are (1: obstacle), for optima.
  core::Grid<uint8_t> TrueBlockedCells() const;

  const mapping::WorldModel& belief() const { return belief_; }
  // Every change of the belief's abstract cells so far, in time order, from
  // all unknown: enough to rebuild the belief at any moment (a replay).
  const std::vector<BeliefCellChange>& belief_log() const {
    return belief_log_;
  }
  const mapping::GridAbstraction& abstraction() const { return *abstraction_; }
  const planning::StateValidityChecker& checker() const { return *checker_; }
  // The robot against the ground truth (GroundTruthWorld::Collides): what a
  // path really meets, for the executor and for judging recoveries.
  const planning::StateValidityChecker& truth_checker() const {
    return *truth_checker_;
  }
  const mapping::GroundTruthWorld& truth() const { return truth_; }
  double motion_resolution() const { return motion_resolution_; }
  long scans() const { return scans_; }
  long collisions() const { return collisions_; }

  // Wall time spent so far, by stage: casting the lidar's rays (sensing);
  // inserting into the octree, updating the abstraction and the change
  // detector (mapping); checking motions on the belief in FCL and against the
  // ground truth (checking).
  struct Timings {
    double sensing_ms = 0;
    double mapping_ms = 0;
    double checking_ms = 0;
  };
  const Timings& timings() const { return timings_; }

 private:
  // Obstacles stand this far inside their cell on the sides that face free
  // cells: two lidar noise SDs, so that a face never lies on a cell boundary
  // (which is also a voxel boundary), where range noise would smear it into
  // the free neighbour's cell (mapping/change_detector.h).
  static constexpr double kObstacleInset = 0.05;

  NavWorld(const NavWorld& other);  // for Fork
  // Forgets `boxes` of the belief and `cells` in the detector, then rebuilds
  // the abstraction (a clearing changes much at once) and logs its changes.
  long ForgetBoxes(const std::vector<mapping::Box>& boxes,
                   const std::vector<core::Cell>& cells);
  // The checkers borrow the belief and the truth: built for each copy.
  void MakeCheckers();

  // Whether the straight motion is clear on the belief. A robot stopped
  // against an obstacle it had not seen stands in collision there: its
  // motion is checked from the first point clear of it, when that lies
  // within a robot radius (backing away); driving on into it is refused.
  bool FeasibleOnBelief(const Eigen::Vector2d& from,
                        const Eigen::Vector2d& to) const;

  // The box of an obstacle cell, given which cells are obstacles.
  mapping::Box CellObstacle(core::Cell cell,
                            const core::Grid<uint8_t>& blocked) const;

  NavScenario scenario_;
  mapping::CellFrame frame_;
  core::Rng rng_;
  mapping::GroundTruthWorld truth_;
  std::shared_ptr<const mapping::WorldModel> static_octree_;
  core::Grid<uint8_t> static_blocked_;  // the truth's cells before any event
  // The boxes of the cells an unblock event clears.
  std::vector<std::pair<core::Cell, int>> cell_boxes_;
  mapping::WorldModel belief_;
  std::vector<BeliefCellChange> belief_log_;
  // The lidar's true ranges by where it stood, since the truth last changed;
  // cleared when it would hold more than kMaxKeptBeams or kMaxKeptPlaces (a
  // robot that never stands in the same place twice).
  std::map<std::pair<double, double>, mapping::TrueRanges> true_ranges_;
  mapping::ChangeDetector detector_;
  std::unique_ptr<mapping::GridAbstraction> abstraction_;
  std::unique_ptr<planning::OctreeCollisionChecker> checker_;
  std::unique_ptr<planning::StateValidityChecker> truth_checker_;
  double motion_resolution_ = 0.1;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double time_ = 0;
  double odometer_ = 0;
  core::Cell goal_;
  bool events_applied_ = false;
  long scans_ = 0;
  long collisions_ = 0;
  Timings timings_;
};

}  // namespace volohm::navigation
