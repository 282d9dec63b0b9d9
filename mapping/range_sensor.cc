#include "mapping/range_sensor.h"

#include <cmath>

#include "core/check.h"

namespace volohm::mapping {
namespace {

void ValidateCommon(const char* name, double max_range, double noise,
                    double dropout) {
  VOLOHM_THROW_UNLESS(
      std::isfinite(max_range) && max_range > 0,
      name << ".max_range = " << max_range << " is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(noise) && noise >= 0,
      name << ".range_noise_sd = " << noise << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(dropout) && dropout >= 0 && dropout < 1,
      name << ".dropout = " << dropout << " is invalid; expected [0, 1)");
}

// Files one beam's measurement of a surface at `range` (nothing: none within
// max range) in `scan`, with noise drawn from `rng`.
void Measure(const std::optional<double>& range,
             const Eigen::Vector3d& direction, double noise_sd, core::Rng& rng,
             Scan& scan) {
  if (!range) {
    scan.misses.push_back(scan.origin + scan.max_range * direction);
    return;
  }
  double measured = *range + (noise_sd > 0 ? noise_sd * rng.Normal() : 0.0);
  measured = std::max(0.0, measured);
  if (measured > scan.max_range) {
    scan.misses.push_back(scan.origin + scan.max_range * direction);
  } else {
    scan.hits.push_back(scan.origin + measured * direction);
  }
}

// The unit direction at `elevation` above the plane and `azimuth` from the x
// axis, radians.
Eigen::Vector3d BeamDirection(double elevation, double azimuth) {
  return {std::cos(elevation) * std::cos(azimuth),
          std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

// Casts one beam and files its result in `scan`.
void Beam(const GroundTruthWorld& world, const Eigen::Vector3d& direction,
          double noise_sd, double dropout, core::Rng& rng, Scan& scan) {
  if (dropout > 0 && rng.Bernoulli(dropout)) return;
  Measure(world.CastRay(scan.origin, direction, scan.max_range), direction,
          noise_sd, rng, scan);
}

// The lidar's beam directions from `pose`, in beam order.
template <class Visit>
void ForEachLidarBeam(const Pose2& pose, const LidarOptions& options,
                      Visit&& visit) {
  const bool full_circle = options.field_of_view >= 2 * M_PI - 1e-12;
  const double step =
      full_circle ? options.field_of_view / options.beams
                  : options.field_of_view / std::max(1, options.beams - 1);
  const double first =
      pose.yaw - (full_circle ? 0.0 : options.field_of_view / 2);
  for (int i = 0; i < options.beams; ++i) {
    const double angle = first + i * step;
    visit(i, Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0));
  }
}

Eigen::Vector3d LidarOrigin(const Pose2& pose, double floor_z,
                            const LidarOptions& options) {
  return {pose.x, pose.y, floor_z + options.mount_height};
}

// The 3D lidar's beam directions from `pose`, ring by ring from the lowest.
template <class Visit>
void ForEachLidar3dBeam(const Pose2& pose, const Lidar3dOptions& options,
                        Visit&& visit) {
  for (int ring = 0; ring < options.rings; ++ring) {
    const double elevation =
        options.rings == 1
            ? 0.0
            : options.vertical_fov *
                  (static_cast<double>(ring) / (options.rings - 1) - 0.5);
    for (int i = 0; i < options.beams; ++i) {
      visit(BeamDirection(elevation, pose.yaw + 2 * M_PI * i / options.beams));
    }
  }
}

Eigen::Vector3d Lidar3dOrigin(const Pose2& pose, double floor_z,
                              const Lidar3dOptions& options) {
  return {pose.x, pose.y, floor_z + options.mount_height};
}

}  // namespace

void LidarOptions::Validate() const {
  VOLOHM_THROW_UNLESS(beams > 0 && beams <= kMaxLidarBeams,
                      "lidar.beams = " << beams << " is invalid; expected [1, "
                                       << kMaxLidarBeams << "]");
  VOLOHM_THROW_UNLESS(std::isfinite(mount_height),
                      "lidar.mount_height = " << mount_height
                                              << " is invalid; expected "
                                                 "finite metres");
  VOLOHM_THROW_UNLESS(
      std::isfinite(field_of_view) && field_of_view > 0 &&
          field_of_view <= 2 * M_PI,
      "lidar.field_of_view = " << field_of_view
                               << " is invalid; expected (0, 2 pi] radians");
  ValidateCommon("lidar", max_range, range_noise_sd, dropout);
}

void DepthCameraOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      rows > 0 && cols > 0 && static_cast<long>(rows) * cols <= kMaxDepthPixels,
      "depth.rows x cols = " << rows << " x " << cols
                             << " is invalid; expected at least 1 x 1 and at "
                                "most "
                             << kMaxDepthPixels << " pixels");
  VOLOHM_THROW_UNLESS(std::isfinite(mount_height),
                      "depth.mount_height = " << mount_height
                                              << " is invalid; expected "
                                                 "finite metres");
  VOLOHM_THROW_UNLESS(vertical_fov > 0 && vertical_fov < M_PI &&
                          horizontal_fov > 0 && horizontal_fov < M_PI,
                      "depth fields of view "
                          << vertical_fov << " x " << horizontal_fov
                          << " are invalid; expected (0, pi) radians");
  VOLOHM_THROW_UNLESS(std::abs(pitch) <= M_PI / 2,
                      "depth.pitch = " << pitch
                                       << " is invalid; expected radians in "
                                          "[-pi/2, pi/2]");
  ValidateCommon("depth", max_range, range_noise_sd, dropout);
}

