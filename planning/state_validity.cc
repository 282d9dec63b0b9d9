#include "planning/state_validity.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include "core/check.h"
#include "mapping/world_model.h"

namespace volohm::planning {

namespace {

// FCL's octree over the world model's, read in place: an aliasing pointer that
// does not own it (the world model owns the octree and outlives the checker).
std::shared_ptr<fcl::OcTreed> FclOctreeOf(const mapping::WorldModel& model) {
  return std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(
      std::shared_ptr<const octomap::OcTree>(), &model.octree()));
}

// Whether `robot`, placed at `at`, touches an occupied voxel.
bool Collides(fcl::CollisionObjectd& robot, fcl::CollisionObjectd& octree,
              const fcl::Vector3d& at) {
  robot.setTranslation(at);
  robot.computeAABB();
  fcl::CollisionRequestd request;  // one contact is enough: yes or no
  fcl::CollisionResultd result;
  fcl::collide(&robot, &octree, request, result);
  return result.isCollision();
}

}  // namespace

void RobotShape::Validate() const {
  // Motions are checked every 0.398 radii: a radius below a millimetre would
  // make any path millions of checks.
  VOLOHM_THROW_UNLESS(radius >= kMinRobotRadius && radius <= kMaxRobotRadius,
                      "robot radius = " << radius << " m, expected ["
                                        << kMinRobotRadius << ", "
                                        << kMaxRobotRadius << "] metres");
  VOLOHM_THROW_UNLESS(
      std::isfinite(z_min) && std::isfinite(z_max) && z_max > z_min,
      "robot height band [" << z_min << ", " << z_max
                            << "], expected z_min < z_max");
}

struct OctreeCollisionChecker::Impl {
  explicit Impl(const mapping::WorldModel& model, const RobotShape& robot)
      : octree(FclOctreeOf(model)),
        octree_object(octree),
        robot_object(std::make_shared<fcl::Cylinderd>(
            robot.radius, robot.z_max - robot.z_min)),
        z_centre(0.5 * (robot.z_min + robot.z_max)) {}

  std::shared_ptr<fcl::OcTreed> octree;
  fcl::CollisionObjectd octree_object;
  fcl::CollisionObjectd robot_object;
  double z_centre;
};

OctreeCollisionChecker::OctreeCollisionChecker(const mapping::WorldModel& model,
                                               const RobotShape& robot)
    : robot_(robot), model_(model) {
  robot.Validate();
  impl_ = std::make_unique<Impl>(model, robot);
}

OctreeCollisionChecker::~OctreeCollisionChecker() = default;

bool OctreeCollisionChecker::IsValid(const Eigen::Vector2d& xy) const {
  if (!xy.allFinite()) return false;
  if (impl_->octree->getRoot() == nullptr) return true;
  ++queries_;
  return !Collides(impl_->robot_object, impl_->octree_object,
                   fcl::Vector3d(xy.x(), xy.y(), impl_->z_centre));
}

struct OctreeSphereChecker::Impl {
  Impl(const mapping::WorldModel& model, double radius)
      : octree(FclOctreeOf(model)),
        octree_object(octree),
        robot_object(std::make_shared<fcl::Sphered>(radius)) {}
  std::shared_ptr<fcl::OcTreed> octree;
  fcl::CollisionObjectd octree_object;
  fcl::CollisionObjectd robot_object;
};

OctreeSphereChecker::OctreeSphereChecker(const mapping::WorldModel& model,
                                         double radius)
    : radius_(radius) {
  VOLOHM_THROW_UNLESS(radius >= kMinRobotRadius && radius <= kMaxRobotRadius,
                      "drone radius = " << radius << " m, expected ["
                                        << kMinRobotRadius << ", "
                                        << kMaxRobotRadius << "] metres");
  impl_ = std::make_unique<Impl>(model, radius);
}

OctreeSphereChecker::~OctreeSphereChecker() = default;

bool OctreeSphereChecker::IsValid(const Eigen::Vector3d& xyz) const {
  if (!xyz.allFinite()) return false;
  if (impl_->octree->getRoot() == nullptr) return true;
  ++queries_;
  return !Collides(impl_->robot_object, impl_->octree_object,
                   fcl::Vector3d(xyz.x(), xyz.y(), xyz.z()));
}

}  // namespace volohm::planning
