#include "mapping/change_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "core/check.h"
#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"

namespace volohm::mapping {
namespace {

// A 10 m x 10 m room of 1 m cells with walls around it, a robot in it and a
// noisy lidar.
struct Room {
  Room() {
    core::Grid<uint8_t> blocked(10, 10, 0);
    for (int i = 0; i < 10; ++i) {
      blocked.at({0, i}) = blocked.at({9, i}) = blocked.at({i, 0}) =
          blocked.at({i, 9}) = 1;
    }
    world = GroundTruthWorld::FromGrid(blocked, {});
    lidar.beams = 360;
    lidar.range_noise_sd = 0.02;
    frame.rows = frame.cols = 10;
  }
  Scan Take() { return ScanLidar(world, pose, 0.0, lidar, rng); }

  GroundTruthWorld world;
  Pose2 pose{2.5, 5.5, 0.0};
  LidarOptions lidar;
  CellFrame frame;
  core::Rng rng{11};
};

// The room's walls with faces 5 cm (2.5 noise SDs) inside their cells, so
// that no face smears into a neighbouring cell.
GroundTruthWorld InsetWalls() {
  GroundTruthWorld world;
  world.AddBox({{0.0, 0.0, 0.0}, {0.95, 10.0, 1.0}});
  world.AddBox({{9.05, 0.0, 0.0}, {10.0, 10.0, 1.0}});
  world.AddBox({{0.0, 0.0, 0.0}, {10.0, 0.95, 1.0}});
  world.AddBox({{0.0, 9.05, 0.0}, {10.0, 10.0, 1.0}});
  return world;
}

TEST(ChangeDetectorOptions, DefaultIsValid) {
  EXPECT_NO_THROW(ChangeDetectorOptions{}.Validate());
  EXPECT_NO_THROW(CellFrame{}.Validate());
  ChangeDetectorOptions o;
  o.max_free_voxels = 2;
  EXPECT_THROW(o.Validate(), core::InputError);
}

// The documented resolution limit: a face exactly on a cell (and voxel)
// boundary smears into the neighbour, which is then reported with the cell
// itself, never anything farther.
TEST(ChangeDetector, BoundaryAlignedBoxMayAlsoReportItsNeighbour) {
  Room room;
  WorldModel model;
  ChangeDetector detector(room.frame);
  for (int i = 0; i < 20; ++i)
    detector.Observe(model, model.Insert(room.Take()), i);
  room.world.AddBox(CellBox({5, 6}, {}));
  std::vector<core::Cell> reported;
  for (int i = 20; i < 60; ++i) {
    if (auto e = detector.Observe(model, model.Insert(room.Take()), i)) {
      for (const auto& c : e->cells) reported.push_back(c.cell);
    }
  }
  EXPECT_NE(std::find(reported.begin(), reported.end(), core::Cell{5, 6}),
            reported.end());
  for (const auto& c : reported) {
    EXPECT_TRUE(c == (core::Cell{5, 6}) || c == (core::Cell{5, 5})) << c;
  }
}

TEST(ChangeDetector, NoisyScansOfAStaticWorldGiveNoEvent) {
  Room room;
  WorldModel model;
  ChangeDetector detector(room.frame);
  int events = 0;
  for (int i = 0; i < 1000; ++i) {
    room.pose.x =
        2.5 +
        0.3 * (i % 3);  // three viewpoints: the geometry of the noise varies
    events += detector.Observe(model, model.Insert(room.Take()), i).has_value();
  }
  EXPECT_EQ(events, 0);
  EXPECT_EQ(detector.state({5, 0}), CellState::kBlocked);  // the wall it sees
  EXPECT_EQ(detector.state({5, 5}), CellState::kFree);
}

TEST(ChangeDetector, AddedBoxGivesOneBlockedEventAndItsRemovalAnUnblockedOne) {
  Room room;
  WorldModel model;
  ChangeDetector detector(room.frame);
  for (int i = 0; i < 20; ++i)
    detector.Observe(model, model.Insert(room.Take()), i);

  // A pallet 2 cm inside the cell on every side, so its faces are not voxel
  // boundaries.
  const int box = room.world.AddBox({{6.02, 5.02, 0.0}, {6.98, 5.98, 1.0}});
  detector.NoteTrueChange(20);
  std::vector<OmEvent> events;
  for (int i = 20; i < 60; ++i) {
    if (auto e = detector.Observe(model, model.Insert(room.Take()), i))
      events.push_back(*e);
  }
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].cells.size(), 1u);
  EXPECT_EQ(events[0].cells[0].cell, (core::Cell{5, 6}));
  EXPECT_TRUE(events[0].cells[0].blocked);
  EXPECT_EQ(events[0].true_change_time, 20);
  EXPECT_GE(events[0].latency(), 1);  // the persistence rule: two insertions
  EXPECT_LE(events[0].latency(), 3);
  EXPECT_TRUE(events[0].Intersects({{5, 4}, {5, 5}, {5, 6}, {5, 7}}));
  EXPECT_FALSE(events[0].Intersects({{4, 4}, {4, 5}}));
  EXPECT_TRUE(events[0].IntersectsPath({{2.5, 5.5}, {8.5, 5.5}}, room.frame));
  EXPECT_FALSE(events[0].IntersectsPath({{2.5, 4.5}, {8.5, 4.5}, {8.5, 3.5}},
                                        room.frame));

