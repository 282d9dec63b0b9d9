// The contract every planner passes (house style 11): the five OMPL planners
// against the FCL octree checker, and grid A* and D* Lite on the same grid.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "planning/grid_planner.h"
#include "planning/ompl_planner.h"
#include "planning/path_check.h"
#include "planning_fixtures.h"

namespace volohm::planning {
namespace {

using testing::OctreeOf;
using testing::ParseGrid;

constexpr long kIterations = 1500;

// A world, its checker and one planner of the kind under test.
class PlannerContract : public ::testing::TestWithParam<PlannerKind> {
 protected:
  void Load(const std::vector<std::string>& rows) {
    grid_ = ParseGrid(rows);
    model_ = std::make_unique<mapping::WorldModel>(OctreeOf(grid_));
    RobotShape robot;
    robot.radius = 0.3;
    checker_ = std::make_unique<OctreeCollisionChecker>(*model_, robot);
    if (IsGridPlanner(GetParam())) {
      frame_.rows = grid_.rows();
      frame_.cols = grid_.cols();
      if (GetParam() == PlannerKind::kAStar) {
        planner_ = std::make_unique<GridPlanner>(grid_, frame_);
      } else {
        planner_ = std::make_unique<DStarLitePlanner>(grid_, frame_);
      }
      return;
    }
    options_.planner = GetParam();
    options_.bounds_max = {grid_.cols(), grid_.rows()};
    options_.max_iterations = kIterations;
    options_.time_limit = 5.0;  // a guard only: the iterations end each run
    options_.seed = 7;
    planner_ = std::make_unique<OmplPlanner>(*checker_, options_);
  }

  core::Grid<uint8_t> grid_;
  std::unique_ptr<mapping::WorldModel> model_;
  std::unique_ptr<OctreeCollisionChecker> checker_;
  mapping::CellFrame frame_;
  OmplPlannerOptions options_;
  std::unique_ptr<Planner> planner_;
};

const std::vector<std::string> kOpen = {"........",  //
                                        "........",  //
                                        "..####..",  //
                                        "..####..",  //
                                        "........",  //
                                        "........"};

TEST_P(PlannerContract, FindsAPathInAnOpenMap) {
  Load(kOpen);
  const PlanResult r = planner_->Plan({{0.5, 0.5}, {7.5, 5.5}});
  ASSERT_EQ(r.status, PlanStatus::kExact) << PlanStatusName(r.status);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LT((r.path.front() - Eigen::Vector2d(0.5, 0.5)).norm(), 1e-9);
  EXPECT_LT((r.path.back() - Eigen::Vector2d(7.5, 5.5)).norm(), 1e-9);
  // No shorter than the straight line, and no wild detour.
  EXPECT_GE(r.length, std::hypot(7.0, 5.0) - 1e-9);
  EXPECT_LT(r.length, 2 * std::hypot(7.0, 5.0));
  EXPECT_GE(r.stats.plan_ms, 0);
  const PlannerKind kind = GetParam();
  EXPECT_EQ(r.stats.repeatable, IsGridPlanner(kind) ||
                                    kind == PlannerKind::kRrtConnect ||
                                    kind == PlannerKind::kRrtStar);
}

// A motion checked every d metres can still clip an obstacle between two
// checks, by at most the lens of two discs d apart: r - sqrt(r^2 - d^2 / 4)
// (about 1 mm here). So every segment is re-checked ten times finer, for a
// robot that much thinner: a path that passes is collision-free for the robot
// as the resolution promises. (Checked at d itself, from other points than
// OMPL's, 6 of 600 seeded paths clipped a corner by less than that lens.)
TEST_P(PlannerContract, ReturnedPathsAreCollisionFreeAtTheMotionResolution) {
  Load(kOpen);
  const double d = options_.motion_resolution, r = 0.3;
  RobotShape thinner;
  thinner.radius = r - (r - std::sqrt(r * r - d * d / 4)) - 1e-6;
  const OctreeCollisionChecker fine(*model_, thinner);
  for (const PlanRequest& request : {PlanRequest{{0.5, 0.5}, {7.5, 5.5}},
                                     PlanRequest{{1.5, 3.0}, {6.5, 2.5}},
                                     PlanRequest{{7.5, 0.5}, {0.5, 5.5}}}) {
    const PlanResult result = planner_->Plan(request);
    ASSERT_TRUE(result.solved());
    for (size_t i = 1; i < result.path.size(); ++i) {
      EXPECT_TRUE(
          IsMotionValid(fine, result.path[i - 1], result.path[i], d / 10))
          << "segment " << i << " of " << PlannerKindName(GetParam());
    }
  }
}

TEST_P(PlannerContract, ReportsNoSolutionWithinItsBudgetWhenTheGoalIsEnclosed) {
  Load({"........",  //
        "....###.",  //
        "....#.#.",  //
        "....###.",  //
        "........"});
  const PlanResult r = planner_->Plan({{0.5, 0.5}, {5.5, 2.5}});
  EXPECT_FALSE(r.solved());
  EXPECT_TRUE(r.status == PlanStatus::kNoSolution ||
              r.status == PlanStatus::kApproximate)
      << PlanStatusName(r.status);
  if (!IsGridPlanner(GetParam())) {
    EXPECT_LE(r.stats.iterations, kIterations);
  }
}

TEST_P(PlannerContract, RejectsAStartOrGoalInsideAnObstacle) {
  Load(kOpen);
  EXPECT_EQ(planner_->Plan({{3.5, 2.5}, {7.5, 5.5}}).status,
            PlanStatus::kInvalidStart);
  EXPECT_EQ(planner_->Plan({{0.5, 0.5}, {4.5, 3.5}}).status,
            PlanStatus::kInvalidGoal);
  EXPECT_EQ(planner_->Plan({{0.5, 0.5}, {40, 3.5}}).status,
            PlanStatus::kInvalidGoal);  // outside the map
}

INSTANTIATE_TEST_SUITE_P(
    AllPlanners, PlannerContract,
    ::testing::Values(PlannerKind::kAStar, PlannerKind::kDStarLite,
                      PlannerKind::kRrtConnect, PlannerKind::kRrtStar,
                      PlannerKind::kInformedRrtStar, PlannerKind::kPrmStar,
                      PlannerKind::kBitStar),
    [](const ::testing::TestParamInfo<PlannerKind>& info) {
      return std::string(PlannerKindName(info.param));
    });

TEST(OmplPlannerOptions, DefaultIsValid) {
  EXPECT_NO_THROW(OmplPlannerOptions{}.Validate());
}

TEST(OmplPlannerOptions, RejectsBadValuesNamingThem) {
  OmplPlannerOptions options;
  options.motion_resolution = -1;
  try {
    options.Validate();
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "motion resolution = -1 m, expected > 0");
  }
  options = {};
  options.planner = PlannerKind::kAStar;
  EXPECT_THROW(options.Validate(), core::InputError);
  options = {};
  options.bounds_max = {0, 5};
  EXPECT_THROW(options.Validate(), core::InputError);
}

TEST(PlannerKind, ParsesEveryNameAndRejectsOthers) {
  for (const std::string& name : KnownPlannerNames()) {
    EXPECT_EQ(PlannerKindName(ParsePlannerKind(name)), name);
  }
  try {
    ParsePlannerKind("rrt");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "unknown planner 'rrt'; expected one of: astar dstar rrtconnect "
        "rrtstar informedrrtstar prmstar bitstar");
  }
}

