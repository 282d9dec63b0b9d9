#include "mapping/range_sensor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::mapping {
namespace {

GroundTruthWorld Wall() {
  GroundTruthWorld world;
  world.AddBox({{3, -10, 0}, {4, 10, 1}});
  return world;
}

TEST(RangeSensor, LidarSeesTheWallAndMissesElsewhere) {
  LidarOptions o;
  o.beams = 4;  // 0, 90, 180, 270 degrees
  o.max_range = 8;
  core::Rng rng(1);
  const Scan scan = ScanLidar(Wall(), {0, 0, 0}, 0.0, o, rng);
  EXPECT_DOUBLE_EQ(scan.origin.z(), 0.3);
  ASSERT_EQ(scan.hits.size(), 1u);
  EXPECT_NEAR(scan.hits[0].x(), 3.0, 1e-12);
  ASSERT_EQ(scan.misses.size(), 3u);
  EXPECT_NEAR((scan.misses[0] - scan.origin).norm(), 8.0, 1e-12);
}

TEST(RangeSensor, NoiseAndDropoutAreSeeded) {
  LidarOptions o;
  o.beams = 90;
  o.field_of_view = M_PI / 2;
  o.range_noise_sd = 0.05;
  o.dropout = 0.2;
  core::Rng a(5), b(5);
  const Scan sa = ScanLidar(Wall(), {0, 0, 0}, 0.0, o, a);
  const Scan sb = ScanLidar(Wall(), {0, 0, 0}, 0.0, o, b);
  ASSERT_EQ(sa.hits.size(), sb.hits.size());
  for (size_t i = 0; i < sa.hits.size(); ++i) EXPECT_EQ(sa.hits[i], sb.hits[i]);
  EXPECT_LT(sa.hits.size() + sa.misses.size(), 90u);  // some beams dropped
  double mean_error = 0;
  for (const auto& h : sa.hits)
    mean_error += std::fabs(h.x() - 3.0) / sa.hits.size();
  EXPECT_GT(mean_error, 0.005);
  EXPECT_LT(mean_error, 0.2);
}

TEST(RangeSensor, DepthCameraLooksDownAtTheFloor) {
  GroundTruthWorld world;
  world.SetFloor(0.0);
  DepthCameraOptions o;
  o.rows = 4;
  o.cols = 4;
  o.pitch = 0.6;
  core::Rng rng(2);
  const Scan scan = ScanDepthCamera(world, {0, 0, 0}, 0.0, o, rng);
  EXPECT_EQ(scan.hits.size() + scan.misses.size(), 16u);
  ASSERT_FALSE(scan.hits.empty());
  for (const auto& h : scan.hits) EXPECT_NEAR(h.z(), 0.0, 1e-9);
}

// A drone 1 m above the floor between walls 4 m away: the level ring meets
// the walls, the lowest ring (0.5 rad down) the floor at 1 / sin(0.5) m.
TEST(RangeSensor, Lidar3dRingsSeeWallsAndTheFloor) {
  GroundTruthWorld world;
  world.SetFloor(0.0);
  world.AddBox({{4, -10, 0}, {5, 10, 5}});
  world.AddBox({{-5, -10, 0}, {-4, 10, 5}});
  Lidar3dOptions o;
  o.rings = 3;
  o.beams = 4;  // +x, +y, -x, -y
  o.vertical_fov = 1.0;
  o.max_range = 20;
  o.mount_height = 1.0;
  core::Rng rng(1);
  const Scan scan = ScanLidar3d(world, {0, 0, 0}, 0.0, o, rng);
  EXPECT_EQ(scan.origin, Eigen::Vector3d(0, 0, 1));
  // Every beam hits: the lowest ring the floor, the level ring the walls
  // along x and nothing along y (misses), the highest ring the walls (at
  // 4 / cos(0.5) m, below their tops) along x.
  int floor = 0, wall = 0;
  for (const Eigen::Vector3d& h : scan.hits) {
    if (std::abs(h.z()) < 1e-9) {
      ++floor;
      EXPECT_NEAR((h - scan.origin).norm(), 1 / std::sin(0.5), 1e-9);
    } else {
      ++wall;
      EXPECT_NEAR(std::abs(h.x()), 4, 1e-9) << h.transpose();
    }
  }
  EXPECT_EQ(floor, 4);
  EXPECT_EQ(wall, 4);
  EXPECT_EQ(scan.misses.size(), 4u);  // level and upward along y
  Lidar3dOptions bad;
  bad.vertical_fov = 0;
  EXPECT_THAT([&] { bad.Validate(); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("lidar3d.vertical_fov = 0 is invalid")));
  bad.rings = 1;
  EXPECT_NO_THROW(bad.Validate());
}

TEST(RangeSensor, OptionsValidate) {
  EXPECT_NO_THROW(LidarOptions{}.Validate());
  EXPECT_NO_THROW(DepthCameraOptions{}.Validate());
  LidarOptions o;
  o.dropout = 1.0;
  EXPECT_THAT([&] { o.Validate(); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("lidar.dropout = 1 is invalid")));
}

// A scan is its true ranges and then its noise: kept ranges give the scan
// that casting again would, draw for draw.
TEST(RangeSensor, TrueRangesThenNoiseAreTheScan) {
  LidarOptions o;
  o.beams = 90;
  o.range_noise_sd = 0.05;
  o.dropout = 0.2;
  o.max_range = 5;
  const Pose2 pose{0.5, -0.2, 0.3};
  const TrueRanges ranges = LidarTrueRanges(Wall(), pose, 0.0, o);
  ASSERT_EQ(ranges.size(), 90u);
  core::Rng a(7), b(7);
  const Scan cast = ScanLidar(Wall(), pose, 0.0, o, a);
  const Scan kept = LidarScanFromRanges(ranges, pose, 0.0, o, b);
  EXPECT_EQ(kept.hits, cast.hits);
  EXPECT_EQ(kept.misses, cast.misses);
  EXPECT_GT(kept.hits.size(), 0u);
  EXPECT_GT(kept.misses.size(), 0u);
  EXPECT_EQ(a.NextU64(), b.NextU64());  // the same draws, no more
  EXPECT_THAT([&] { LidarScanFromRanges({}, pose, 0.0, o, b); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("expected one per beam")));
}

// The same for the 3D lidar, ring by ring.
TEST(RangeSensor, Lidar3dTrueRangesThenNoiseAreTheSweep) {
  Lidar3dOptions o;
  o.rings = 5;
  o.beams = 36;
  o.range_noise_sd = 0.05;
  o.dropout = 0.2;
  o.max_range = 5;
  GroundTruthWorld world = Wall();
  world.SetFloor(0.0);
  const Pose2 pose{0.5, -0.2, 0.3};
  const TrueRanges ranges = Lidar3dTrueRanges(world, pose, 1.0, o);
  ASSERT_EQ(ranges.size(), 5u * 36u);
  core::Rng a(7), b(7);
  const Scan cast = ScanLidar3d(world, pose, 1.0, o, a);
  const Scan kept = Lidar3dScanFromRanges(ranges, pose, 1.0, o, b);
  EXPECT_EQ(kept.hits, cast.hits);
  EXPECT_EQ(kept.misses, cast.misses);
  EXPECT_GT(kept.hits.size(), 0u);
  EXPECT_GT(kept.misses.size(), 0u);
  EXPECT_EQ(a.NextU64(), b.NextU64());
  EXPECT_THAT([&] { Lidar3dScanFromRanges(TrueRanges(36), pose, 1.0, o, b); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr(
                  "36 true ranges for a 3D lidar of 5 x 36 beams")));
}

}  // namespace
}  // namespace volohm::mapping
