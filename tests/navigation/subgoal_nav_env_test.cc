#include "navigation/subgoal_nav_env.h"

#include <gtest/gtest.h>

#include "learning/agent_factory.h"
#include "learning/episode.h"
#include "navigation/builtin_scenarios.h"

namespace volohm::navigation {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;
constexpr int kLeft = 0, kDown = 1, kRight = 2, kUp = 3;

class LiftedLake : public ::testing::Test {
 protected:
  explicit LiftedLake(int max_steps = 100)
      : scenario_(BuiltinScenario("frozenlake4x4", kData)) {
    scenario_.max_steps = max_steps;
    world_ = std::make_unique<NavWorld>(scenario_, 5);
    env_ = std::make_unique<SubgoalNavEnv>(*world_);
  }
  NavScenario scenario_;
  std::unique_ptr<NavWorld> world_;
  std::unique_ptr<SubgoalNavEnv> env_;
  core::Rng rng_{1};
};

TEST_F(LiftedLake, TheShortestRouteReachesTheGoal) {
  EXPECT_EQ(env_->NumStates(), 16);
  EXPECT_EQ(env_->NumActions(), 4);
  int state = env_->Reset(rng_);
  EXPECT_EQ(state, 0);
  double total = 0;
  learning::StepResult step;
  for (int action : {kRight, kRight, kDown, kDown, kDown, kRight}) {
    step = env_->Step(action, rng_);
    total += step.reward;
    if (step.terminated) break;
  }
  EXPECT_TRUE(step.terminated);
  EXPECT_EQ(env_->last_outcome(), SubgoalOutcome::kGoal);
  EXPECT_EQ(step.state, 15);
  EXPECT_EQ(total, 1.0);
  EXPECT_NEAR(world_->time(), 6.0 / scenario_.speed, 1e-9);
  EXPECT_EQ(world_->collisions(), 0);
}

TEST_F(LiftedLake, AKnownPillarIsRefusedWithoutAMove) {
  env_->Reset(rng_);
  EXPECT_FALSE(env_->Step(kDown, rng_).terminated);  // state 4
  const learning::StepResult refused =
      env_->Step(kRight, rng_);  // state 5: a pillar
  EXPECT_FALSE(refused.terminated);
  EXPECT_EQ(env_->last_outcome(), SubgoalOutcome::kKnownBlocked);
  EXPECT_EQ(refused.state, 4);
  EXPECT_EQ(world_->collisions(), 0);
}

// An obstacle the robot has not seen (no scan yet: the belief is empty): the
// motion is tried, the ground truth stops it, and the episode ends as a
// hazard.
TEST(SubgoalNavEnv, AnUnseenObstacleIsAHazardThatEndsTheEpisode) {
  const NavScenario s = ParseScenario(
      "world:\n  grid: |\n    .#.\n    ...\nstart: [0, 0]\ngoal: [1, 2]\n",
      "two_rows.yaml");
  NavWorld world(s, 1);
  SubgoalNavEnv env(world);
  core::Rng rng(2);
  const learning::StepResult hit = env.Step(kRight, rng);
  EXPECT_TRUE(hit.terminated);
  EXPECT_EQ(env.last_outcome(), SubgoalOutcome::kCollision);
  EXPECT_EQ(hit.reward, 0.0);
  EXPECT_EQ(hit.state, 0);
  EXPECT_EQ(world.collisions(), 1);
}

TEST_F(LiftedLake, ASubgoalOffTheGridLeavesTheRobotWhereItIs) {
  env_->Reset(rng_);
  const learning::StepResult off = env_->Step(kLeft, rng_);
  EXPECT_FALSE(off.terminated);
  EXPECT_EQ(env_->last_outcome(), SubgoalOutcome::kOffGrid);
  EXPECT_FALSE(IsHazard(SubgoalOutcome::kOffGrid));
  EXPECT_EQ(off.state, 0);
  EXPECT_EQ(world_->position(), world_->Centre({0, 0}));
}

TEST_F(LiftedLake, TheBeliefPersistsAcrossEpisodes) {
  env_->Reset(rng_);
  env_->Step(kRight, rng_);
  env_->Step(kRight, rng_);
  const size_t known = world_->belief().num_leaf_nodes();
  env_->Reset(rng_);
  EXPECT_GE(world_->belief().num_leaf_nodes(), known);
  EXPECT_EQ(world_->position(), world_->Centre({0, 0}));
}

class ShortLake : public LiftedLake {
 protected:
  ShortLake() : LiftedLake(3) {}
};

TEST_F(ShortLake, TheStepCapTruncates) {
  env_->Reset(rng_);
  EXPECT_FALSE(env_->Step(kRight, rng_).truncated);
  EXPECT_FALSE(env_->Step(kLeft, rng_).truncated);
  const learning::StepResult third = env_->Step(kRight, rng_);
  EXPECT_TRUE(third.truncated);
  EXPECT_FALSE(third.terminated);
}

// Q-learning over subgoals finds the lifted lake's 6-move route.
TEST_F(LiftedLake, QLearningLearnsTheRoute) {
  learning::AgentConfig config;
  config.fixed.epsilon = 0.2;
  config.learner.gamma = 0.95;
  learning::Agent agent = learning::MakeAgent("fixed", env_->NumStates(),
                                              env_->NumActions(), config);
  int successes = 0;
  for (int episode = 0; episode < 300; ++episode) {
    successes += learning::RunEpisode(*env_, agent, rng_).episode_return > 0;
  }
  EXPECT_GT(successes, 5);
  // The greedy route from the start.
  int state = 0, moves = 0;
  core::Rng greedy_rng(3);
  while (state != 15 && moves < 20) {
    const core::Cell next = env_->Target(
        env_->CellOf(state), agent.learner().Greedy(state, greedy_rng));
    ASSERT_FALSE(scenario_.Blocked(next)) << "greedy route into a pillar";
    state = env_->StateOf(next);
    ++moves;
  }
  EXPECT_EQ(moves, 6);
}

}  // namespace
}  // namespace volohm::navigation
