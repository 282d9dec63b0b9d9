// The contract every planner passes in flight (house style 11): OMPL's five
// planners in R3, and the three that can search it in R3 x SO2, a drone's
// sphere checked in FCL against the octree of a room with a wall and one
// window in it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "core/check.h"
#include "mapping/world_model.h"
#include "planning/ompl_planner_3d.h"
#include "planning/path_check.h"

namespace volohm::planning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// InformedRRT*'s and BIT*'s informed samplers are seeded from OMPL's
// process-wide stream (unseeded in a test: it varies from run to run), so
// their budgets hold for any seed: 40 runs each found every path here.
long IterationsFor(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kInformedRrtStar:
      return 3000;
    case PlannerKind::kBitStar:
      return 8000;
    default:
      return 1000;
  }
}
constexpr double kRadius = 0.3;

// An 8 m x 6 m x 4 m room split at x = 4 by a wall 0.4 m thick, with a 2 m x
// 1.6 m window at y 2-4, z 1.2-2.8; beyond it, a closed box (a cage) around
// (6.5, 1, 1).
mapping::WorldModel Room() {
  mapping::WorldModel model;
  const auto solid = [&](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    model.FillBox({lo, hi}, mapping::WorldModel::Fill::kOccupied);
  };
  solid({3.8, 0, 0}, {4.2, 2.0, 4});
  solid({3.8, 4.0, 0}, {4.2, 6, 4});
  solid({3.8, 2.0, 0}, {4.2, 4.0, 1.2});
  solid({3.8, 2.0, 2.8}, {4.2, 4.0, 4});
  // The cage's six faces, 0.2 m thick, around the cube [5.8, 7.2] x [0.3,
  // 1.7] x [0.3, 1.7].
  solid({5.6, 0.1, 0.1}, {5.8, 1.9, 1.9});
  solid({7.2, 0.1, 0.1}, {7.4, 1.9, 1.9});
  solid({5.6, 0.1, 0.1}, {7.4, 0.3, 1.9});
  solid({5.6, 1.7, 0.1}, {7.4, 1.9, 1.9});
  solid({5.6, 0.1, 0.1}, {7.4, 1.9, 0.3});
  solid({5.6, 0.1, 1.7}, {7.4, 1.9, 1.9});
  return model;
}

class PlannerContract3d : public ::testing::TestWithParam<
                              std::tuple<PlannerKind, FlightSpaceKind>> {
 protected:
  PlannerContract3d() : model_(Room()), checker_(model_, kRadius) {
    // InformedRRT* and BIT*'s informed samplers draw from OMPL's
    // process-wide stream, whose seed is the clock's unless set: set once,
    // each test (a process of its own under ctest) repeats. Unset, BIT* missed
    // the window within its budget in 1 of 30 runs.
    SeedOmplProcess(7);
    options_.planner = std::get<0>(GetParam());
    options_.space = std::get<1>(GetParam());
    options_.bounds_max = {8, 6, 4};
    options_.max_iterations = IterationsFor(options_.planner);
    options_.time_limit = 10.0;  // a guard only: the iterations end each run
    options_.seed = 7;
    planner_ = std::make_unique<OmplPlanner3d>(checker_, options_);
  }
  mapping::WorldModel model_;
  OctreeSphereChecker checker_;
  OmplPlanner3dOptions options_;
  std::unique_ptr<Planner3d> planner_;
};

// The straight line meets the wall below the window: the drone must climb.
const PlanRequest3d kThroughTheWindow{{1, 1, 1}, {7, 5, 1}};

TEST_P(PlannerContract3d, FliesThroughTheWindow) {
  const PlanResult3d r = planner_->Plan(kThroughTheWindow);
  ASSERT_EQ(r.status, PlanStatus::kExact) << PlanStatusName(r.status);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LT((r.path.front() - kThroughTheWindow.start).norm(), 1e-9);
  EXPECT_LT((r.path.back() - kThroughTheWindow.goal).norm(), 1e-9);
  const double straight =
      (kThroughTheWindow.goal - kThroughTheWindow.start).norm();
  EXPECT_GE(r.length, straight - 1e-9);
  EXPECT_LT(r.length, 2 * straight);
  EXPECT_NEAR(r.length, PathLength(r.path), 1e-9);
  // Somewhere the path crosses the wall's plane, and there it is in the
  // window.
  bool crossed = false;
  for (size_t i = 1; i < r.path.size(); ++i) {
    const Eigen::Vector3d a = r.path[i - 1], b = r.path[i];
    if ((a.x() - 4) * (b.x() - 4) > 0) continue;
    const Eigen::Vector3d at = a + (b - a) * ((4 - a.x()) / (b.x() - a.x()));
    EXPECT_GT(at.y(), 2.0 + kRadius - 0.05) << at.transpose();
    EXPECT_LT(at.y(), 4.0 - kRadius + 0.05) << at.transpose();
    EXPECT_GT(at.z(), 1.2 + kRadius - 0.05) << at.transpose();
    EXPECT_LT(at.z(), 2.8 - kRadius + 0.05) << at.transpose();
    crossed = true;
  }
  EXPECT_TRUE(crossed);
  EXPECT_EQ(r.stats.repeatable, IsRepeatable(options_.planner));
  EXPECT_GT(r.stats.validity_checks, 0);
}