class SeededPlanning : public ::testing::Test {
 protected:
  SeededPlanning()
      : model_(OctreeOf(ParseGrid(kOpen))), checker_(model_, RobotShape{}) {
    options_.bounds_max = {8, 6};
    options_.max_iterations = 5000;
    options_.time_limit = 5.0;
  }
  std::vector<Eigen::Vector2d> PathOf(uint64_t seed, PlannerKind kind) {
    options_.seed = seed;
    options_.planner = kind;
    OmplPlanner planner(checker_, options_);
    return planner.Plan({{0.5, 0.5}, {7.5, 5.5}}).path;
  }
  mapping::WorldModel model_;
  OctreeCollisionChecker checker_;
  OmplPlannerOptions options_;
};

TEST_F(SeededPlanning, SameSeedGivesTheSamePath) {
  for (PlannerKind kind : {PlannerKind::kRrtConnect, PlannerKind::kRrtStar}) {
    options_.simplify = kind == PlannerKind::kRrtConnect;
    EXPECT_EQ(PathOf(3, kind), PathOf(3, kind)) << PlannerKindName(kind);
  }
}

TEST_F(SeededPlanning, OtherSeedsGiveOtherPaths) {
  options_.simplify = false;
  EXPECT_NE(PathOf(3, PlannerKind::kRrtConnect),
            PathOf(4, PlannerKind::kRrtConnect));
}

TEST_F(SeededPlanning, SimplificationShortensThePath) {
  options_.simplify = false;
  const double raw = PathLength(PathOf(5, PlannerKind::kRrtConnect));
  options_.simplify = true;
  const double simplified = PathLength(PathOf(5, PlannerKind::kRrtConnect));
  EXPECT_LT(simplified, raw);
  // Around a corner of the block inflated by the radius: about 9.8 m.
  EXPECT_LT(simplified, 1.1 * 9.83);
}

TEST_F(SeededPlanning, Se2SpacePlansToo) {
  options_.space = StateSpaceKind::kSE2;
  const auto path = PathOf(3, PlannerKind::kRrtConnect);
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT((path.back() - Eigen::Vector2d(7.5, 5.5)).norm(), 1e-9);
}

}  // namespace
}  // namespace volohm::planning
