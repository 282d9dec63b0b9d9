#include "mapping/ground_truth_world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

TEST(GroundTruthWorld, RayHitsTheNearestBoxFace) {
  GroundTruthWorld world;
  world.AddBox({{2, -1, 0}, {3, 1, 1}});
  world.AddBox({{5, -1, 0}, {6, 1, 1}});
  const auto hit = world.CastRay({0, 0, 0.5}, {1, 0, 0}, 10);
  ASSERT_TRUE(hit.has_value());
  EXPECT_DOUBLE_EQ(*hit, 2.0);
  EXPECT_FALSE(world.CastRay({0, 0, 0.5}, {-1, 0, 0}, 10).has_value());
  EXPECT_FALSE(world.CastRay({0, 0, 0.5}, {1, 0, 0}, 1.5).has_value());
  EXPECT_FALSE(
      world.CastRay({0, 0, 1.5}, {1, 0, 0}, 10).has_value());  // over the boxes
}

TEST(GroundTruthWorld, DiagonalRayAndFloor) {
  GroundTruthWorld world;
  world.SetFloor(0.0);
  world.AddBox({{1, 1, 0}, {2, 2, 1}});
  const Eigen::Vector3d d = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(*world.CastRay({0, 0, 0.5}, d, 10), std::sqrt(2.0), 1e-12);
  const Eigen::Vector3d down = Eigen::Vector3d(1, 0, -1).normalized();
  EXPECT_NEAR(*world.CastRay({0, 0, 0.5}, down, 10), 0.5 * std::sqrt(2.0),
              1e-12);
}

TEST(GroundTruthWorld, FromGridMergesRunsAndKeepsTheShape) {
  core::Grid<uint8_t> blocked(2, 4, 0);
  blocked.at({0, 1}) = blocked.at({0, 2}) = blocked.at({1, 3}) = 1;
  const GroundTruthWorld world = GroundTruthWorld::FromGrid(blocked, {});
  EXPECT_EQ(world.num_boxes(), 2);
  EXPECT_TRUE(world.Occupied({1.5, 0.5, 0.5}));
  EXPECT_TRUE(world.Occupied({2.5, 0.5, 0.5}));
  EXPECT_FALSE(world.Occupied({0.5, 0.5, 0.5}));
  EXPECT_TRUE(world.Occupied({3.5, 1.5, 0.5}));
  EXPECT_FALSE(world.Occupied({1.5, 0.5, 1.5}));  // above the obstacle height
}

TEST(GroundTruthWorld, ScheduledChangesApplyInTimeOrder) {
  GroundTruthWorld world;
  const int first = world.AddBox({{0, 0, 0}, {1, 1, 1}});
  WorldChange add;
  add.time = 5;
  add.box = {{3, 3, 0}, {4, 4, 1}};
  WorldChange remove;
  remove.time = 2;
  remove.kind = WorldChange::Kind::kRemoveBox;
  remove.box_id = first;
  WorldChange goal;
  goal.time = 7;
  goal.kind = WorldChange::Kind::kMoveGoal;
  goal.goal = {9, 9};
  world.Schedule(add);
  world.Schedule(goal);
  world.Schedule(remove);
  EXPECT_TRUE(world.AdvanceTo(1).empty());
  auto applied = world.AdvanceTo(6);
  ASSERT_EQ(applied.size(), 2u);
  EXPECT_EQ(applied[0].kind, WorldChange::Kind::kRemoveBox);
  EXPECT_EQ(applied[1].box_id, 1);
  EXPECT_FALSE(world.Occupied({0.5, 0.5, 0.5}));
  EXPECT_TRUE(world.Occupied({3.5, 3.5, 0.5}));
  applied = world.AdvanceTo(10);
  ASSERT_EQ(applied.size(), 1u);
  EXPECT_EQ(world.goal(), Eigen::Vector2d(9, 9));
}

