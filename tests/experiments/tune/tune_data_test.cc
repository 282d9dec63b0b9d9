// tune's log readers (ReadTuneData) on logs the libraries write: a compare
// run store and a navigate summary with its episodes table.
#include "experiments/tune/tune_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/check.h"
#include "core/csv_table.h"
#include "core/json_file.h"
#include "core/version.h"
#include "experiments/compare/compare_sweep.h"
#include "navigation/navigation_summary.h"
#include "tests/temp_path.h"

namespace volohm::tune {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Temp(const std::string& name) {
  return volohm::testing::FreshTempPath("tune_data", name);
}

const double kDefaultRate = DecayRateOf(learning::VolitionalOptions());

TEST(ReadTuneData, ReadsACompareRunStore) {
  compare::SweepOptions o;
  o.scenarios = "builtin:frozenlake4x4";
  o.controllers = "volitional,fixed";
  o.trials = 2;
  o.episodes = 30;
  o.data_dir = VOLOHM_SHARED_DATA;
  o.out = Temp("compare");
  compare::RunSweep(o);
  const TuneData d = ReadTuneData({o.out}, "volitional");
  EXPECT_EQ(d.kind, "compare");
  EXPECT_EQ(d.scenarios, std::vector<std::string>{"builtin:frozenlake4x4"});
  ASSERT_EQ(d.runs.size(), 2u);  // the volitional learner's only
  for (const TuneRun& run : d.runs) {
    EXPECT_DOUBLE_EQ(run.rate, kDefaultRate);
    EXPECT_GE(run.cost, 1);
    EXPECT_LE(run.cost, 30);
    if (run.censored) {
      EXPECT_EQ(run.cost, 30);  // at the budget
    }
  }
  EXPECT_DOUBLE_EQ(d.base_rate, kDefaultRate);
  EXPECT_EQ(d.config.at("episodes"), 30);
  fs::remove_all(o.out);
}

// navigate's summary.json from the library, and an episodes table of the
// columns `volohm navigate --out` writes.
std::string NavigateLog() {
  navigation::NavOptions o;
  o.scenario =
      navigation::ResolveScenario("builtin:frozenlake4x4", VOLOHM_SHARED_DATA);
  o.controllers = navigation::ParseNavControllers("learner");
  o.episodes = 30;
  const navigation::NavResult r = navigation::RunNavigation(o);
  const std::string dir = Temp("navigate");
  fs::create_directories(dir);
  core::WriteJsonAtomically(dir + "/summary.json",
                            navigation::NavigateSummaryJson(r));
  core::CsvTable episodes({"controller", "episode", "post_event", "return"});
  for (const navigation::NavEpisodeRecord& e : r.controllers[0].episodes) {
    episodes.AddRow({"learner", std::to_string(e.index),
                     e.post_event ? "1" : "0",
                     std::to_string(e.episode_return)});
  }
  episodes.WriteAtomically(dir + "/episodes.csv");
  return dir;
}

TEST(ReadTuneData, ReadsANavigateSummaryAndItsPostEventTrace) {
  const std::string dir = NavigateLog();
  const TuneData d = ReadTuneData({dir}, "volitional");
  EXPECT_EQ(d.kind, "navigate");
  EXPECT_EQ(d.scenarios, std::vector<std::string>{"builtin:frozenlake4x4"});
  ASSERT_EQ(d.runs.size(), 1u);
  EXPECT_DOUBLE_EQ(d.runs[0].rate, kDefaultRate);
  ASSERT_EQ(d.traces.size(), 1u);
  EXPECT_EQ(d.traces[0].agent, "learner");
  EXPECT_FALSE(d.traces[0].returns.empty());
  EXPECT_TRUE(d.traces[0].entropy.empty());  // navigate does not log it
  fs::remove_all(dir);
}

TEST(ReadTuneData, NamesTheDirectoryThatIsNoLog) {
  EXPECT_THAT([] { ReadTuneData({}, "volitional"); },
              ThrowsMessage<core::InputError>(HasSubstr("at least one")));
  const std::string missing = Temp("missing");
  EXPECT_THAT([&] { ReadTuneData({missing}, "volitional"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr(missing + ": not a directory")));
  const std::string empty = Temp("empty");
  fs::create_directories(empty);
  EXPECT_THAT([&] { ReadTuneData({empty}, "volitional"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("holds neither summary.json nor manifest.json")));
  core::WriteJsonAtomically(
      empty + "/summary.json",
      {{"command", "plan"}, {"schema", core::kOutputSchema}});
  EXPECT_THAT(
      [&] { ReadTuneData({empty}, "volitional"); },
      ThrowsMessage<core::InputError>(HasSubstr("written by `volohm plan`")));
  core::WriteJsonAtomically(empty + "/summary.json",
                            {{"command", "navigate"}, {"schema", 999}});
  EXPECT_THAT([&] { ReadTuneData({empty}, "volitional"); },
              ThrowsMessage<core::InputError>(HasSubstr("schema")));
  fs::remove_all(empty);
}

TEST(ReadTuneData, RefusesLogsOfTwoDecays) {
  const std::string a = NavigateLog();
  const std::string b = Temp("exponential");
  fs::create_directories(b);
  fs::copy(a, b, fs::copy_options::recursive);
  nlohmann::json summary =
      nlohmann::json::parse(std::ifstream(b + "/summary.json"));
  summary["config"]["volitional"]["decay"] = "exponential";
  core::WriteJsonAtomically(b + "/summary.json", summary);
  EXPECT_THAT(
      [&] {
        ReadTuneData({a, b}, "volitional");
      },
      ThrowsMessage<core::InputError>(HasSubstr("decay differs")));
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace volohm::tune