  room.world.RemoveBox(box);
  detector.NoteTrueChange(60);
  events.clear();
  for (int i = 60; i < 120; ++i) {
    if (auto e = detector.Observe(model, model.Insert(room.Take()), i))
      events.push_back(*e);
  }
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].cells.size(), 1u);
  EXPECT_EQ(events[0].cells[0].cell, (core::Cell{5, 6}));
  EXPECT_FALSE(events[0].cells[0].blocked);
}

// A recovery behaviour forgets part of the belief; scanning it again is
// learning the map, not a change, even when the world did change meanwhile.
TEST(ChangeDetector, ForgottenCellsSeenAgainGiveNoEvent) {
  Room room;
  room.world = InsetWalls();
  WorldModel model;
  ChangeDetector detector(room.frame);
  for (int i = 0; i < 20; ++i)
    detector.Observe(model, model.Insert(room.Take()), i);
  ASSERT_EQ(detector.state({5, 0}), CellState::kBlocked);
  std::vector<core::Cell> forgotten;
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) forgotten.push_back({row, col});
  }
  model.Forget({{-1, -1, -1}, {11, 11, 3}});
  detector.Forget(forgotten);
  EXPECT_EQ(detector.state({5, 0}), CellState::kUnknown);
  room.world.AddBox({{6.05, 5.05, 0.0}, {6.95, 5.95, 1.0}});  // unseen
  int events = 0;
  for (int i = 20; i < 80; ++i) {
    events += detector.Observe(model, model.Insert(room.Take()), i).has_value();
  }
  EXPECT_EQ(events, 0);
  EXPECT_EQ(detector.state({5, 0}), CellState::kBlocked);
  EXPECT_EQ(detector.state({5, 6}), CellState::kBlocked);
}

// A sparse lidar turning in place sees a new box a voxel or two per scan: the
// flip holds for `persistence` insertions without enough evidence, then
// waits, and the evidence that follows gathers into one event.
TEST(ChangeDetector, SparseEvidenceGathersIntoOneEvent) {
  Room room;
  room.world = InsetWalls();
  room.lidar.beams = 36;  // 10 degrees: 0.7 m apart at the box
  WorldModel model;
  ChangeDetector detector(room.frame);
  int scan = 0;
  const auto observe = [&] {
    room.pose.yaw = 0.04 * scan;  // a quarter of the beam spacing per scan
    auto event = detector.Observe(model, model.Insert(room.Take()), scan);
    ++scan;
    return event;
  };
  for (int i = 0; i < 40; ++i) observe();
  room.world.AddBox({{6.05, 5.05, 0.0}, {6.95, 5.95, 1.0}});
  int events = 0;
  for (int i = 0; i < 40; ++i) {
    if (auto e = observe()) {
      for (const auto& c : e->cells) {
        EXPECT_EQ(c.cell, (core::Cell{5, 6}));
        ++events;
      }
    }
  }
  EXPECT_EQ(events, 1);
}