TEST(GroundTruthWorld, RejectsEmptyBoxesAndUnknownIds) {
  GroundTruthWorld world;
  EXPECT_THROW(world.AddBox({{0, 0, 0}, {0, 1, 1}}), core::InputError);
  EXPECT_THAT([&] { world.RemoveBox(3); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("box 3 does not "
                                       "exist")));
}

TEST(GridWorldOptions, DefaultIsValid) {
  EXPECT_NO_THROW(GridWorldOptions{}.Validate());
}

}  // namespace
}  // namespace volohm::mapping

namespace volohm::mapping {
namespace {

TEST(GroundTruthWorld, CylinderCollidesWithBoxesInItsBandOnly) {
  GroundTruthWorld world;
  world.AddBox({{1, 1, 0}, {2, 2, 1}});
  EXPECT_TRUE(world.Collides({1.5, 1.5}, 0.2, 0.1, 0.9));
  EXPECT_TRUE(world.Collides({0.85, 1.5}, 0.2, 0.1, 0.9));   // 0.15 from a face
  EXPECT_FALSE(world.Collides({0.75, 1.5}, 0.2, 0.1, 0.9));  // 0.25 away
  EXPECT_FALSE(world.Collides({0.85, 0.85}, 0.2, 0.1, 0.9));  // off the corner
  EXPECT_FALSE(world.Collides({1.5, 1.5}, 0.2, 1.1, 2.0));    // passes above
}

TEST(GroundTruthWorld, SphereCollidesWithBoxesAtAnyHeightAndTheFloor) {
  GroundTruthWorld world;
  const int beam = world.AddBox({{2, 0, 1.5}, {3, 4, 2.0}});  // in mid-air
  EXPECT_FALSE(world.CollidesSphere({2.5, 2, 1.0}, 0.45));    // 0.5 below
  EXPECT_TRUE(world.CollidesSphere({2.5, 2, 1.0}, 0.55));
  EXPECT_FALSE(world.CollidesSphere({2.5, 2, 2.6}, 0.55));  // 0.6 above
  // Diagonally off the beam's edge: sqrt(0.3^2 + 0.4^2) = 0.5 m away.
  EXPECT_FALSE(world.CollidesSphere({3.3, 2, 1.1}, 0.49));
  EXPECT_TRUE(world.CollidesSphere({3.3, 2, 1.1}, 0.51));
  world.RemoveBox(beam);
  EXPECT_FALSE(world.CollidesSphere({2.5, 2, 1.0}, 0.55));
  world.SetFloor(0.0);
  EXPECT_TRUE(world.CollidesSphere({2.5, 2, 0.2}, 0.3));
  EXPECT_FALSE(world.CollidesSphere({2.5, 2, 0.4}, 0.3));
}

TEST(GroundTruthWorld, CylinderCollidesWithTheStaticOctree) {
  auto octree = std::make_shared<WorldModel>();
  octree->FillBox({{3, 0, 0}, {3.3, 1, 1}}, WorldModel::Fill::kOccupied);
  GroundTruthWorld world;
  world.SetStaticOctree(octree);
  EXPECT_TRUE(world.Collides({2.9, 0.5}, 0.2, 0.1, 0.9));
  EXPECT_FALSE(world.Collides({2.6, 0.5}, 0.2, 0.1, 0.9));
}

}  // namespace
}  // namespace volohm::mapping

