#include "navigation/navigation_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::navigation {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(NavOptions, DefaultSettingsAreValid) {
  EXPECT_NO_THROW(NavOptions().ValidateSettings());
}

TEST(NavConfig, WhatItWritesItReadsBack) {
  NavOptions o;
  o.seed = 42;
  o.episodes = 77;
  o.controllers = ParseNavControllers("planner,hybrid:vdbe,learner:fixed");
  o.local_radius = 3;
  o.rewards.step_reward = -0.01;
  o.planner_time_limit = 0.5;
  o.planner_iterations = 1234;
  o.planner_trips = 0;
  o.agent.learner.alpha = 0.25;
  o.agent.volitional.spike = 0.7;
  o.agent.volitional.decay = learning::VolitionalDecay::kExponential;
  o.agent.volitional.trigger = learning::VolitionalTrigger::kBoth;
  o.agent.ph_reset.test.lambda = 9;
  o.agent.dyna_epsilon = 0.2;
  const nlohmann::json written = NavConfigToJson(o);
  NavOptions read;
  ApplyNavConfig(written.dump(), "written.json", read);
  EXPECT_EQ(NavConfigToJson(read), written);
  EXPECT_EQ(read.controllers.size(), 3u);
  EXPECT_EQ(read.controllers[1].rule, "vdbe");
  EXPECT_EQ(read.agent.volitional.decay,
            learning::VolitionalDecay::kExponential);
}

TEST(NavConfig, KeysLeftOutKeepTheirValues) {
  NavOptions o;
  o.seed = 9;
  ApplyNavConfig("episodes: 5\nvolitional: {spike: 0.5}\n", "c.yaml", o);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(o.episodes, 5);
  EXPECT_EQ(o.agent.volitional.spike, 0.5);
  EXPECT_EQ(o.agent.volitional.floor, NavOptions().agent.volitional.floor);
}

TEST(NavConfig, ErrorsNameTheFileTheLineAndTheKey) {
  NavOptions o;
  EXPECT_THAT([&] { ApplyNavConfig("seed: 1\nspeed: 2\n", "c.yaml", o); },
              ThrowsMessage<core::InputError>(
                  AllOf(HasSubstr("c.yaml:2"), HasSubstr("unknown key 'speed'"),
                        HasSubstr("expected one of"))));
  EXPECT_THAT(
      [&] { ApplyNavConfig("planner: {iterations: many}\n", "c.yaml", o); },
      ThrowsMessage<core::InputError>(AllOf(HasSubstr("c.yaml:1"),
                                            HasSubstr("'planner.iterations'"),
                                            HasSubstr("expected an integer"))));
  EXPECT_THAT(
      [&] { ApplyNavConfig("volitional: {decay: linear}\n", "c.yaml", o); },
      ThrowsMessage<core::InputError>(
          AllOf(HasSubstr("'volitional.decay'"),
                HasSubstr("expected one of multiplicative, exponential"))));
  EXPECT_THAT(
      [&] { ApplyNavConfig("controllers: planner,robot\n", "c.yaml", o); },
      ThrowsMessage<core::InputError>(AllOf(
          HasSubstr("c.yaml:1"), HasSubstr("unknown controller 'robot'"))));
  EXPECT_THAT([&] { ApplyNavConfig("local_radius: -1\n", "c.yaml", o); },
              ThrowsMessage<core::InputError>(
                  AllOf(HasSubstr("c.yaml"), HasSubstr("local_radius = -1"))));
  EXPECT_THAT([&] { ApplyNavConfig("planner: {trips: -2}\n", "c.yaml", o); },
              ThrowsMessage<core::InputError>(
                  AllOf(HasSubstr("c.yaml"), HasSubstr("planner trips = -2"),
                        HasSubstr("expected >= 0"))));
}

}  // namespace
}  // namespace volohm::navigation
