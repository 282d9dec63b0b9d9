#include "planning/replanner.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "mapping/range_sensor.h"
#include "planning/grid_planner.h"
#include "planning/ompl_planner.h"
#include "planning/path_check.h"
#include "planning_fixtures.h"

namespace volohm::planning {
namespace {

using testing::ParseGrid;

const std::vector<std::string> kRoom = {"############",  //
                                        "#..........#",  //
                                        "#..........#",  //
                                        "#..........#",  //
                                        "#..........#",  //
                                        "#..........#",  //
                                        "############"};

// A robot in a walled room that knows the room only from its lidar: the
// planner plans on that belief, and a box dropped into the room must be seen
// before it matters.
class ReplanningRoom : public ::testing::Test {
 protected:
  ReplanningRoom()
      : grid_(ParseGrid(kRoom)),
        world_(mapping::GroundTruthWorld::FromGrid(grid_, {})),
        checker_(model_, RobotShape{}),
        rng_(11) {
    options_.bounds_max = {grid_.cols(), grid_.rows()};
    options_.max_iterations = 20000;
    options_.time_limit = 5.0;
    planner_ = std::make_unique<OmplPlanner>(checker_, options_);
    frame_.rows = grid_.rows();
    frame_.cols = grid_.cols();
    truth_ = grid_;
    reference_ = std::make_unique<GridPlanner>(truth_, frame_);
    for (int i = 0; i < 3; ++i) Scan(start_);
  }

  // One lidar scan from `at` into the belief.
  void Scan(const Eigen::Vector2d& at) {
    mapping::LidarOptions lidar;
    lidar.beams = 360;
    model_.Insert(
        mapping::ScanLidar(world_, {at.x(), at.y(), 0}, 0.0, lidar, rng_));
  }

  void DropBox(core::Cell cell) {
    world_.AddBox(mapping::CellBox(cell, {}));
    truth_.at(cell) = 1;
  }

