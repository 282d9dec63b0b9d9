// Motion and path checks at a stated resolution, independent of any planner:
// the contract tests and the replanner use them to re-check a path.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planning/state_validity.h"

namespace volohm::planning {

// At most a voxel, and close enough that the robot's disc, swept between two
// checked states, misses nothing deeper than 2% of its radius: spacing d
// with r - sqrt(r^2 - d^2 / 4) = 0.02 r, so d = 2 r sqrt(1 - 0.98^2) = 0.398 r.
double AutomaticMotionResolution(double voxel, double robot_radius);

// Whether the straight motion a -> b is valid: both ends and points at most
// `resolution` metres apart along it.
bool IsMotionValid(const StateValidityChecker& checker,
                   const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double resolution);

// The same for a drone's motion in space.
bool IsMotionValid(const StateValidityChecker3d& checker,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double resolution);

// The remaining path of a robot at `position` heading for waypoint
// `next_waypoint`: the motion to that waypoint, then the path from it on.
// Returns the index of the waypoint that ends the first invalid motion, or
// nothing when the remainder is valid. `next_waypoint` past the end means
// nothing remains.
std::optional<size_t> FirstInvalidWaypoint(
    const StateValidityChecker& checker,
    const std::vector<Eigen::Vector2d>& path, size_t next_waypoint,
    const Eigen::Vector2d& position, double resolution);

}  // namespace volohm::planning
