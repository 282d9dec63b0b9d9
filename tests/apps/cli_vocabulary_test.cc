// One CLI vocabulary (issue 18): the same rule for an existing --out in
// every command, the same controller and rule names, --scenario repeated or
// comma-listed, one meaning per flag name and one default per concept.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/apps/volohm_process.h"
#include "tests/temp_path.h"

namespace volohm::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

struct OutCommand {
  const char* name;
  const char* args;     // a quick run of the command
  const char* refusal;  // what the second run into the same --out says
};

class ExistingOut : public ::testing::TestWithParam<OutCommand> {};

// A second run into the same --out is refused and leaves it as it was;
// --force writes over it.
TEST_P(ExistingOut, IsRefusedUnlessForced) {
  const std::string out = FreshTempPath("vocabulary", GetParam().name);
  const std::string command =
      std::string(GetParam().args) + " --quiet --out " + out;
  const CommandRun first = Volohm(command);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const CommandRun again = Volohm(command);
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_THAT(again.output,
              AllOf(HasSubstr(GetParam().refusal), HasSubstr("--force")));
  const CommandRun forced = Volohm(command + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  const CommandRun help = Volohm(std::string(GetParam().name) + " --help");
  EXPECT_THAT(help.output, HasSubstr("--force"));
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, ExistingOut,
    ::testing::Values(
        OutCommand{"navigate",
                   "navigate --scenario builtin:frozenlake4x4 --controllers "
                   "planner",
                   "holds an earlier run's results"},
        OutCommand{"plan", "plan --map 4x4 --start 0,0 --goal 3,3",
                   "holds an earlier run's results"},
        OutCommand{"replicate", "replicate --trials 2",
                   "holds an earlier run's results"},
        OutCommand{"tune", "tune --sweep --trials 2 --grid 0.01:0.1:4",
                   "holds an earlier run's results"},
        OutCommand{"compare",
                   "compare --scenario builtin:frozenlake4x4 --trials 1 "
                   "--controllers planner",
                   "already holds runs"}),
    [](const auto& info) { return std::string(info.param.name); });

// A rule alone names a learner in navigate as in compare, and
// learner:RULE works in compare as in navigate.
TEST(CliVocabulary, ControllersAreNamedAlikeInNavigateAndCompare) {
  const CommandRun navigate = Volohm(
      "navigate --quiet --scenario builtin:frozenlake4x4 --episodes 5 "
      "--controllers planner,fixed");
  EXPECT_EQ(navigate.exit_code, 0) << navigate.output;
  EXPECT_THAT(navigate.output, HasSubstr("\nfixed "));
  const CommandRun compare = Volohm(
      "compare --quiet --scenario builtin:frozenlake4x4 --trials 1 "
      "--episodes 5 --controllers learner:fixed,hybrid");
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  EXPECT_THAT(compare.output, HasSubstr("learner:fixed"));
  for (const char* command : {"navigate", "compare"}) {
    EXPECT_THAT(Volohm(std::string(command) + " --help").output,
                HasSubstr("learner[:RULE], hybrid[:RULE], or a RULE alone"))
        << command;
  }
  // replicate and tune call the learners' rules rules too.
  EXPECT_THAT(Volohm("replicate --help").output, HasSubstr("--rules"));
  EXPECT_THAT(Volohm("tune --help").output, HasSubstr("--rule"));
  EXPECT_EQ(Volohm("replicate --quiet --trials 2 --rules fixed").exit_code, 0);
}

// --scenario takes several, repeated or comma-listed, in navigate and
// compare (compare's --scenarios is the same flag).
TEST(CliVocabulary, ScenarioIsRepeatedOrCommaListed) {
  const CommandRun navigate = Volohm(
      "navigate --dry-run --scenario builtin:frozenlake4x4 "
      "--scenario builtin:blocking-maze,builtin:warehouse");
  EXPECT_EQ(navigate.exit_code, 0) << navigate.output;
  for (const char* name : {"scenario frozenlake4x4", "scenario blocking-maze",
                           "scenario warehouse"}) {
    EXPECT_THAT(navigate.output, HasSubstr(name));
  }
  const std::string out = FreshTempPath("vocabulary", "two_scenarios");
  const CommandRun two = Volohm(
      "navigate --quiet --controllers planner --scenario "
      "builtin:frozenlake4x4,builtin:blocking-maze --out " +
      out);
  EXPECT_EQ(two.exit_code, 0) << two.output;
  EXPECT_THAT(two.output, HasSubstr("Wrote " + out + "/frozenlake4x4/"));
  EXPECT_THAT(two.output, HasSubstr("Wrote " + out + "/blocking-maze/"));
  const CommandRun compare = Volohm(
      "compare --quiet --trials 1 --controllers planner --scenario "
      "builtin:frozenlake4x4 --scenarios builtin:blocking-maze");
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  EXPECT_THAT(compare.output, HasSubstr("/2 "));  // recovered in k of 2 runs
}

// A scenario's name becomes a directory under --out, and cannot reach
// outside it.
TEST(CliVocabulary, ScenarioNamesStayInsideOut) {
  const std::string dir = FreshTempPath("vocabulary", "escape");
  std::filesystem::create_directories(dir + "/out");
  std::ofstream(dir + "/s.yaml")
      << "name: ../../escape\nworld:\n  grid: |\n    ....\n    ....\nstart: [0, 0]\n"
         "goal: [0, 3]\nevents:\n  - block: [0, 2]\n";
  const CommandRun run =
      Volohm("navigate --quiet --controllers planner --scenario " + dir +
             "/s.yaml,builtin:frozenlake4x4 --out " + dir + "/out");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/.._.._escape/summary.json"))
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/escape"));
}

// --cell-size is metres per cell wherever it appears; compare's map
// coarsening has its own name. The height band has one default.
TEST(CliVocabulary, OneMeaningPerFlagAndOneDefaultPerConcept) {
  EXPECT_THAT(Volohm("compare --help").output,
              AllOf(HasSubstr("--coarsen"), Not(HasSubstr("--cell-size"))));
  const CommandRun old = Volohm("compare --cell-size 4");
  EXPECT_EQ(old.exit_code, 2);
  EXPECT_THAT(old.output, HasSubstr("are now --coarsen"));
  for (const char* command :
       {"plan", "map info", "map render", "map convert"}) {
    const std::string help = Volohm(std::string(command) + " --help").output;
    EXPECT_THAT(help, HasSubstr("--z-min FLOAT=0.05")) << command;
    EXPECT_THAT(help, HasSubstr("--z-max FLOAT=0.9")) << command;
  }
}

}  // namespace
}  // namespace volohm::testing
