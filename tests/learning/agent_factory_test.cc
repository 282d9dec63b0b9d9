#include "learning/agent_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "learning/episode.h"
#include "learning/frozen_lake.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(AgentConfig, DefaultIsValid) { EXPECT_NO_THROW(AgentConfig{}.Validate()); }

int GreedyRouteLength(FrozenLake& env, const Agent& agent, core::Rng& rng,
                      int* end_state) {
  int s = env.Reset(rng), steps = 0;
  while (!env.IsTerminalState(s) && steps < 20) {
    s = env.Step(agent.learner().Greedy(s, rng), rng).state;
    ++steps;
  }
  *end_state = s;
  return steps;
}

// A contract every agent but Dyna-Q+ meets: after 2000 episodes on the
// deterministic 4x4 map its greedy route is a shortest one.
class EveryAgent : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAgent, LearnsTheDeterministicMap) {
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), {});
  Agent agent = MakeAgent(GetParam(), 16, 4, {});
  EXPECT_EQ(agent.name(), GetParam());
  core::Rng rng(21);
  for (int i = 0; i < 2000; ++i) RunEpisode(env, agent, rng);
  int end_state = 0;
  EXPECT_EQ(GreedyRouteLength(env, agent, rng, &end_state), 6);
  EXPECT_EQ(end_state, 15);
}

// A copy is a fork: from the same state and random stream the two go on
// identically, and learning in one leaves the other alone.
TEST_P(EveryAgent, ACopyGoesOnAsTheOriginalWouldAndIndependently) {
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), {});
  Agent agent = MakeAgent(GetParam(), 16, 4, {});
  core::Rng rng(5);
  for (int i = 0; i < 50; ++i) RunEpisode(env, agent, rng);
  Agent copy = agent;
  core::Rng rng_copy = rng;
  FrozenLake env_copy = env;
  for (int i = 0; i < 50; ++i) {
    const EpisodeOutcome a = RunEpisode(env, agent, rng);
    const EpisodeOutcome b = RunEpisode(env_copy, copy, rng_copy);
    ASSERT_EQ(a.steps, b.steps) << "episode " << i;
    ASSERT_EQ(a.episode_return, b.episode_return);
  }
  for (int s = 0; s < 16; ++s) {
    for (int a = 0; a < 4; ++a) {
      ASSERT_EQ(agent.learner().q(s, a), copy.learner().q(s, a));
    }
  }
  EXPECT_EQ(agent.episode_epsilon(), copy.episode_epsilon());
  copy.mutable_learner().set_q(0, 0, 123.0);
  EXPECT_NE(agent.learner().q(0, 0), 123.0);
}

INSTANTIATE_TEST_SUITE_P(KnownAgents, EveryAgent,
                         ::testing::Values("fixed", "random", "volitional",
                                           "volitional-local", "vdbe",
                                           "ph-reset", "dyna-q"));

// A property of Dyna-Q+ itself, not of this code: its planning bonus kappa *
// sqrt(tau) also rewards bumping into a wall (a self-loop), whose value then
// grows to bonus / (1 - gamma). With gamma 0.99 that outweighs the goal, and
// the greedy route circles.
TEST(DynaQPlus, BonusOnSelfLoopsOutweighsTheGoalWithGammaNearOne) {
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), {});
  Agent agent = MakeAgent("dyna-q-plus", 16, 4, {});
  core::Rng rng(21);
  for (int i = 0; i < 2000; ++i) RunEpisode(env, agent, rng);
  int end_state = 0;
  EXPECT_EQ(GreedyRouteLength(env, agent, rng, &end_state), 20);
  EXPECT_NE(end_state, 15);
}

TEST(MakeAgent, UnknownNameListsTheKnownOnes) {
  EXPECT_THAT([] { MakeAgent("greedy", 16, 4, {}); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("unknown agent 'greedy'; expected one of fixed, "
                            "random, volitional")));
}

}  // namespace
}  // namespace volohm::learning