// As in the plane: a motion checked every d metres can clip an obstacle by
// the lens of two spheres d apart, r - sqrt(r^2 - d^2 / 4); each segment is
// re-checked ten times finer for a sphere that much thinner.
TEST_P(PlannerContract3d, ReturnedPathsAreCollisionFreeAtTheMotionResolution) {
  const double d = options_.motion_resolution, r = kRadius;
  const OctreeSphereChecker fine(model_,
                                 r - (r - std::sqrt(r * r - d * d / 4)) - 1e-6);
  for (const PlanRequest3d& request :
       {kThroughTheWindow, PlanRequest3d{{7, 5, 3.5}, {1, 0.8, 3.5}}}) {
    const PlanResult3d result = planner_->Plan(request);
    ASSERT_TRUE(result.solved()) << PlanStatusName(result.status);
    for (size_t i = 1; i < result.path.size(); ++i) {
      EXPECT_TRUE(
          IsMotionValid(fine, result.path[i - 1], result.path[i], d / 10))
          << "segment " << i;
    }
  }
}

TEST_P(PlannerContract3d, ReportsNoSolutionWhenTheGoalIsCaged) {
  const PlanResult3d r = planner_->Plan({{1, 1, 1}, {6.5, 1, 1}});
  EXPECT_FALSE(r.solved());
  EXPECT_TRUE(r.status == PlanStatus::kNoSolution ||
              r.status == PlanStatus::kApproximate)
      << PlanStatusName(r.status);
  EXPECT_LE(r.stats.iterations, options_.max_iterations);
}

TEST_P(PlannerContract3d, RejectsAStartOrGoalInsideAnObstacleOrOutside) {
  EXPECT_EQ(planner_->Plan({{4, 1, 1}, {7, 5, 1}}).status,
            PlanStatus::kInvalidStart);
  EXPECT_EQ(planner_->Plan({{1, 1, 1}, {4, 3, 0.5}}).status,
            PlanStatus::kInvalidGoal);
  EXPECT_EQ(planner_->Plan({{1, 1, 1}, {7, 5, 9}}).status,
            PlanStatus::kInvalidGoal);  // above the room
}

std::string NameOf(
    const ::testing::TestParamInfo<std::tuple<PlannerKind, FlightSpaceKind>>&
        info) {
  return std::string(PlannerKindName(std::get<0>(info.param))) + "_" +
         FlightSpaceKindName(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    R3, PlannerContract3d,
    ::testing::Combine(::testing::Values(PlannerKind::kRrtConnect,
                                         PlannerKind::kRrtStar,
                                         PlannerKind::kInformedRrtStar,
                                         PlannerKind::kPrmStar,
                                         PlannerKind::kBitStar),
                       ::testing::Values(FlightSpaceKind::kR3)),
    NameOf);
INSTANTIATE_TEST_SUITE_P(
    R3Yaw, PlannerContract3d,
    ::testing::Combine(::testing::Values(PlannerKind::kRrtConnect,
                                         PlannerKind::kRrtStar,
                                         PlannerKind::kPrmStar),
                       ::testing::Values(FlightSpaceKind::kR3Yaw)),
    NameOf);

TEST(OmplPlanner3dOptions, DefaultIsValid) {
  EXPECT_NO_THROW(OmplPlanner3dOptions{}.Validate());
}

TEST(OmplPlanner3dOptions, RejectsBadValuesNamingThem) {
  OmplPlanner3dOptions options;
  options.bounds_max = {10, 10, 0};
  EXPECT_THAT([&] { options.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("planner bounds [0 0 0] to [10 10  0], expected "
                            "min < max")));
  options = {};
  options.planner = PlannerKind::kAStar;
  EXPECT_THAT([&] { options.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("planner = astar is not an OMPL planner")));
  options.space = FlightSpaceKind::kR3Yaw;
  options.planner = PlannerKind::kBitStar;
  EXPECT_THAT([&] { options.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("planner = bitstar cannot search r3yaw")));
  EXPECT_THAT([] { ParseFlightSpaceKind("se3"); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "unknown flight space 'se3'; expected r3 or r3yaw")));
  EXPECT_THAT([&] { OctreeSphereChecker(mapping::WorldModel(), 0); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "drone radius = 0 m, expected [0.001, 1000] metres")));
}

TEST(OmplPlanner3d, TheSameSeedFliesTheSamePath) {
  const mapping::WorldModel model = Room();
  const OctreeSphereChecker checker(model, kRadius);
  OmplPlanner3dOptions options;
  options.bounds_max = {8, 6, 4};
  options.max_iterations = 5000;
  options.time_limit = 10;
  options.seed = 3;
  for (const FlightSpaceKind space :
       {FlightSpaceKind::kR3, FlightSpaceKind::kR3Yaw}) {
    options.space = space;
    OmplPlanner3d a(checker, options), b(checker, options);
    const PlanResult3d first = a.Plan(kThroughTheWindow);
    ASSERT_TRUE(first.solved());
    EXPECT_EQ(first.path, b.Plan(kThroughTheWindow).path);
    // The next call draws other seeds: another path.
    EXPECT_NE(first.path, a.Plan(kThroughTheWindow).path);
  }
}

}  // namespace
}  // namespace volohm::planning
