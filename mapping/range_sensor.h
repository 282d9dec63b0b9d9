// Simulated range sensors: rays cast against the ground truth, with seeded
// Gaussian range noise and dropout. A beam that hits nothing within max range
// is kept as a max-range miss, which clears free space along it but marks
// nothing occupied (as octomap does).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/rng.h"
#include "mapping/ground_truth_world.h"

namespace volohm::mapping {

// A planar pose: position in metres, heading in radians from the x axis.
struct Pose2 {
  double x = 0;
  double y = 0;
  double yaw = 0;
};

struct Scan {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the sensor, world frame
  std::vector<Eigen::Vector3d> hits;  // surface points, world frame
  std::vector<Eigen::Vector3d>
      misses;  // ends of beams that saw nothing, at max_range
  double max_range = 0;
};

// Bounds on a scan's size (each beam is a ray cast and a ray through the
// octree): ten times the beams of a dense real lidar sweep, and of a
// 1280 x 720 depth image.
inline constexpr int kMaxLidarBeams = 100000;
inline constexpr long kMaxDepthPixels = 10 * 1280 * 720;

struct LidarOptions {
  int beams = 180;
  double field_of_view = 2 * M_PI;  // radians, centred on the heading
  double max_range = 8.0;           // metres
  double mount_height =
      0.3;  // metres above the pose (z = floor + mount height)
  double range_noise_sd = 0.0;  // metres
  double dropout = 0.0;  // probability that a beam returns nothing at all
  void Validate() const;
};

struct DepthCameraOptions {
  int rows = 24;
  int cols = 32;
  double vertical_fov = 0.8;    // radians
  double horizontal_fov = 1.2;  // radians
  double max_range = 6.0;
  double mount_height = 0.5;
  double pitch = 0.0;  // radians, positive looks down
  double range_noise_sd = 0.0;
  double dropout = 0.0;
  void Validate() const;
};

// A spinning 3D lidar (a drone's, or a Velodyne's): `rings` rings of beams at
// elevations spread evenly over the vertical field of view (one ring: level),
// each of `beams` beams spread evenly over the full circle from the heading.
struct Lidar3dOptions {
  int rings = 16;
  int beams = 360;             // per ring
  double vertical_fov = 0.52;  // radians, in [0, pi); 0 only with one ring
  double max_range = 10.0;     // metres
  double mount_height = 0.1;   // metres above the pose
  double range_noise_sd = 0.0;
  double dropout = 0.0;
  void Validate() const;
};

// One sweep from `pose` at height floor_z + mount_height, ring by ring from
// the lowest, each beam as the depth camera's (noise and dropout drawn in
// that order).
Scan ScanLidar3d(const GroundTruthWorld& world, const Pose2& pose,
                 double floor_z, const Lidar3dOptions& options, core::Rng& rng);
// The sweep's true ranges (ring by ring, as ScanLidar3d casts them) and the
// sweep they give, as LidarTrueRanges and LidarScanFromRanges for the planar
// lidar (declared below).
std::vector<std::optional<double>> Lidar3dTrueRanges(
    const GroundTruthWorld& world, const Pose2& pose, double floor_z,
    const Lidar3dOptions& options);
Scan Lidar3dScanFromRanges(const std::vector<std::optional<double>>& ranges,
                           const Pose2& pose, double floor_z,
                           const Lidar3dOptions& options, core::Rng& rng);

// One planar sweep from `pose` at height floor_z + mount_height:
// LidarScanFromRanges of LidarTrueRanges.
Scan ScanLidar(const GroundTruthWorld& world, const Pose2& pose, double floor_z,
               const LidarOptions& options, core::Rng& rng);

// What each beam of that sweep would measure without noise or dropout, in
// beam order: the distance to the first surface, or nothing within max range.
// A pure function of the world and the pose, which a caller may keep for as
// long as the world does not change.
using TrueRanges = std::vector<std::optional<double>>;
TrueRanges LidarTrueRanges(const GroundTruthWorld& world, const Pose2& pose,
                           double floor_z, const LidarOptions& options);

// The sweep those true ranges give: dropout and range noise drawn from `rng`
// beam by beam, as ScanLidar draws them.
Scan LidarScanFromRanges(const TrueRanges& ranges, const Pose2& pose,
                         double floor_z, const LidarOptions& options,
                         core::Rng& rng);

// One depth image from `pose`; rays fan out over both fields of view.
Scan ScanDepthCamera(const GroundTruthWorld& world, const Pose2& pose,
                     double floor_z, const DepthCameraOptions& options,
                     core::Rng& rng);

}  // namespace volohm::mapping
