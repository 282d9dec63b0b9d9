#include "planning/path_check.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace volohm::planning {

double AutomaticMotionResolution(double voxel, double robot_radius) {
  return std::min(voxel, 2 * robot_radius * std::sqrt(1 - 0.98 * 0.98));
}

namespace {

template <class Checker, class Point>
bool MotionValid(const Checker& checker, const Point& a, const Point& b,
                 double resolution) {
  VOLOHM_THROW_UNLESS(resolution > 0,
                      "motion resolution = " << resolution << ", expected > 0");
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  for (int i = 0; i <= steps; ++i) {
    if (!checker.IsValid(a + (b - a) * (static_cast<double>(i) / steps))) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool IsMotionValid(const StateValidityChecker& checker,
                   const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double resolution) {
  return MotionValid(checker, a, b, resolution);
}

bool IsMotionValid(const StateValidityChecker3d& checker,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double resolution) {
  return MotionValid(checker, a, b, resolution);
}

std::optional<size_t> FirstInvalidWaypoint(
    const StateValidityChecker& checker,
    const std::vector<Eigen::Vector2d>& path, size_t next_waypoint,
    const Eigen::Vector2d& position, double resolution) {
  Eigen::Vector2d from = position;
  for (size_t i = next_waypoint; i < path.size(); ++i) {
    if (!IsMotionValid(checker, from, path[i], resolution)) return i;
    from = path[i];
  }
  return std::nullopt;
}

}  // namespace volohm::planning
