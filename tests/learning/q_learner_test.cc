#include "learning/q_learner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(QLearnerOptions, DefaultIsValid) {
  EXPECT_NO_THROW(QLearnerOptions{}.Validate());
}

TEST(QLearnerOptions, RejectsOutOfRangeRates) {
  QLearnerOptions o;
  o.alpha = 0;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(HasSubstr(
                                         "learner.alpha = 0 is invalid")));
  o = {};
  o.gamma = NAN;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(HasSubstr(
                                         "learner.gamma = nan is invalid")));
}

TEST(QLearner, UpdateFollowsTheQLearningRule) {
  QLearner q(3, 2, {});
  q.set_q(1, 0, 2.0);
  q.set_q(1, 1, 4.0);
  // target = 1 + 0.99 * 4 = 4.96; Q(0,0) = 0 + 0.5 * 4.96.
  const double td = q.Update(0, 0, 1.0, 1, false, 0.5);
  EXPECT_DOUBLE_EQ(td, 4.96);
  EXPECT_DOUBLE_EQ(q.q(0, 0), 2.48);
}

TEST(QLearner, TerminalStatesAreNotBootstrapped) {
  QLearner q(2, 2, {});
  q.set_q(1, 0, 10.0);  // stale values of a state that has just become a hole
  q.Update(0, 0, 0.0, 1, /*terminated=*/true, 0.5);
  EXPECT_DOUBLE_EQ(q.q(0, 0), 0.0);
}

TEST(QLearner, UnmaskedTerminalsBootstrapLikeTheReleasedScript) {
  QLearnerOptions o;
  o.mask_terminals = false;
  QLearner q(2, 2, o);
  q.set_q(1, 0, 10.0);
  q.Update(0, 0, 0.0, 1, /*terminated=*/true, 0.5);
  EXPECT_DOUBLE_EQ(q.q(0, 0), 0.5 * 0.99 * 10.0);
}

TEST(QLearner, FirstIndexTiesPickTheLowestAction) {
  QLearnerOptions o;
  o.tie_break = TieBreak::kFirst;
  QLearner q(1, 4, o);
  q.set_q(0, 1, 1.0);
  q.set_q(0, 3, 1.0);
  core::Rng rng(1);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(q.Greedy(0, rng), 1);
  int actions[4];
  EXPECT_EQ(q.GreedyActions(0, actions), 1);
  EXPECT_EQ(actions[0], 1);
}

TEST(QLearner, RandomTiesAreUniformAmongTheMaximalActions) {
  QLearner q(1, 4, {});
  q.set_q(0, 0, 1.0);
  q.set_q(0, 2, 1.0);
  q.set_q(0, 3, 1.0);
  core::Rng rng(1);
  int counts[4] = {};
  for (int i = 0; i < 30000; ++i) ++counts[q.Greedy(0, rng)];
  EXPECT_EQ(counts[1], 0);
  for (const int a : {0, 2, 3}) EXPECT_NEAR(counts[a], 10000, 400);
  int actions[4];
  EXPECT_EQ(q.GreedyActions(0, actions), 3);
}

TEST(QLearner, GeneralActionCountsWork) {
  QLearner q(1, 6, {});
  q.set_q(0, 5, 2.0);
  core::Rng rng(1);
  EXPECT_EQ(q.Greedy(0, rng), 5);
  EXPECT_DOUBLE_EQ(q.MaxQ(0), 2.0);
}

}  // namespace
}  // namespace volohm::learning
