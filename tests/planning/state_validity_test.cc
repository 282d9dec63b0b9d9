#include "planning/state_validity.h"

#include <gtest/gtest.h>

#include "planning_fixtures.h"

namespace volohm::planning {
namespace {

using testing::OctreeOf;
using testing::ParseGrid;

TEST(RobotShape, DefaultIsValid) { EXPECT_NO_THROW(RobotShape{}.Validate()); }

TEST(RobotShape, RejectsBadValuesNamingThem) {
  RobotShape robot;
  robot.radius = 0;
  EXPECT_THROW(
      {
        try {
          robot.Validate();
        } catch (const core::InputError& e) {
          EXPECT_STREQ(e.what(),
                       "robot radius = 0 m, expected [0.001, 1000] metres");
          throw;
        }
      },
      core::InputError);
  robot = RobotShape{};
  robot.z_max = robot.z_min;
  EXPECT_THROW(robot.Validate(), core::InputError);
}

TEST(OctreeCollisionChecker, CylinderAgainstObstacleCells) {
  const auto model = OctreeOf(ParseGrid({"...", ".#.", "..."}));
  RobotShape robot;
  robot.radius = 0.3;
  const OctreeCollisionChecker checker(model, robot);
  EXPECT_TRUE(checker.IsValid({0.5, 0.5}));
  EXPECT_FALSE(checker.IsValid({1.5, 1.5}));  // inside the block
  // The block's face is at x = 1: a centre 0.3 m away touches, 0.4 m does not.
  EXPECT_FALSE(checker.IsValid({0.75, 1.5}));
  EXPECT_TRUE(checker.IsValid({0.55, 1.5}));
  EXPECT_GT(checker.queries(), 0);
}

TEST(OctreeCollisionChecker, IgnoresObstaclesOutsideTheHeightBand) {
  const auto model = OctreeOf(ParseGrid({"#"}));  // a block from 0 to 1 m
  RobotShape robot;
  robot.z_min = 1.1;  // a body that passes over it
  robot.z_max = 2.0;
  EXPECT_TRUE(OctreeCollisionChecker(model, robot).IsValid({0.5, 0.5}));
  robot.z_min = 0.5;
  EXPECT_FALSE(OctreeCollisionChecker(model, robot).IsValid({0.5, 0.5}));
}

TEST(OctreeCollisionChecker, EmptyOctreeIsFreeAndNeverQueried) {
  const mapping::WorldModel model;
  const OctreeCollisionChecker checker(model, RobotShape{});
  EXPECT_TRUE(checker.IsValid({1, 2}));
  EXPECT_EQ(checker.queries(), 0);
}

TEST(OctreeCollisionChecker, SeesWorldModelChangesWithoutRebuilding) {
  auto model = OctreeOf(ParseGrid({"...", "...", "..."}));
  const OctreeCollisionChecker checker(model, RobotShape{});
  EXPECT_TRUE(checker.IsValid({1.5, 1.5}));
  model.FillBox(mapping::CellBox({1, 1}, mapping::GridWorldOptions{}),
                mapping::WorldModel::Fill::kOccupied);
  EXPECT_FALSE(checker.IsValid({1.5, 1.5}));
}

TEST(OctreeCollisionChecker, NonFinitePointsAreInvalid) {
  const auto model = OctreeOf(ParseGrid({"."}));
  const OctreeCollisionChecker checker(model, RobotShape{});
  EXPECT_FALSE(checker.IsValid({NAN, 0.5}));
}

}  // namespace
}  // namespace volohm::planning
