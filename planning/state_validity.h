// What a planner asks of the world: is the robot clear of obstacles where it
// stands? A ground robot is a vertical cylinder at a point of the plane (x, y
// in metres, the world frame of mapping/); a drone is a sphere at a point in
// space (x, y, z).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "mapping/height_band.h"

namespace volohm::mapping {
class WorldModel;
}

namespace volohm::planning {

// The radii a robot may have, metres.
inline constexpr double kMinRobotRadius = 1e-3;
inline constexpr double kMaxRobotRadius = 1e3;

struct RobotShape {
  double radius = 0.25;  // metres, in [kMinRobotRadius, kMaxRobotRadius]
  // The height band the body occupies, metres; obstacles outside it (the
  // floor, a ceiling, an overhang above the robot) do not collide.
  double z_min = mapping::kDefaultBandZMin;
  double z_max = mapping::kDefaultBandZMax;
  void Validate() const;
};

// The house interface for validity (OMPL's StateValidityChecker): one call.
class StateValidityChecker {
 public:
  virtual ~StateValidityChecker() = default;
  virtual bool IsValid(const Eigen::Vector2d& xy) const = 0;
};

// The robot's cylinder against the world model's octree, in FCL. The FCL octree
// reads the world model's octree in place, so an insertion is seen by the next
// check with no rebuild. Unknown space is free (FCL's default with cost off:
// the planner is optimistic about what it has not seen). An empty octree is
// never queried (FCL crashes on one): every point is then valid. Not
// thread-safe: one checker per thread.
class OctreeCollisionChecker : public StateValidityChecker {
 public:
  // Borrows `model`, which must outlive the checker.
  OctreeCollisionChecker(const mapping::WorldModel& model,
                         const RobotShape& robot);
  ~OctreeCollisionChecker() override;

  bool IsValid(const Eigen::Vector2d& xy) const override;

  const RobotShape& robot() const { return robot_; }
  // FCL queries made so far (points skipped on an empty octree are not
  // counted).
  long queries() const { return queries_; }

 private:
  struct Impl;
  RobotShape robot_;
  const mapping::WorldModel& model_;
  std::unique_ptr<Impl> impl_;
  mutable long queries_ = 0;
};

// The same question in flight: one call on a point in space, metres.
class StateValidityChecker3d {
 public:
  virtual ~StateValidityChecker3d() = default;
  virtual bool IsValid(const Eigen::Vector3d& xyz) const = 0;
};

// A drone's sphere (radius in [kMinRobotRadius, kMaxRobotRadius] metres)
// against the world model's octree in FCL, on the terms of
// OctreeCollisionChecker: the octree read in place, unknown space free, an
// empty octree never queried, one checker per thread.
class OctreeSphereChecker : public StateValidityChecker3d {
 public:
  // Borrows `model`, which must outlive the checker.
  OctreeSphereChecker(const mapping::WorldModel& model, double radius);
  ~OctreeSphereChecker() override;

  bool IsValid(const Eigen::Vector3d& xyz) const override;

  double radius() const { return radius_; }
  long queries() const { return queries_; }

 private:
  struct Impl;
  double radius_;
  std::unique_ptr<Impl> impl_;
  mutable long queries_ = 0;
};

}  // namespace volohm::planning