// First sight of a static face is map refinement, not change. A box fills
// cell (5, 6) but for a 15 cm strip along its bottom side; the robot first
// drives rays along the strip, parallel to the face (the cell is known free
// over a strip only), then sees the face from below. With the free-space rule
// off, the face is an event; with it (the default), it is not.
TEST(ChangeDetector, AStaticFaceSeenLateIsNoEvent) {
  const auto events_with_fraction = [](double fraction) {
    Room room;
    room.world = InsetWalls();
    room.world.AddBox({{6.05, 5.15, 0.0}, {6.95, 5.95, 1.0}});
    room.lidar.beams = 720;
    room.lidar.field_of_view = 0.02;  // a fan along the strip
    WorldModel model;
    ChangeDetectorOptions options;
    options.min_free_fraction = fraction;
    ChangeDetector detector(room.frame, options);
    int events = 0;
    int scan = 0;
    room.pose = {1.5, 5.08, 0.0};
    for (int i = 0; i < 30; ++i, ++scan) {
      events +=
          detector.Observe(model, model.Insert(room.Take()), scan).has_value();
    }
    EXPECT_EQ(events, 0) << "while the strip is learnt";
    EXPECT_EQ(detector.state({5, 6}), CellState::kFree);
    room.lidar.field_of_view = 2 * M_PI;
    room.lidar.beams = 360;
    room.pose = {6.5, 3.5, 0.0};
    for (int i = 0; i < 30; ++i, ++scan) {
      events +=
          detector.Observe(model, model.Insert(room.Take()), scan).has_value();
    }
    EXPECT_EQ(detector.state({5, 6}), CellState::kBlocked);
    return events;
  };
  EXPECT_EQ(events_with_fraction(0.0), 1);
  EXPECT_EQ(events_with_fraction(ChangeDetectorOptions{}.min_free_fraction), 0);
}

TEST(CellFrame, MapsPointsToCells) {
  CellFrame frame;
  frame.rows = 3;
  frame.cols = 4;
  frame.cell_size = 0.5;
  EXPECT_EQ(frame.CellAt(1.74, 0.26), (core::Cell{0, 3}));
  EXPECT_FALSE(frame.CellAt(2.01, 0.2).has_value());
  EXPECT_FALSE(frame.CellAt(-0.01, 0.2).has_value());
}

// OctoMap's scanned building floor as ground truth, a noisy lidar, and 1 m
// cells from
// (-8, -8) over its height band.
struct Geb079Corridor {
  Geb079Corridor() {
    world.SetStaticOctree(std::make_shared<const WorldModel>(WorldModel::Load(
        std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt")));
    lidar.beams = 720;
    lidar.mount_height = 0.5;
    lidar.range_noise_sd = 0.02;
    frame.origin_x = -8;
    frame.origin_y = -8;
    frame.rows = 16;
    frame.cols = 39;
    frame.z_min = 0.2;
    frame.z_max = 1.5;
  }
  // Scans from `pose`, inserts the scan and shows its changes to `detector`.
  std::optional<OmEvent> ScanAt(const Pose2& pose, ChangeDetector& detector,
                                double time) {
    return detector.Observe(
        model, model.Insert(ScanLidar(world, pose, 0.0, lidar, rng)), time);
  }

  GroundTruthWorld world;
  LidarOptions lidar;
  CellFrame frame;
  WorldModel model;
  core::Rng rng{8};
};

// A pallet put in the corridor is detected from lidar scans of a robot that
// mapped the corridor first.
TEST(ChangeDetector, DetectsABoxAddedToTheGeb079Corridor) {
  Geb079Corridor corridor;
  ChangeDetector detector(corridor.frame);
  // From (4.5, -0.2) the corridor is clear to beyond x = 20 for y in [-0.4,
  // 0.3].
  const Pose2 pose{4.5, -0.2, 0.0};
  int warmup_events = 0;
  for (int i = 0; i < 20; ++i)
    warmup_events += corridor.ScanAt(pose, detector, i).has_value();
  EXPECT_EQ(warmup_events, 0);
  corridor.world.AddBox({{8.02, -0.98, -0.3}, {8.98, -0.02, 1.5}});
  detector.NoteTrueChange(20);
  std::optional<OmEvent> event;
  for (int i = 20; i < 40 && !event; ++i)
    event = corridor.ScanAt(pose, detector, i);
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->cells.size(), 1u);
  EXPECT_EQ(event->cells[0].cell,
            (core::Cell{7, 16}));  // x 8..9, y -1..0 from (-8, -8)
  EXPECT_TRUE(event->cells[0].blocked);
  EXPECT_LE(event->latency(), 6);
}

// A robot that drives 12 m along the real corridor keeps refining cells it has
// seen from elsewhere (glancing rays, new viewpoints on clutter): that is
// mapping, and raises no event.
TEST(ChangeDetector, ExploringTheGeb079CorridorRaisesNoEvent) {
  Geb079Corridor corridor;
  ChangeDetector detector(corridor.frame);
  int events = 0;
  for (int i = 0; i < 150; ++i) {
    const Pose2 pose{4.0 + 0.5 * (i % 3) + 3.0 * ((i / 3) % 5), 0.0, 0.0};
    events += corridor.ScanAt(pose, detector, i).has_value();
  }
  EXPECT_EQ(events, 0);
}

}  // namespace
}  // namespace volohm::mapping
