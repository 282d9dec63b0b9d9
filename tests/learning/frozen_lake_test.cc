#include "learning/frozen_lake.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/frozen_lake_map.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

nlohmann::json ReadJson(const std::string& name) {
  std::ifstream in(std::string(VOLOHM_SHARED_DATA) + "/gymnasium/" + name);
  EXPECT_TRUE(in.good()) << name;
  return nlohmann::json::parse(in);
}

// Every entry of Gymnasium's P[s][a], in order and bit for bit, for both maps
// and both modes.
class GymnasiumTables : public ::testing::TestWithParam<std::string> {};

TEST_P(GymnasiumTables, EveryTransitionMatches) {
  const nlohmann::json table = ReadJson(GetParam());
  const std::string map_name = table["map_name"];
  FrozenLakeOptions options;
  options.slippery = table["is_slippery"];
  const FrozenLake env(core::NamedFrozenLakeMap(map_name), options);
  ASSERT_EQ(env.NumStates(), table["nS"].get<int>());
  for (int s = 0; s < env.NumStates(); ++s) {
    for (int a = 0; a < 4; ++a) {
      const auto& expected = table["P"][std::to_string(s)][std::to_string(a)];
      const auto* begin = env.TransitionsBegin(s, a);
      const auto* end = env.TransitionsEnd(s, a);
      ASSERT_EQ(static_cast<size_t>(end - begin), expected.size())
          << "s " << s << " a " << a;
      for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(begin[i].probability, expected[i][0].get<double>())
            << "s " << s << " a " << a;
        EXPECT_EQ(begin[i].next_state, expected[i][1].get<int>())
            << "s " << s << " a " << a;
        EXPECT_EQ(begin[i].reward, expected[i][2].get<double>())
            << "s " << s << " a " << a;
        EXPECT_EQ(begin[i].terminated, expected[i][3].get<bool>())
            << "s " << s << " a " << a;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllTables, GymnasiumTables,
                         ::testing::Values("P_4x4_deterministic.json",
                                           "P_4x4_slippery.json",
                                           "P_8x8_deterministic.json",
                                           "P_8x8_slippery.json"));

TEST(FrozenLake, DeterministicShortestRouteReachesTheGoal) {
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), {});
  core::Rng rng(1);
  EXPECT_EQ(env.Reset(rng), 0);
  // DOWN DOWN RIGHT RIGHT DOWN RIGHT: 0 4 8 9 10 14 15.
  const int route[] = {1, 1, 2, 2, 1, 2};
  StepResult r;
  for (const int a : route) r = env.Step(a, rng);
  EXPECT_EQ(r.state, 15);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_TRUE(r.terminated);
}

TEST(FrozenLake, StepCapTruncatesOnTheLastStep) {
  FrozenLakeOptions options;
  options.max_episode_steps = 3;
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), options);
  core::Rng rng(1);
  env.Reset(rng);
  EXPECT_FALSE(env.Step(0, rng).truncated);  // LEFT into the wall: stays at 0
  EXPECT_FALSE(env.Step(3, rng).truncated);
  const StepResult r = env.Step(0, rng);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

TEST(FrozenLake, RegisteredStepCaps) {
  EXPECT_EQ(RegisteredStepCap("4x4"), 100);
  EXPECT_EQ(RegisteredStepCap("8x8"), 200);
  EXPECT_EQ(RegisteredStepCap("my_map.txt"), 100);
}

TEST(FrozenLake, SlipperyMovesFollowTheSuccessRate) {
  FrozenLakeOptions options;
  options.slippery = true;
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), options);
  core::Rng rng(3);
  int counts[16] = {};
  for (int i = 0; i < 30000; ++i) {
    env.Reset(rng);
    ++counts[env.Step(1, rng).state];  // DOWN from 0: to 0 (LEFT), 4 (DOWN) or
                                       // 1 (RIGHT)
  }
  EXPECT_NEAR(counts[0], 10000, 400);
  EXPECT_NEAR(counts[4], 10000, 400);
  EXPECT_NEAR(counts[1], 10000, 400);
}

TEST(FrozenLake, SetHolesMakesCellsAbsorbingHazards) {
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), {});
  env.SetHoles({9});
  EXPECT_TRUE(env.IsTerminalState(9));
  const auto* into = env.TransitionsBegin(8, 2);  // RIGHT from 8 enters 9
  EXPECT_EQ(into->next_state, 9);
  EXPECT_TRUE(into->terminated);
  EXPECT_EQ(into->reward, 0.0);
  const auto* from = env.TransitionsBegin(9, 1);
  EXPECT_EQ(from->next_state, 9);
  EXPECT_TRUE(from->terminated);
  EXPECT_THAT([&] { env.SetHoles({16}); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("hole cell 16 lies outside the 4x4 map")));
}

TEST(FrozenLake, RewardScheduleIsApplied) {
  FrozenLakeOptions options;
  options.reward_schedule = {10.0, -1.0, -0.01};
  FrozenLake env(core::NamedFrozenLakeMap("4x4"), options);
  EXPECT_EQ(env.TransitionsBegin(14, 2)->reward, 10.0);
  EXPECT_EQ(env.TransitionsBegin(4, 2)->reward, -1.0);
  EXPECT_EQ(env.TransitionsBegin(0, 2)->reward, -0.01);
  EXPECT_EQ(env.TransitionsBegin(5, 2)->reward,
            0.0);  // absorbing entries stay 0
}

// Gymnasium's categorical_sample given its draw: the first entry whose
// cumulative probability exceeds u. Slippery RIGHT from state 0 of 4x4 goes
// DOWN (to 4), RIGHT (1) or UP (stays at 0), a third each.
TEST(FrozenLake, StepWithDrawPicksAsGymnasiumsCategoricalSample) {
  FrozenLakeOptions options;
  options.slippery = true;
  FrozenLake lake(core::NamedFrozenLakeMap("4x4"), options);
  const std::vector<std::pair<double, int>> draws = {
      {0.0, 4}, {0.3333, 4}, {0.34, 1}, {0.6666, 1}, {0.9999, 0}};
  for (const auto& [u, next] : draws) {
    EXPECT_EQ(lake.ResetWithDraw(0.5), 0);
    EXPECT_EQ(lake.StepWithDraw(2, u).next_state, next) << "u = " << u;
  }
  EXPECT_THAT([&] { lake.StepWithDraw(4, 0.5); },
              ThrowsMessage<core::InputError>(HasSubstr("action 4 is out")));
}

// Several start tiles: 1/k each, in row-major order.
TEST(FrozenLake, ResetWithDrawSpreadsOverTheStartTiles) {
  FrozenLake lake(core::ParseFrozenLakeMap("SFFS\nFHFF\nFFFG\n", "test"),
                  FrozenLakeOptions());
  EXPECT_EQ(lake.ResetWithDraw(0.2), 0);
  EXPECT_EQ(lake.ResetWithDraw(0.7), 3);
}

TEST(FrozenLakeOptions, DefaultIsValid) {
  EXPECT_NO_THROW(FrozenLakeOptions{}.Validate());
}

TEST(FrozenLakeOptions, RejectsBadValues) {
  FrozenLakeOptions o;
  o.success_rate = 1.5;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(HasSubstr(
                                         "frozen_lake.success_rate = 1.5")));
  o = {};
  o.max_episode_steps = 0;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("max_episode_steps = 0")));
}

}  // namespace
}  // namespace volohm::learning
