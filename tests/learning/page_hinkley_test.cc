#include "learning/page_hinkley.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"

namespace volohm::learning {
namespace {

TEST(PageHinkleyOptions, DefaultIsValid) {
  EXPECT_NO_THROW(PageHinkleyOptions{}.Validate());
}

TEST(PageHinkley, StableStreamDoesNotAlarmWithTheDefaults) {
  PageHinkley test({});
  core::Rng rng(4);
  for (int i = 0; i < 2000; ++i)
    EXPECT_FALSE(test.Add(rng.Bernoulli(0.9) ? 1.0 : 0.0)) << i;
}

TEST(PageHinkley, DropAlarmsWithinAFewObservations) {
  PageHinkley test({0.05, 3.0});
  for (int i = 0; i < 100; ++i) ASSERT_FALSE(test.Add(1.0));
  int delay = 0;
  while (!test.Add(0.0)) ++delay;
  // Each 0 adds about 1 - 0.05 to the statistic: 3 / 0.95 -> the 4th zero
  // alarms.
  EXPECT_EQ(delay, 3);
  EXPECT_DOUBLE_EQ(test.statistic(), 0.0);  // restarted
}

TEST(PageHinkley, TightThresholdGivesFalseAlarmsOnAStableStream) {
  PageHinkley test({0.05, 3.0});
  core::Rng rng(4);
  int alarms = 0;
  for (int i = 0; i < 2000; ++i)
    alarms += test.Add(rng.Bernoulli(0.9) ? 1.0 : 0.0);
  EXPECT_GT(alarms, 0);
}

TEST(PageHinkley, RiseDoesNotAlarm) {
  PageHinkley test({0.05, 3.0});
  for (int i = 0; i < 50; ++i) ASSERT_FALSE(test.Add(0.0));
  for (int i = 0; i < 50; ++i) ASSERT_FALSE(test.Add(1.0));
}

TEST(PageHinkleyOptions, RejectsNonPositiveThreshold) {
  PageHinkleyOptions o;
  o.lambda = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("ph.lambda = 0")));
}

}  // namespace
}  // namespace volohm::learning
