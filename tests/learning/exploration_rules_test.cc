#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "learning/ph_reset_rule.h"
#include "learning/simple_rules.h"
#include "learning/vdbe_rule.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(FixedEpsilonRule, KeepsItsEpsilon) {
  FixedEpsilonRule rule({0.25});
  core::Rng rng(1);
  for (int i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(rule.BeginEpisode(rng, 0.5).epsilon, 0.25);
    rule.EndEpisode({0.0, 3});
  }
  EXPECT_THAT(
      [] { FixedEpsilonRule({1.5}); },
      ThrowsMessage<core::InputError>(HasSubstr("fixed.epsilon = 1.5")));
}

TEST(RandomEpsilonRule, DrawsUniformlyEachEpisode) {
  RandomEpsilonRule rule({});
  core::Rng rng(2);
  double sum = 0, low = 1, high = 0;
  for (int i = 0; i < 20000; ++i) {
    const double e = rule.BeginEpisode(rng, 0.5).epsilon;
    EXPECT_DOUBLE_EQ(e, rule.epsilon());
    sum += e;
    low = std::min(low, e);
    high = std::max(high, e);
  }
  EXPECT_NEAR(sum / 20000, (0.01 + 0.5) / 2, 0.005);
  EXPECT_GE(low, 0.01);
  EXPECT_LT(high, 0.5);
  EXPECT_THAT(
      [] {
        RandomEpsilonRule({0.6, 0.5});
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("random.high = 0.5 is invalid")));
}

TEST(VdbeRule, FollowsTokicsUpdate) {
  VdbeRule rule(3, 4, {});
  EXPECT_TRUE(rule.per_step());
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(1), 1.0);
  // x = 2: f = (1 - e^-2) / (1 + e^-2); eps = f / 4 + 0.75 * 1.
  rule.AfterUpdate(1, -2.0);
  const double f = (1 - std::exp(-2.0)) / (1 + std::exp(-2.0));
  EXPECT_NEAR(rule.StepEpsilon(1), f / 4 + 0.75, 1e-15);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(0), 1.0);
  // Zero TD errors drive epsilon towards 0.
  for (int i = 0; i < 200; ++i) rule.AfterUpdate(2, 0.0);
  EXPECT_LT(rule.StepEpsilon(2), 1e-20);
}

TEST(VdbeOptions, DefaultIsValidAndSigmaMustBePositive) {
  EXPECT_NO_THROW(VdbeOptions{}.Validate());
  VdbeOptions o;
  o.sigma = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr("vdbe.sigma = 0")));
}

TEST(PhResetRule, DecaysThenResetsOnADrop) {
  PhResetRule rule({});
  core::Rng rng(1);
  EXPECT_DOUBLE_EQ(rule.BeginEpisode(rng, 0.5).epsilon, 1.0);
  for (int i = 0; i < 100; ++i) rule.EndEpisode({1.0, 6});
  EXPECT_DOUBLE_EQ(rule.epsilon(), 0.1);
  const EpisodeSettings decayed = rule.BeginEpisode(rng, 0.5);
  EXPECT_NEAR(decayed.alpha, std::max(0.1, 0.5 * std::pow(0.99, 100)), 1e-12);
  for (int i = 0; i < 10 && rule.triggers() == 0; ++i)
    rule.EndEpisode({0.0, 6});
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 1.0);
  EXPECT_DOUBLE_EQ(rule.BeginEpisode(rng, 0.5).alpha, 0.5);
}

TEST(PhResetOptions, DefaultIsValid) {
  EXPECT_NO_THROW(PhResetOptions{}.Validate());
}

}  // namespace
}  // namespace volohm::learning
