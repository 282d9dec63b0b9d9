#include "experiments/compare/compare_sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/check.h"
#include "tests/temp_path.h"

namespace volohm::compare {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Temp(const std::string& name) {
  return volohm::testing::FreshTempPath("compare_sweep", name);
}

// The mazes: 2 scenarios x `trials`, each run a few milliseconds.
SweepOptions Mazes(int trials) {
  SweepOptions o;
  o.suite = "sutton-barto";
  o.controllers = "fixed,volitional";
  o.trials = trials;
  o.seed = 5;
  return o;
}

// One small navigation scenario, one learner.
SweepOptions Lake(int trials) {
  SweepOptions o;
  o.scenarios = "builtin:frozenlake4x4";
  o.controllers = "volitional";
  o.trials = trials;
  o.episodes = 30;
  o.data_dir = VOLOHM_SHARED_DATA;
  return o;
}

TEST(SweepOptions, DefaultIsValid) {
  EXPECT_NO_THROW(SweepOptions().Validate());
}

TEST(SweepOptions, NamesTheOptionThatIsWrong) {
  SweepOptions o;
  o.suite = "builtin";
  o.scenarios = "builtin:warehouse";
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("--suite and --scenarios exclude each other")));
  o = SweepOptions();
  o.threads = 0;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("--threads 0: expected")));
  o = SweepOptions();
  o.resume = true;
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("--resume needs --out")));
  o = SweepOptions();
  o.movingai.map = "x.map";
  o.suite = "sutton-barto";
  EXPECT_THAT([&] { o.Validate(); }, ThrowsMessage<core::InputError>(
                                         HasSubstr("make the movingai suite")));
}

TEST(RunSweep, SumsUpEveryRunAndDoesNotDependOnThreads) {
  SweepOptions o = Mazes(3);
  long announced = -1;
  int finished = 0;
  SweepHooks hooks;
  hooks.start = [&](long todo, long resumed) {
    announced = todo;
    EXPECT_EQ(resumed, 0);
  };
  hooks.run_finished = [&] { ++finished; };
  const SweepSummary one = RunSweep(o, hooks);
  EXPECT_EQ(announced, 6);
  EXPECT_EQ(finished, 6);
  EXPECT_EQ(one.expected_runs, 6u);
  ASSERT_TRUE(one.mazes.has_value());
  EXPECT_FALSE(one.navigation.has_value());
  EXPECT_EQ(one.manifest.suite, "sutton-barto");
  o.threads = 2;
  const SweepSummary two = RunSweep(o);
  EXPECT_EQ(one.lines, two.lines);
  EXPECT_EQ(one.FormatReport(), two.FormatReport());
}

TEST(RunSweep, AResumedSweepRunsOnlyWhatIsMissing) {
  SweepOptions o = Mazes(2);
  o.out = Temp("resume");
  const SweepSummary first = RunSweep(o);
  o.resume = true;
  long todo = -1, resumed = -1;
  SweepHooks hooks;
  hooks.start = [&](long t, long r) { todo = t, resumed = r; };
  const SweepSummary again = RunSweep(o, hooks);
  EXPECT_EQ(todo, 0);
  EXPECT_EQ(resumed, 4);
  EXPECT_EQ(again.FormatReport(), first.FormatReport());
  // Without --resume the store is not overwritten.
  o.resume = false;
  EXPECT_THAT([&] { RunSweep(o); },
              ThrowsMessage<core::InputError>(HasSubstr("--resume")));
  std::filesystem::remove_all(o.out);
}

TEST(MergeSweeps, ShardsMergeIntoTheWholeSweep) {
  const SweepSummary whole = RunSweep(Mazes(3));
  std::vector<std::string> dirs;
  for (const char* shard : {"1/2", "2/2"}) {
    SweepOptions o = Mazes(3);
    o.shard = shard;
    o.out = Temp(std::string("shard") + shard[0]);
    const SweepSummary part = RunSweep(o);
    EXPECT_LT(part.lines.size(), whole.lines.size());
    dirs.push_back(o.out);
  }
  const std::string out = Temp("merged");
  const SweepSummary merged = MergeSweeps(dirs, out);
  EXPECT_EQ(merged.lines.size(), whole.lines.size());
  EXPECT_EQ(merged.FormatReport(), whole.FormatReport());
  EXPECT_EQ(merged.manifest.shard, "1/1");
  for (const std::string& d : dirs) std::filesystem::remove_all(d);
  std::filesystem::remove_all(out);
}

TEST(MergeSweeps, RefusesAnotherSweep) {
  SweepOptions a = Mazes(1), b = Mazes(1);
  a.out = Temp("merge_a");
  b.out = Temp("merge_b");
  b.seed = 6;
  RunSweep(a);
  RunSweep(b);
  EXPECT_THAT(
      [&] {
        MergeSweeps({a.out, b.out}, Temp("merge_out"));
      },
      ThrowsMessage<core::InputError>(HasSubstr("another sweep")));
  std::filesystem::remove_all(a.out);
  std::filesystem::remove_all(b.out);
}

TEST(RunSweep, ANavigationSweepRecordsItsSettingsAndController) {
  const SweepSummary s = RunSweep(Lake(2));
  ASSERT_TRUE(s.navigation.has_value());
  EXPECT_EQ(s.manifest.suite, "scenarios");
  EXPECT_EQ(s.manifest.scenarios,
            std::vector<std::string>{"builtin:frozenlake4x4"});
  EXPECT_EQ(s.manifest.settings.at("episodes"), 30);
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_TRUE(s.lines[0].at("controllers").contains("volitional"));
}

}  // namespace
}  // namespace volohm::compare