void Lidar3dOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      rings > 0 && beams > 0 &&
          static_cast<long>(rings) * beams <= kMaxDepthPixels,
      "lidar3d.rings x beams = " << rings << " x " << beams
                                 << " is invalid; expected at least 1 x 1 "
                                    "and at most "
                                 << kMaxDepthPixels << " beams");
  VOLOHM_THROW_UNLESS(std::isfinite(mount_height),
                      "lidar3d.mount_height = " << mount_height
                                                << " is invalid; expected "
                                                   "finite metres");
  VOLOHM_THROW_UNLESS(
      vertical_fov >= 0 && vertical_fov < M_PI &&
          (vertical_fov > 0 || rings == 1),
      "lidar3d.vertical_fov = " << vertical_fov
                                << " is invalid; expected [0, pi) radians, "
                                   "above 0 for more than one ring");
  ValidateCommon("lidar3d", max_range, range_noise_sd, dropout);
}

Scan ScanLidar3d(const GroundTruthWorld& world, const Pose2& pose,
                 double floor_z, const Lidar3dOptions& options,
                 core::Rng& rng) {
  return Lidar3dScanFromRanges(Lidar3dTrueRanges(world, pose, floor_z, options),
                               pose, floor_z, options, rng);
}

TrueRanges Lidar3dTrueRanges(const GroundTruthWorld& world, const Pose2& pose,
                             double floor_z, const Lidar3dOptions& options) {
  options.Validate();
  const Eigen::Vector3d origin = Lidar3dOrigin(pose, floor_z, options);
  TrueRanges ranges;
  ranges.reserve(static_cast<size_t>(options.rings) * options.beams);
  ForEachLidar3dBeam(pose, options, [&](const Eigen::Vector3d& d) {
    ranges.push_back(world.CastRay(origin, d, options.max_range));
  });
  return ranges;
}

Scan Lidar3dScanFromRanges(const TrueRanges& ranges, const Pose2& pose,
                           double floor_z, const Lidar3dOptions& options,
                           core::Rng& rng) {
  options.Validate();
  VOLOHM_THROW_UNLESS(static_cast<long>(ranges.size()) ==
                          static_cast<long>(options.rings) * options.beams,
                      ranges.size() << " true ranges for a 3D lidar of "
                                    << options.rings << " x " << options.beams
                                    << " beams; expected one per beam");
  Scan scan;
  scan.origin = Lidar3dOrigin(pose, floor_z, options);
  scan.max_range = options.max_range;
  size_t i = 0;
  ForEachLidar3dBeam(pose, options, [&](const Eigen::Vector3d& d) {
    const std::optional<double>& range = ranges[i++];
    if (options.dropout > 0 && rng.Bernoulli(options.dropout)) return;
    Measure(range, d, options.range_noise_sd, rng, scan);
  });
  return scan;
}

Scan ScanLidar(const GroundTruthWorld& world, const Pose2& pose, double floor_z,
               const LidarOptions& options, core::Rng& rng) {
  return LidarScanFromRanges(LidarTrueRanges(world, pose, floor_z, options),
                             pose, floor_z, options, rng);
}

TrueRanges LidarTrueRanges(const GroundTruthWorld& world, const Pose2& pose,
                           double floor_z, const LidarOptions& options) {
  options.Validate();
  const Eigen::Vector3d origin = LidarOrigin(pose, floor_z, options);
  TrueRanges ranges(options.beams);
  ForEachLidarBeam(pose, options, [&](int i, const Eigen::Vector3d& d) {
    ranges[i] = world.CastRay(origin, d, options.max_range);
  });
  return ranges;
}

Scan LidarScanFromRanges(const TrueRanges& ranges, const Pose2& pose,
                         double floor_z, const LidarOptions& options,
                         core::Rng& rng) {
  options.Validate();
  VOLOHM_THROW_UNLESS(static_cast<int>(ranges.size()) == options.beams,
                      ranges.size()
                          << " true ranges for a lidar of " << options.beams
                          << " beams; expected one per beam");
  Scan scan;
  scan.origin = LidarOrigin(pose, floor_z, options);
  scan.max_range = options.max_range;
  ForEachLidarBeam(pose, options, [&](int i, const Eigen::Vector3d& d) {
    if (options.dropout > 0 && rng.Bernoulli(options.dropout)) return;
    Measure(ranges[i], d, options.range_noise_sd, rng, scan);
  });
  return scan;
}

Scan ScanDepthCamera(const GroundTruthWorld& world, const Pose2& pose,
                     double floor_z, const DepthCameraOptions& options,
                     core::Rng& rng) {
  options.Validate();
  Scan scan;
  scan.origin = Eigen::Vector3d(pose.x, pose.y, floor_z + options.mount_height);
  scan.max_range = options.max_range;
  for (int r = 0; r < options.rows; ++r) {
    const double elevation =
        -options.pitch +
        options.vertical_fov * (0.5 - (r + 0.5) / options.rows);
    for (int c = 0; c < options.cols; ++c) {
      const double azimuth =
          pose.yaw + options.horizontal_fov * (0.5 - (c + 0.5) / options.cols);
      Beam(world, BeamDirection(elevation, azimuth), options.range_noise_sd,
           options.dropout, rng, scan);
    }
  }
  return scan;
}

}  // namespace volohm::mapping
