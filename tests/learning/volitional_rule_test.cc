#include "learning/volitional_rule.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "learning/local_volitional_rule.h"

namespace volohm::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void Episodes(VolitionalRule& rule, int count, double episode_return) {
  for (int i = 0; i < count; ++i) rule.EndEpisode({episode_return, 6});
}

TEST(VolitionalOptions, DefaultIsValid) {
  EXPECT_NO_THROW(VolitionalOptions{}.Validate());
}

TEST(VolitionalOptions, RejectsBadValues) {
  VolitionalOptions o;
  o.factor = 1.0;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(HasSubstr(
                                         "volitional.factor = 1 is invalid")));
  o = {};
  o.spike = 0.05;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("volitional.spike = 0.05 is invalid")));
  o = {};
  o.window = 0;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("volitional.window = 0")));
  o = {};
  o.refractory_episodes = -2;
  EXPECT_THAT(
      [&] { o.Validate(); },
      ThrowsMessage<core::InputError>(HasSubstr("refractory_episodes = -2")));
}

TEST(VolitionalRule, StartsAtTheFloor) {
  VolitionalRule rule({});
  EXPECT_DOUBLE_EQ(rule.epsilon(), 0.1);
}

TEST(VolitionalRule, DropDetectorWaitsForMastery) {
  VolitionalRule rule({});
  Episodes(rule, 20, 0.0);
  EXPECT_EQ(rule.triggers(), 0);
  rule.OnMastery();
  Episodes(rule, 4, 0.0);
  EXPECT_EQ(rule.triggers(), 0);  // the window of 5 is not full yet
  Episodes(rule, 1, 0.0);
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 1.0);
}

TEST(VolitionalRule, ArmedFromTheStartWhenAsked) {
  VolitionalOptions o;
  o.arm_after_mastery = false;
  VolitionalRule rule(o);
  Episodes(rule, 5, 0.0);
  EXPECT_EQ(rule.triggers(), 1);
}

TEST(VolitionalRule, SpikeDecaysMultiplicativelyToTheFloor) {
  VolitionalRule rule({});
  rule.OnMastery();
  Episodes(rule, 5, 0.0);
  ASSERT_DOUBLE_EQ(rule.epsilon(), 1.0);
  Episodes(rule, 1, 1.0);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 0.95);
  Episodes(rule, 1, 1.0);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 0.95 * 0.95);
  Episodes(rule, 100, 1.0);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 0.1);
}

TEST(VolitionalRule, NoRetriggerUntilBackAtTheFloor) {
  VolitionalRule rule({});
  rule.OnMastery();
  Episodes(rule, 5, 0.0);
  // 1.0 * 0.95^k reaches 0.1 + 0.009 after 43 decays; until then low returns do
  // not re-spike.
  Episodes(rule, 40, 0.0);
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_LT(rule.epsilon(), 0.2);
  Episodes(rule, 10, 0.0);
  EXPECT_EQ(rule.triggers(), 2);
}

TEST(VolitionalRule, CountedRefractoryPeriod) {
  VolitionalOptions o;
  o.refractory_episodes = 3;
  VolitionalRule rule(o);
  rule.OnMastery();
  Episodes(rule, 5, 0.0);
  Episodes(rule, 2, 0.0);
  EXPECT_EQ(rule.triggers(), 1);
  Episodes(rule, 1, 0.0);
  EXPECT_EQ(rule.triggers(), 2);
}

TEST(VolitionalRule, HighReturnsNeverTrigger) {
  VolitionalRule rule({});
  rule.OnMastery();
  Episodes(rule, 100, 1.0);
  EXPECT_EQ(rule.triggers(), 0);
}

TEST(VolitionalRule, OmEventTriggerRespondsToTheMapSignal) {
  VolitionalOptions o;
  o.trigger = VolitionalTrigger::kOmEvent;
  VolitionalRule rule(o);
  rule.OnMastery();
  Episodes(rule, 10, 0.0);
  EXPECT_EQ(rule.triggers(), 0);  // drops are ignored
  rule.OnOmEvent();
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 1.0);
  VolitionalRule drop_only({});
  drop_only.OnOmEvent();
  EXPECT_EQ(drop_only.triggers(), 0);
}

// One change seen cell by cell arrives as several Om events: while epsilon
// is still decaying from the first spike, the others do not re-spike.
TEST(VolitionalRule, OmEventsWhileRecoveringDoNotRespike) {
  VolitionalOptions o;
  o.trigger = VolitionalTrigger::kOmEvent;
  VolitionalRule rule(o);
  rule.OnOmEvent();
  Episodes(rule, 10, 1.0);
  const double decayed = rule.epsilon();
  rule.OnOmEvent();
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.epsilon(), decayed);
  Episodes(rule, 40, 1.0);  // back at the floor
  rule.OnOmEvent();
  EXPECT_EQ(rule.triggers(), 2);
  EXPECT_DOUBLE_EQ(rule.epsilon(), 1.0);
}

TEST(VolitionalRule, ExponentialDecayInSteps) {
  VolitionalOptions o;
  o.trigger = VolitionalTrigger::kBoth;
  o.decay = VolitionalDecay::kExponential;
  o.rate = 0.01;
  VolitionalRule rule(o);
  EXPECT_TRUE(rule.per_step());
  rule.OnOmEvent();
  for (int t = 0; t < 100; ++t) rule.AfterUpdate(0, 0.0);
  EXPECT_NEAR(rule.StepEpsilon(0), 0.1 + 0.9 * std::exp(-1.0), 1e-12);
  rule.EndEpisode({1.0, 100});
  EXPECT_NEAR(rule.epsilon(), 0.1 + 0.9 * std::exp(-1.0),
              1e-12);  // episodes do not decay it
}

}  // namespace
}  // namespace volohm::learning

namespace volohm::learning {
namespace {

// volitional-local: the spike of an event with a place applies in its states
// alone, the floor elsewhere; an event without a place spikes everywhere.
TEST(LocalVolitionalRule, SpikesOnlyNearThePlaceOfTheChange) {
  VolitionalOptions o;
  o.trigger = VolitionalTrigger::kOmEvent;
  LocalVolitionalRule rule(6, o);
  EXPECT_TRUE(rule.per_step());
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(0), o.floor);
  rule.OnOmEventAt({2, 3});
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(2), o.spike);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(3), o.spike);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(0), o.floor);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(5), o.floor);
  // Near the change it decays as the volitional rule does.
  for (int i = 0; i < 10; ++i) rule.EndEpisode({1.0, 6});
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(2), o.spike * std::pow(o.factor, 10));
  // While recovering, a second event neither re-spikes nor moves the place.
  rule.OnOmEventAt({5});
  EXPECT_EQ(rule.triggers(), 1);
  EXPECT_DOUBLE_EQ(rule.StepEpsilon(5), o.floor);
  // Back at the floor, an event without a place spikes every state.
  for (int i = 0; i < 200; ++i) rule.EndEpisode({1.0, 6});
  rule.OnOmEvent();
  EXPECT_EQ(rule.triggers(), 2);
  for (int s = 0; s < 6; ++s) EXPECT_DOUBLE_EQ(rule.StepEpsilon(s), o.spike);
  // A fork keeps the place.
  const std::unique_ptr<ExplorationRule> copy = rule.Clone();
  EXPECT_DOUBLE_EQ(copy->StepEpsilon(4), o.spike);
}

}  // namespace
}  // namespace volohm::learning
