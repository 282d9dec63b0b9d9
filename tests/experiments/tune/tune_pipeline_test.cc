#include "experiments/tune/tune_pipeline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::tune {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(TuneOptions, TheDefaultNamesNoSourceAndASweepIsValid) {
  EXPECT_THAT([] { TuneOptions().Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("exactly one of --from DIR... (earlier runs' "
                            "outputs) and --sweep")));
  TuneOptions sweep;
  sweep.sweep = true;
  EXPECT_NO_THROW(sweep.Validate());
}

TEST(TuneOptions, TheSweepsSettingsDoNotGoWithLogs) {
  TuneOptions o;
  o.from = {"some/dir"};
  o.trials = 3;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr("belong to --sweep")));
  o.trials.reset();
  o.agent = "fixed";
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("--agent fixed: tune fits the volitional decay")));
}

// A small FrozenLake sweep: every phase announces its runs and ticks each.
TEST(RunTune, EachPhaseAnnouncesAndCountsItsRuns) {
  TuneOptions o;
  o.sweep = true;
  o.trials = 2;  // on the default grid's 7 rates
  o.grid_search = 4;
  o.validate = 3;
  std::vector<std::pair<std::string, long>> phases;
  long ticks = 0;
  TuneHooks hooks;
  hooks.phase = [&](const std::string& phase, long runs) {
    phases.emplace_back(phase, runs);
  };
  hooks.run_finished = [&] { ++ticks; };
  const TuneOutcome outcome = RunTune(o, hooks);
  ASSERT_EQ(phases.size(), 3u);
  // 7 rates and the fixed learner's reference, 2 trials each.
  EXPECT_EQ(phases[0], std::make_pair(std::string("sweep"), 16L));
  EXPECT_EQ(phases[1], std::make_pair(std::string("grid search"), 8L));
  EXPECT_EQ(phases[2].first, "validation");
  long total = 0;
  for (const auto& [phase, runs] : phases) total += runs;
  EXPECT_EQ(ticks, total);
  EXPECT_EQ(outcome.invocation.at("trials"), 2);
  EXPECT_EQ(outcome.invocation.at("grid_search"), 4);
  ASSERT_TRUE(outcome.validation.has_value());
}

}  // namespace
}  // namespace volohm::tune
