#include "learning/vec_frozen_lake.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/check.h"
#include "core/frozen_lake_map.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Deterministic lakes step as told; Gymnasium's TimeLimit truncates at the
// cap even on a terminal step; the step after an end resets the lake, its
// action ignored (NEXT_STEP autoreset).
TEST(VecFrozenLake, StepsEveryLakeAndResetsOnTheStepAfterAnEnd) {
  FrozenLakeOptions options;  // deterministic
  options.max_episode_steps = 3;
  VecFrozenLake lakes(2, core::NamedFrozenLakeMap("4x4"), options);
  lakes.Seed({1, 2});
  std::vector<int64_t> obs(2);
  std::vector<double> rewards(2);
  bool terminated[2], truncated[2];
  lakes.Reset(obs.data());
  EXPECT_EQ(obs, (std::vector<int64_t>{0, 0}));
  const std::vector<int64_t> down_right = {1, 2};
  lakes.Step(down_right.data(), obs.data(), rewards.data(), terminated,
             truncated);
  EXPECT_EQ(obs, (std::vector<int64_t>{4, 1}));
  lakes.Step(down_right.data(), obs.data(), rewards.data(), terminated,
             truncated);  // lake 0 down into 8; lake 1 right into 2
  lakes.Step(down_right.data(), obs.data(), rewards.data(), terminated,
             truncated);  // lake 0 into the hole 12; lake 1 to 3, cap
  EXPECT_EQ(obs, (std::vector<int64_t>{12, 3}));
  EXPECT_TRUE(terminated[0]);
  EXPECT_TRUE(truncated[0]);  // at the cap too: TimeLimit sets both
  EXPECT_FALSE(terminated[1]);
  EXPECT_TRUE(truncated[1]);
  lakes.Step(down_right.data(), obs.data(), rewards.data(), terminated,
             truncated);  // both reset, actions ignored
  EXPECT_EQ(obs, (std::vector<int64_t>{0, 0}));
  EXPECT_FALSE(terminated[0] || truncated[0] || terminated[1] || truncated[1]);
  EXPECT_EQ(rewards, (std::vector<double>{0, 0}));
}

TEST(VecFrozenLake, BadActionsAndSeedsAreNamedAndStepNothing) {
  VecFrozenLake lakes(3, core::NamedFrozenLakeMap("4x4"), {});
  std::vector<int64_t> obs(3);
  std::vector<double> rewards(3);
  bool terminated[3], truncated[3];
  lakes.Reset(obs.data());
  const std::vector<int64_t> bad = {1, 4, 1};
  EXPECT_THAT(
      [&] {
        lakes.Step(bad.data(), obs.data(), rewards.data(), terminated,
                   truncated);
      },
      ThrowsMessage<core::InputError>(HasSubstr("actions[1] = 4")));
  EXPECT_EQ(lakes.lake(0).state(), 0);  // the first lake did not move
  EXPECT_THAT([&] { lakes.Seed({1}); },
              ThrowsMessage<core::InputError>(HasSubstr("1 seeds for 3")));
  EXPECT_THAT([&] { VecFrozenLake(0, core::NamedFrozenLakeMap("4x4"), {}); },
              ThrowsMessage<core::InputError>(HasSubstr("num_envs = 0")));
}

}  // namespace
}  // namespace volohm::learning