namespace volohm::mapping {
namespace {

// The grid the any-angle optimum searches: a cell collides when the disk at
// its centre touches a box; with a radius of 0, when its centre is inside.
TEST(GroundTruthWorld, CollisionGridDrawsBoxesGrownByTheRadius) {
  GroundTruthWorld world;
  world.AddBox({{1.0, 1.0, 0.0}, {2.0, 2.0, 1.0}});
  const auto count = [](const core::Grid<uint8_t>& g) {
    int n = 0;
    for (int i = 0; i < g.size(); ++i) n += g[i];
    return n;
  };
  // 0.1 m cells over 3 x 3 m.
  const core::Grid<uint8_t> bare =
      world.CollisionGrid({0.0, 0.0}, 0.1, 30, 30, 0.0, 0.0, 1.0);
  EXPECT_EQ(count(bare), 100);
  EXPECT_EQ(bare.at({15, 15}), 1);
  EXPECT_EQ(bare.at({9, 15}), 0);
  const core::Grid<uint8_t> grown =
      world.CollisionGrid({0.0, 0.0}, 0.1, 30, 30, 0.2, 0.0, 1.0);
  EXPECT_EQ(grown.at({9, 15}), 1);  // centre 0.05 m below the box
  EXPECT_EQ(grown.at({7, 15}), 0);  // 0.25 m below
  EXPECT_GT(count(grown), count(bare));
  // Above the band, nothing.
  EXPECT_EQ(count(world.CollisionGrid({0.0, 0.0}, 0.1, 30, 30, 0.2, 1.5, 2.0)),
            0);
}

// Rays and discs find what testing every box finds, to the bit: the grid of
// boxes only spares the boxes they cannot meet.
TEST(GroundTruthWorld, BoxGridFindsWhatEveryBoxFinds) {
  core::Rng rng(3);
  GroundTruthWorld world;
  std::vector<Box> boxes;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d lo(rng.Uniform(-20, 20), rng.Uniform(-20, 20),
                             rng.Uniform(0, 2));
    const Eigen::Vector3d size(rng.Uniform(0.01, 3), rng.Uniform(0.01, 3),
                               rng.Uniform(0.1, 2));
    boxes.push_back({lo, lo + size});
    world.AddBox(boxes.back());  // the grid grows as the boxes spread
    if (i % 7 == 0) {
      world.RemoveBox(i);
      boxes.back().min.z() = 1e9;  // out of every ray's way below
      boxes.back().max.z() = 2e9;
    }
  }
  long hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d origin(rng.Uniform(-30, 30), rng.Uniform(-30, 30),
                                 rng.Uniform(0, 2));
    Eigen::Vector3d direction(rng.Uniform(-1, 1), rng.Uniform(-1, 1),
                              i % 3 == 0 ? 0.0 : rng.Uniform(-0.5, 0.5));
    if (i % 50 == 0) direction = {0, 0, i % 100 == 0 ? 1.0 : -1.0};
    if (i % 50 == 1) direction = {1, 0, 0};  // along a bucket boundary or not
    direction.normalize();
    const double range = rng.Uniform(0.1, 40);
    double best = std::numeric_limits<double>::infinity();
    for (const Box& box : boxes) {
      if (const auto t = RayBoxEntry(box, origin, direction, range))
        best = std::min(best, *t);
    }
    const auto found = world.CastRay(origin, direction, range);
    ASSERT_EQ(found.has_value(), best <= range) << "ray " << i;
    if (found) {
      ASSERT_EQ(*found, best) << "ray " << i;
      ++hits;
    }
    const Eigen::Vector2d xy = origin.head<2>();
    const double radius = rng.Uniform(0, 1.5);
    bool collides = false;
    for (const Box& box : boxes) {
      if (box.max.z() < 0.5 || box.min.z() > 1.0) continue;
      const Eigen::Vector2d outside = (box.min.head<2>() - xy)
                                          .cwiseMax(xy - box.max.head<2>())
                                          .cwiseMax(Eigen::Vector2d::Zero());
      collides = collides || outside.norm() < radius;
    }
    ASSERT_EQ(world.Collides(xy, radius, 0.5, 1.0), collides) << "disc " << i;
  }
  EXPECT_GT(hits, 2000);
}

TEST(GroundTruthWorld, ABoxWithoutFiniteCornersIsRefused) {
  GroundTruthWorld world;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(
      [&] {
        world.AddBox({{0, 0, 0}, {inf, 1, 1}});
      },
      ::testing::ThrowsMessage<core::InputError>(
          ::testing::HasSubstr("expected finite corners")));
}

}  // namespace
}  // namespace volohm::mapping
