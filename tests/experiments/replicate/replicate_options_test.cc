#include "experiments/replicate/replicate_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::replicate {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ReplicateOptions, DefaultIsValid) {
  EXPECT_NO_THROW(ReplicateOptions{}.Validate());
}

TEST(ReplicateOptions, ProtocolsSetTiesMaskingAndBudget) {
  ReplicateOptions o;
  EXPECT_EQ(o.ResolvedBudget(), 1000);
  EXPECT_EQ(o.ResolvedLearner().tie_break, learning::TieBreak::kRandom);
  EXPECT_TRUE(o.ResolvedLearner().mask_terminals);
  o.protocol = Protocol::kReleased;
  EXPECT_EQ(o.ResolvedBudget(), 50);
  EXPECT_EQ(o.ResolvedLearner().tie_break, learning::TieBreak::kFirst);
  EXPECT_FALSE(o.ResolvedLearner().mask_terminals);
  o.budget = 70;
  o.mask_terminals = true;
  EXPECT_EQ(o.ResolvedBudget(), 70);
  EXPECT_TRUE(o.ResolvedLearner().mask_terminals);
}

TEST(ReplicateOptions, StepCapFollowsTheMap) {
  ReplicateOptions o;
  EXPECT_EQ(o.ResolvedEnvironment().max_episode_steps, 100);
  o.map = "8x8";
  EXPECT_EQ(o.ResolvedEnvironment().max_episode_steps, 200);
}

TEST(ReplicateOptions, RejectsBadValuesNamingThem) {
  ReplicateOptions o;
  o.trials = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr("trials = 0")));
  o = {};
  o.agents = {"fixed", "wizard"};
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("unknown agent 'wizard'")));
  o = {};
  o.agents = {"fixed", "fixed"};
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("'fixed' is listed twice")));
  o = {};
  o.budget = -3;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr("budget = -3")));
  o = {};
  o.agent.learner.alpha = NAN;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("learner.alpha = nan")));
}

TEST(EventSpec, ParsesIndicesRowColumnAndAuto) {
  const auto map = core::NamedFrozenLakeMap("4x4");
  EXPECT_EQ(ParseEventSpec("9", map).cells, (std::vector<int>{9}));
  EXPECT_EQ(ParseEventSpec("2:1,10", map).cells, (std::vector<int>{9, 10}));
  EXPECT_TRUE(ParseEventSpec("auto", map).automatic);
  EXPECT_THAT([&] { ParseEventSpec("x9", map); },
              ThrowsMessage<core::InputError>(HasSubstr("'x9' is not a cell")));
  EXPECT_THAT([&] { ParseEventSpec("4:0", map); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("cell 4:0 lies outside the 4x4 map")));
}

TEST(EventSpec, RejectsCellsOutsideTheMapOrDisconnectingTheGoal) {
  const auto map = core::NamedFrozenLakeMap("4x4");
  EXPECT_NO_THROW(ValidateEventCells(map, {9}, "event"));
  EXPECT_THAT([&] { ValidateEventCells(map, {16}, "event"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("event cell 16 lies outside the 4x4 map")));
  EXPECT_THAT([&] { ValidateEventCells(map, {0}, "event"); },
              ThrowsMessage<core::InputError>(HasSubstr("is the start")));
  // 14 is the goal's only free neighbour (11 is a hole): blocking it cuts the
  // goal off.
  EXPECT_THAT(
      [&] { ValidateEventCells(map, {14}, "event"); },
      ThrowsMessage<core::InputError>(HasSubstr("disconnects the goal")));
}

}  // namespace
}  // namespace volohm::replicate