  core::Grid<uint8_t> grid_;
  core::Grid<uint8_t> truth_;
  mapping::GroundTruthWorld world_;
  mapping::WorldModel model_;
  OctreeCollisionChecker checker_;
  core::Rng rng_;
  OmplPlannerOptions options_;
  std::unique_ptr<OmplPlanner> planner_;
  mapping::CellFrame frame_;
  std::unique_ptr<GridPlanner> reference_;
  const Eigen::Vector2d start_{1.5, 3.5};
  const Eigen::Vector2d goal_{10.5, 3.5};
};

TEST_F(ReplanningRoom, ObstacleOnThePathTriggersANewValidPath) {
  Replanner replanner(*planner_, checker_, ReplannerOptions{},
                      reference_.get());
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  const std::vector<Eigen::Vector2d> before = replanner.path();

  DropBox({3, 6});  // on the straight line from start to goal
  const Eigen::Vector2d robot(3.0, 3.5);
  std::optional<ReplanRecord> record;
  for (int i = 0; i < 3 && !record; ++i) {
    Scan(robot);
    record = replanner.Update(1.0 + i, robot, 1);
  }
  ASSERT_TRUE(record) << "the box was never seen to block the path";
  EXPECT_EQ(record->reason, ReplanReason::kInvalidPath);
  EXPECT_TRUE(record->invalid_waypoint.has_value());
  ASSERT_EQ(record->status, PlanStatus::kExact);
  EXPECT_NE(replanner.path(), before);
  EXPECT_LT((replanner.path().front() - robot).norm(), 1e-9);
  EXPECT_FALSE(FirstInvalidWaypoint(checker_, replanner.path(), 1, robot,
                                    options_.motion_resolution));
  // Around the box: against A* on the true grid, from the same cell.
  EXPECT_GT(record->length, 7.5);
  EXPECT_TRUE(std::isfinite(record->reference_length));
  EXPECT_LT(record->length_ratio(), 1.1);
  EXPECT_GT(record->detect_to_path_ms, 0);
  EXPECT_EQ(replanner.history().size(), 1u);
}

TEST_F(ReplanningRoom, ChangeOffThePathTriggersNoReplan) {
  Replanner replanner(*planner_, checker_, ReplannerOptions{});
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  const auto before = replanner.path();
  auto occupied_near_box = [&] {
    return model_.CountVoxels({8.9, 0.9, 0}, {10.1, 2.1, 1}).occupied;
  };
  const long before_box = occupied_near_box();
  DropBox({1, 9});  // in a corner, 1.5 m from the path
  const Eigen::Vector2d robot(3.0, 3.5);
  for (int i = 0; i < 3; ++i) {
    Scan(robot);
    EXPECT_FALSE(replanner.Update(1.0 + i, robot, 1));
  }
  // The box is in the belief, and the path stands.
  EXPECT_GT(occupied_near_box(), before_box + 5);
  EXPECT_TRUE(replanner.path_valid());
  EXPECT_EQ(replanner.path(), before);
  EXPECT_EQ(replanner.checks(), 3);
}

TEST_F(ReplanningRoom, PeriodicTriggerReplansAValidPathOnSchedule) {
  ReplannerOptions options;
  options.trigger = ReplanTrigger::kPeriodic;
  options.period = 1.0;
  Replanner replanner(*planner_, checker_, options);
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  EXPECT_FALSE(replanner.Update(0.5, start_, 1));
  const auto record = replanner.Update(1.0, start_, 1);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->reason, ReplanReason::kPeriodic);
  EXPECT_FALSE(replanner.Update(1.5, start_, 1));
}

TEST_F(ReplanningRoom, APeriodicPathNoShorterByTheMarginIsNotTaken) {
  ReplannerOptions options;
  options.trigger = ReplanTrigger::kBoth;
  options.period = 1.0;
  options.keep_margin = 0.5;  // the same room: no path is half as long
  Replanner replanner(*planner_, checker_, options);
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  const auto before = replanner.path();
  EXPECT_FALSE(replanner.Update(1.0, start_, 1));
  EXPECT_EQ(replanner.path(), before);
  ASSERT_EQ(replanner.history().size(), 1u);
  EXPECT_EQ(replanner.history()[0].reason, ReplanReason::kPeriodic);
  EXPECT_EQ(replanner.history()[0].status, PlanStatus::kExact);
  EXPECT_FALSE(replanner.history()[0].adopted);
  // An invalid path is replaced whatever the margin.
  DropBox({3, 6});
  for (int i = 0; i < 3; ++i) Scan(start_);
  const auto record = replanner.Update(1.5, start_, 1);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->reason, ReplanReason::kInvalidPath);
  EXPECT_TRUE(record->adopted);
}

TEST_F(ReplanningRoom, PeriodicOnlyTriggerIgnoresAnInvalidPathUntilDue) {
  ReplannerOptions options;
  options.trigger = ReplanTrigger::kPeriodic;
  options.period = 10.0;
  Replanner replanner(*planner_, checker_, options);
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  DropBox({3, 6});
  for (int i = 0; i < 3; ++i) Scan(start_);
  EXPECT_FALSE(replanner.Update(1.0, start_, 1));
  EXPECT_FALSE(replanner.path_valid());
}

TEST_F(ReplanningRoom, MovedGoalIsPlannedToAtTheNextUpdate) {
  Replanner replanner(*planner_, checker_, ReplannerOptions{});
  ASSERT_TRUE(replanner.Start({start_, goal_}, 0.0).solved());
  replanner.MoveGoal({10.5, 1.5});
  const auto record = replanner.Update(1.0, start_, 1);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->reason, ReplanReason::kGoalMoved);
  EXPECT_LT((replanner.path().back() - Eigen::Vector2d(10.5, 1.5)).norm(),
            1e-9);
}

TEST(ReplannerOptions, DefaultIsValidAndBadValuesAreNamed) {
  EXPECT_NO_THROW(ReplannerOptions{}.Validate());
  ReplannerOptions options;
  options.period = 0;
  try {
    options.Validate();
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "replan period = 0 s, expected > 0");
  }
  EXPECT_EQ(ParseReplanTrigger("both"), ReplanTrigger::kBoth);
  EXPECT_THROW(ParseReplanTrigger("sometimes"), core::InputError);
}

}  // namespace
}  // namespace volohm::planning
