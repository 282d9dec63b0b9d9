#include "mapping/change_detector_3d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"

namespace volohm::mapping {
namespace {

// An 8 m x 8 m x 4 m volume in cubes of 0.5 m, from 0.1 m above the floor.
// Every face in these rooms lies 0.05 m (2.5 range-noise SDs) or more inside
// a cube: a face on a cube's boundary, which is a voxel boundary too, smears
// by noise into the next cube (the detector's resolution limit, as in 2D).
CellFrame3d Volume() {
  CellFrame3d f;
  f.origin = {0, 0, 0.1};
  f.cell_size = 0.5;
  f.layers = 8;
  f.rows = 16;
  f.cols = 16;
  return f;
}

// A room with two shelves of different heights and a beam in mid-air.
GroundTruthWorld Room() {
  GroundTruthWorld world;
  world.AddBox({{-0.2, -0.2, -0.2}, {8.2, 8.2, 0.0}});     // floor
  world.AddBox({{2.05, 1.05, 0.0}, {2.45, 3.45, 1.45}});   // a low shelf
  world.AddBox({{5.55, 4.05, 0.0}, {5.95, 6.95, 2.85}});   // a tall one
  world.AddBox({{3.05, 5.55, 2.25}, {4.95, 5.95, 2.45}});  // a beam
  return world;
}

// A drone's patrol: eight places at two heights, each looking at the room's
// centre, with a noisy depth camera.
struct Patrol {
  DepthCameraOptions camera;
  Patrol() {
    camera.rows = 24;
    camera.cols = 32;
    camera.horizontal_fov = 1.4;
    camera.vertical_fov = 1.0;
    camera.max_range = 10;
    camera.range_noise_sd = 0.02;
  }
  Scan Look(const GroundTruthWorld& world, int step, core::Rng& rng) {
    const double a = 2 * M_PI * (step % 8) / 8;
    const double x = 4 + 3.2 * std::cos(a), y = 4 + 3.2 * std::sin(a);
    const double altitude = step % 16 < 8 ? 1.2 : 2.8;
    camera.pitch = altitude > 2 ? 0.3 : 0.0;
    return ScanDepthCamera(world, {x, y, std::atan2(4 - y, 4 - x)},
                           altitude - camera.mount_height, camera, rng);
  }
};

TEST(ChangeDetector3d, AStaticVolumeScannedFromManyPosesGivesNoEvent) {
  const GroundTruthWorld world = Room();
  WorldModel model;
  ChangeDetector3d detector(Volume());
  Patrol patrol;
  core::Rng rng(3);
  int events = 0;
  for (int step = 0; step < 96; ++step) {
    events +=
        detector
            .Observe(model, model.Insert(patrol.Look(world, step, rng)), step)
            .has_value();
  }
  EXPECT_EQ(events, 0);
  // It did learn the room: the shelves' cubes are blocked.
  EXPECT_EQ(detector.state({1, 8, 11}), CellState::kBlocked);
}

TEST(ChangeDetector3d, ABoxInMidAirGivesOneEventWithItsCells) {
  GroundTruthWorld world = Room();
  WorldModel model;
  ChangeDetector3d detector(Volume());
  Patrol patrol;
  core::Rng rng(4);
  for (int step = 0; step < 48; ++step) {
    ASSERT_FALSE(
        detector.Observe(model, model.Insert(patrol.Look(world, step, rng)), 0))
        << "a false alarm at step " << step;
  }
  // A 0.4 m box appears 1.65-2.05 m above the room's centre: in cube
  // (3, 8, 8).
  const Box box{{4.05, 4.05, 1.65}, {4.45, 4.45, 2.05}};
  world.AddBox(box);
  detector.NoteTrueChange(48);
  std::vector<OmEvent3d> events;
  for (int step = 48; step < 96; ++step) {
    if (auto e = detector.Observe(
            model, model.Insert(patrol.Look(world, step, rng)), step)) {
      events.push_back(*e);
    }
  }
  ASSERT_EQ(events.size(), 1u);
  const OmEvent3d& e = events[0];
  EXPECT_GE(e.latency(), 0);
  EXPECT_GE(e.voxels, 5);
  // Every cell it names is blocked and touches the box (its own cube or a
  // face neighbour the box's faces smear into); its own cube is among them.
  for (const CellChange3& c : e.cells) {
    EXPECT_TRUE(c.blocked) << c.cell;
    EXPECT_LE(std::abs(c.cell.layer - 3) + std::abs(c.cell.row - 8) +
                  std::abs(c.cell.col - 8),
              1)
        << c.cell;
  }
  EXPECT_TRUE(
      std::any_of(e.cells.begin(), e.cells.end(), [](const CellChange3& c) {
        return c.cell == core::Cell3{3, 8, 8};
      }));
}

TEST(ChangeDetector3d, ForgottenCellsAreUnknownAgain) {
  const GroundTruthWorld world = Room();
  WorldModel model;
  ChangeDetector3d detector(Volume());
  Patrol patrol;
  core::Rng rng(5);
  for (int step = 0; step < 16; ++step) {
    detector.Observe(model, model.Insert(patrol.Look(world, step, rng)), step);
  }
  ASSERT_EQ(detector.state({1, 8, 11}), CellState::kBlocked);
  detector.Forget({{1, 8, 11}, {99, 0, 0}});  // one outside is ignored
  EXPECT_EQ(detector.state({1, 8, 11}), CellState::kUnknown);
}

}  // namespace
}  // namespace volohm::mapping
