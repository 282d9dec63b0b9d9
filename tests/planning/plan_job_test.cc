#include "planning/plan_job.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::planning {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;

TEST(ProblemsFromScenario, SpreadsTheChosenCountThroughTheFile) {
  std::vector<mapping::ScenarioProblem> scenario(10);
  for (int i = 0; i < 10; ++i) scenario[i].start_x = i;
  const auto three = ProblemsFromScenario(scenario, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[0].id, 0);
  EXPECT_EQ(three[1].id, 3);
  EXPECT_EQ(three[2].id, 6);
  EXPECT_EQ(three[2].start.x(), 6);
  EXPECT_EQ(ProblemsFromScenario(scenario).size(), 10u);
  EXPECT_EQ(ProblemsFromScenario(scenario, 50).size(), 10u);
}

TEST(PlanningWorld, GridProblemsAreCellsAtTheirCentres) {
  PlanningWorldOptions options;
  options.cell_size = 2.0;
  const PlanningWorld world = PlanningWorld::Load("4x4", options);
  EXPECT_TRUE(world.grid_units());
  EXPECT_EQ(world.ToWorld({1, 2}), Eigen::Vector2d(3, 5));
  EXPECT_DOUBLE_EQ(world.ToUnits(4.0), 2.0);
  EXPECT_EQ(world.bounds_max(), Eigen::Vector2d(8, 8));
  EXPECT_EQ(world.astar_grid().at({1, 1}), 1);  // a hole of Gymnasium's 4x4
  EXPECT_DOUBLE_EQ(world.resolution(), 2.0);
}

TEST(PlanningWorld, OctreeProblemsAreMetresAndAStarAvoidsTheInflatedWalls) {
  PlanningWorldOptions options;
  options.robot.z_min = 0.2;
  options.robot.z_max = 1.5;
  const PlanningWorld world =
      PlanningWorld::Load(kData + "/octomap/geb079.bt", options);
  EXPECT_FALSE(world.grid_units());
  EXPECT_EQ(world.ToWorld({4.5, -0.2}), Eigen::Vector2d(4.5, -0.2));
  EXPECT_NEAR(world.bounds_min().x(), -8, 1e-9);
  // The inflated grid blocks at least every occupied column of the picture.
  const mapping::TopDownMap& top = world.top_down();
  long occupied = 0, blocked = 0;
  for (int i = 0; i < top.cells.size(); ++i) {
    occupied += top.cells[i] == mapping::CellState::kBlocked;
    blocked += world.astar_grid()[i] != 0;
  }
  EXPECT_GT(blocked, occupied);
}

TEST(PlanJobOptions, DefaultIsValidAndAutomaticResolutionFollowsTheRobot) {
  PlanJobOptions options;
  EXPECT_NO_THROW(options.Validate());
  const PlanningWorld world = PlanningWorld::Load("8x8", options.world);
  // The robot's 0.25 m radius decides on 1 m voxels.
  EXPECT_NEAR(MotionResolution(options, world), 0.0995, 1e-4);
  EXPECT_DOUBLE_EQ(AutomaticMotionResolution(0.08, 0.25), 0.08);
  options.ompl.motion_resolution = 0.3;
  EXPECT_DOUBLE_EQ(MotionResolution(options, world), 0.3);
  options.planners.clear();
  EXPECT_THROW(options.Validate(), core::InputError);
}

TEST(RunPlanJob, MeasuresEveryPlannerAgainstTheAStarOptimum) {
  PlanJobOptions options;
  options.planners = {PlannerKind::kAStar, PlannerKind::kRrtConnect};
  options.ompl.max_iterations = 5000;
  const PlanningWorld world = PlanningWorld::Load("8x8", options.world);
  // Corner to corner of Gymnasium's 8x8 lake.
  const std::vector<PlanProblem> problems = {{0, {0, 0}, {7, 7}}};
  size_t calls = 0;
  const auto rows =
      RunPlanJob(world, options, problems, [&](size_t done, size_t total) {
        EXPECT_EQ(total, 2u);
        calls = done;
      });
  EXPECT_EQ(calls, 2u);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_TRUE(rows[0].result.solved());
  EXPECT_DOUBLE_EQ(rows[0].ratio(), 1.0);
  EXPECT_TRUE(std::isnan(rows[0].problem.optimal));
  ASSERT_TRUE(rows[1].result.solved());
  EXPECT_DOUBLE_EQ(rows[1].reference, rows[0].length);
  EXPECT_GT(rows[1].ratio(), 0.9);
  EXPECT_LT(rows[1].ratio(), 1.3);

  const auto summaries = SummarizePlanJob(rows);
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[1].planner, PlannerKind::kRrtConnect);
  EXPECT_EQ(summaries[1].solved, 1);
  EXPECT_GT(summaries[1].validity_checks, 0);
  EXPECT_DOUBLE_EQ(summaries[1].median_ratio, rows[1].ratio());
}

}  // namespace
}  // namespace volohm::planning
