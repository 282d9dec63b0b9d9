#include "navigation/value_prior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/grid_astar.h"

namespace volohm::navigation {
namespace {

constexpr int kLeft = 0, kDown = 1, kRight = 2, kUp = 3;

const char* kCorridor = R"(name: wall
world:
  grid: |
    .....
    .###.
    .....
  voxel_size: 0.2
sensor:
  beams: 90
  range_noise_sd: 0.02
start: [0, 0]
goal: [2, 4]
)";

// A 3 x 5 world with a wall in the middle, mapped completely: the robot has
// scanned from every free cell.
class MappedWall : public ::testing::Test {
 protected:
  MappedWall() : scenario_(ParseScenario(kCorridor, "wall.yaml")) {
    world_ = std::make_unique<NavWorld>(scenario_, 3);
    for (int r = 0; r < scenario_.rows; ++r) {
      for (int c = 0; c < scenario_.cols; ++c) {
        if (scenario_.Blocked({r, c})) continue;
        world_->Teleport(world_->Centre({r, c}));
        world_->Scan();
      }
    }
    env_ = std::make_unique<SubgoalNavEnv>(*world_);
  }
  learning::QLearner Optimistic(double gamma) const {
    learning::QLearnerOptions options;
    options.gamma = gamma;
    options.initial_q = 1.0;
    return learning::QLearner(env_->NumStates(), env_->NumActions(), options);
  }
  NavScenario scenario_;
  std::unique_ptr<NavWorld> world_;
  std::unique_ptr<SubgoalNavEnv> env_;
};

TEST_F(MappedWall, SubgoalsToGoalAreTheShortestRoutesOnTheMappedCells) {
  const core::Grid<int> subgoals = SubgoalsToGoal(*env_);
  core::Grid<uint8_t> truth(scenario_.rows, scenario_.cols, 0);
  for (int i = 0; i < truth.size(); ++i)
    truth[i] = scenario_.Blocked(truth.CellOf(i));
  for (int i = 0; i < truth.size(); ++i) {
    const core::Cell cell = truth.CellOf(i);
    if (truth[i]) {
      EXPECT_EQ(subgoals.at(cell), -1) << cell;
      continue;
    }
    const auto r = planning::GridAStar(truth, cell, scenario_.goal,
                                       planning::Connectivity::kFour);
    EXPECT_EQ(subgoals.at(cell), static_cast<int>(r.length)) << cell;
  }
}

TEST(RouteReturn, DiscountsStepsAndTheGoal) {
  SubgoalNavOptions r;
  r.goal_reward = 1.0;
  r.step_reward = -0.1;
  EXPECT_DOUBLE_EQ(RouteReturn(1, 0.9, r), 1.0);
  EXPECT_DOUBLE_EQ(RouteReturn(3, 0.9, r), -0.1 - 0.09 + 0.81);
}

TEST_F(MappedWall, CapsOnlyTheValuesTheBeliefNoLongerAllows) {
  const double gamma = 0.9;
  learning::QLearner q = Optimistic(gamma);
  const int start = env_->StateOf({0, 0});
  q.set_q(start, kDown, 0.1);  // already below its bound: kept
  const int lowered = CapValuesByBelief(q, *env_);
  EXPECT_GT(lowered, 0);
  // From the start, 6 subgoals to the goal either way round the wall.
  EXPECT_DOUBLE_EQ(q.q(start, kRight), std::pow(gamma, 5));
  EXPECT_DOUBLE_EQ(q.q(start, kDown), 0.1);
  // Off the grid: the robot stays, one subgoal spent.
  EXPECT_DOUBLE_EQ(q.q(start, kLeft), std::pow(gamma, 6));
  EXPECT_DOUBLE_EQ(q.q(start, kUp), std::pow(gamma, 6));
  // Into the wall from above: refused, so one subgoal spent on top of the 4
  // from (0, 2).
  const int above = env_->StateOf({0, 2});
  EXPECT_DOUBLE_EQ(q.q(above, kDown), std::pow(gamma, 4));
  // Next to the goal, the move onto it keeps the goal reward.
  EXPECT_DOUBLE_EQ(q.q(env_->StateOf({1, 4}), kDown), 1.0);
  EXPECT_EQ(CapValuesByBelief(q, *env_), 0);  // a bound is applied once
}

TEST_F(MappedWall, NoBoundWhenStepsPay) {
  SubgoalNavOptions paying;
  paying.step_reward = 0.01;  // a longer route could earn more
  SubgoalNavEnv env(*world_, paying);
  learning::QLearner q = Optimistic(0.9);
  EXPECT_EQ(CapValuesByBelief(q, env), 0);
  EXPECT_DOUBLE_EQ(q.q(0, kRight), 1.0);
}

TEST_F(MappedWall, TheSeededRouteIsGreedyAndWorthItsReturn) {
  const double gamma = 0.9;
  learning::QLearner q = Optimistic(gamma);
  const std::vector<core::Cell> route = {{0, 0}, {1, 0}, {2, 0}, {2, 1},
                                         {2, 2}, {2, 3}, {2, 4}};
  EXPECT_EQ(SeedRoute(q, *env_, route), 6);
  std::vector<int> best(env_->NumActions());
  for (size_t i = 0; i + 1 < route.size(); ++i) {
    const int s = env_->StateOf(route[i]);
    ASSERT_EQ(q.GreedyActions(s, best.data()), 1) << route[i];
    EXPECT_EQ(env_->Target(route[i], best[0]), route[i + 1]);
    const int left = static_cast<int>(route.size() - 1 - i);
    EXPECT_DOUBLE_EQ(q.MaxQ(s), std::pow(gamma, left - 1));
  }
}

}  // namespace
}  // namespace volohm::navigation
