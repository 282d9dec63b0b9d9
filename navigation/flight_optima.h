// What flight is measured against (issue 20): the truth's optima as it is
// when built, in the learner's moves and in metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/grid3.h"
#include "navigation/flight_world.h"

namespace volohm::navigation {

// The learner's moves on the truth: whether the straight flight between two
// neighbouring cubes' centres is clear for the drone's sphere, grown by
// `margin` metres (checked every motion resolution), for every cube and move
// of the scenario (26 or 6). A margin of a voxel leaves the flights a belief
// of that resolution can show clear (its occupied voxels stand up to a voxel
// beyond the true surface).
class FlightEdges {
 public:
  explicit FlightEdges(const FlightWorld& world, double margin = 0);

  // Whether move `action` (core::Moves3's) from cube `state` stays in the
  // frame and is flyable.
  bool Clear(int state, int action) const {
    return clear_[static_cast<size_t>(state) * actions_ + action] != 0;
  }
  // The fewest subgoals from `from` to `to` by clear moves; -1 when cut off.
  int FewestSubgoals(core::Cell3 from, core::Cell3 to) const;
  const core::Grid3<uint8_t>& blocked() const { return blocked_; }

 private:
  core::Grid3<uint8_t> blocked_;  // the cubes whose centre collides
  int actions_ = 0;
  std::vector<uint8_t> clear_;  // by state, then action
};

// The metres of the truth's shortest flight to the goal: 26-connected A* over
// fine cubes of at most 0.2 m (the cube size over a whole number; a fine cube
// blocked where the sphere at its centre collides), from the fine cube
// holding a point. Any-angle flights may be a few percent shorter.
class FineOptimum {
 public:
  explicit FineOptimum(const FlightWorld& world);
  // NaN when cut off or outside the frame.
  double LengthFrom(const Eigen::Vector3d& from) const;
  double fine_cube() const { return h_; }

 private:
  Eigen::Vector3d origin_;
  double h_ = 0.2;
  core::Grid3<uint8_t> blocked_;
  Eigen::Vector3d goal_;
};

}  // namespace volohm::navigation
