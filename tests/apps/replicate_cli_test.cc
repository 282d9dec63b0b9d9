// End-to-end: the volohm binary, its files and its messages on bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;

using volohm::testing::CommandRun;
using volohm::testing::Volohm;

std::string FreshDir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("volohm_e2e_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string WriteFile(const std::string& name, const std::string& contents) {
  // The pid keeps parallel test processes (ctest -j) from writing the same
  // file.
  const auto path = std::filesystem::temp_directory_path() /
                    ("volohm_e2e_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(path) << contents;
  return path.string();
}

TEST(VolohmCli, VersionAndHelp) {
  const CommandRun version = Volohm("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_FALSE(version.output.empty());
  const CommandRun help = Volohm("replicate --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag : {"--map", "--slippery", "--agents", "--trials",
                           "--seed", "--threads", "--protocol", "--criterion",
                           "--budget", "--config", "--out", "--quiet"}) {
    EXPECT_THAT(help.output, HasSubstr(flag));
  }
}

TEST(VolohmCli, ReplicatePrintsThePaperBesideTheMeasurements) {
  const CommandRun run = Volohm("replicate --trials 4 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text :
       {"paper mean", "110.32", "65.48", "IQM [95% CI]", "Student t(df)",
        "log-rank p", "Paper claims", "volitional", "random", "fixed"}) {
    EXPECT_THAT(run.output, HasSubstr(text));
  }
}

TEST(VolohmCli, ReplicateOutWritesEveryFile) {
  const std::string dir = FreshDir("out");
  const CommandRun run =
      Volohm("replicate --trials 3 --quiet --threads 2 --out " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file :
       {"summary.json", "trials.csv", "episodes.csv", "report.md",
        "learning_curve.gp", "kaplan_meier.gp", "sampen.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  const auto summary = nlohmann::json::parse(Read(dir + "/summary.json"));
  EXPECT_EQ(summary["agents"]["fixed"]["n"], 3);
  EXPECT_EQ(summary["comparisons"].size(), 2u);
  const std::string trials = Read(dir + "/trials.csv");
  EXPECT_EQ(
      trials.rfind(
          "agent,trial,seed,mastered,converged,episodes,mi_bits,sampen", 0),
      0u);
  const std::string episodes = Read(dir + "/episodes.csv");
  EXPECT_EQ(
      episodes.rfind("agent,trial,episode,return,steps,epsilon,sampen", 0), 0u);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos)
        << entry.path();
  }
}

TEST(VolohmCli, SameSeedSameSummaryOnOneOrTwoThreads) {
  const std::string a = FreshDir("det1"), b = FreshDir("det2");
  ASSERT_EQ(
      Volohm("replicate --trials 5 --quiet --threads 1 --out " + a).exit_code,
      0);
  ASSERT_EQ(
      Volohm("replicate --trials 5 --quiet --threads 2 --out " + b).exit_code,
      0);
  auto sa = nlohmann::json::parse(Read(a + "/summary.json"));
  auto sb = nlohmann::json::parse(Read(b + "/summary.json"));
  sa.erase("timing");
  sb.erase("timing");
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(Read(a + "/trials.csv"), Read(b + "/trials.csv"));
}

TEST(VolohmCli, ConfigFromASummaryReproducesIt) {
  const std::string a = FreshDir("cfg1"), b = FreshDir("cfg2");
  ASSERT_EQ(
      Volohm("replicate --trials 3 --quiet --protocol released --out " + a)
          .exit_code,
      0);
  auto sa = nlohmann::json::parse(Read(a + "/summary.json"));
  const std::string config = WriteFile("config.json", sa["config"].dump());
  ASSERT_EQ(
      Volohm("replicate --quiet --config " + config + " --out " + b).exit_code,
      0);
  auto sb = nlohmann::json::parse(Read(b + "/summary.json"));
  sa.erase("timing");
  sb.erase("timing");
  EXPECT_EQ(sa, sb);
}

struct BadInput {
  const char* name;
  std::string args;
  const char* message;
};

void PrintTo(const BadInput& b, std::ostream* os) {
  *os << b.name << ": " << b.args;
}

// A map whose tables exceed the memory cap is refused before they are
// allocated: 1024 x 1024 states x 4 actions x 8 bytes = 32 MiB per thread,
// against a cap lowered to 16 MiB.
TEST(VolohmCli, RefusesAMapOverTheMemoryCap) {
  std::string rows = "S" + std::string(1023, 'F') + "\n";
  for (int r = 1; r < 1023; ++r) rows += std::string(1024, 'F') + "\n";
  rows += std::string(1023, 'F') + "G\n";
  const std::string map = WriteFile("big.txt", rows);
  setenv("VOLOHM_MEMORY_CAP_MB", "16", 1);
  const CommandRun run = Volohm("replicate --quiet --map " + map);
  unsetenv("VOLOHM_MEMORY_CAP_MB");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output,
              HasSubstr("(1048576 states x 4 actions, 1 trials at once) needs "
                        "about 32.0 MiB, more than the memory cap of 16.0 "
                        "MiB"));
  std::filesystem::remove(map);
}

class VolohmBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(VolohmBadInput, ExitsTwoWithOneClearMessageAndWritesNothing) {
  const std::string dir = FreshDir(std::string("bad_") + GetParam().name);
  const CommandRun run = Volohm(GetParam().args + " --quiet --out " + dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr(GetParam().message));
  EXPECT_FALSE(std::filesystem::exists(dir))
      << "bad input must not create " << dir;
}

INSTANTIATE_TEST_SUITE_P(
    Replicate, VolohmBadInput,
    ::testing::Values(
        BadInput{"agent", "replicate --agents fixed,wizard",
                 "unknown agent 'wizard'"},
        BadInput{"flag", "replicate --trails 5", "--trails"},
        BadInput{"zero_trials", "replicate --trials 0",
                 "trials = 0 is invalid"},
        BadInput{"text_trials", "replicate --trials abc",
                 "--trials: 'abc': expected an integer in decimal"},
        BadInput{"octal_trials", "replicate --trials 010",
                 "--trials: '010': expected an integer in decimal (no "
                 "leading zero)"},
        BadInput{"hex_trials", "replicate --trials 0x10",
                 "--trials: '0x10': expected an integer"},
        BadInput{"fraction_trials", "replicate --trials 2.5",
                 "--trials: '2.5': expected an integer"},
        BadInput{"negative_seed", "replicate --seed -1",
                 "--seed: '-1': expected an integer >= 0"},
        BadInput{"empty_seed", "replicate --seed ''",
                 "--seed: '': expected an integer >= 0"},
        BadInput{"overflowing_seed", "replicate --seed 18446744073709551616",
                 "at most 2^64 - 1"},
        BadInput{"overflowing_trials", "replicate --trials 2147483648",
                 "--trials"},
        BadInput{"zero_threads", "replicate --threads 0",
                 "threads = 0 is invalid"},
        BadInput{"negative_budget", "replicate --budget -5",
                 "budget = -5 is invalid"},
        BadInput{"protocol", "replicate --protocol sloppy",
                 "protocol 'sloppy' is unknown"},
        BadInput{"event_outside", "replicate --event 99",
                 "event cell 99 lies outside"},
        BadInput{"event_cuts_goal", "replicate --event 14",
                 "disconnects the goal"},
        BadInput{"missing_map", "replicate --map /nonexistent/lake.txt",
                 "/nonexistent/lake.txt: cannot open"},
        BadInput{"ragged_map",
                 "replicate --map " + WriteFile("ragged.txt", "SFF\nFG\n"),
                 "row has 2 tiles but the first row has 3"},
        BadInput{"no_goal",
                 "replicate --map " + WriteFile("nogoal.txt", "SFF\nFFF\n"),
                 "no goal tile"},
        BadInput{"bad_char",
                 "replicate --map " + WriteFile("badchar.txt", "SFQ\nFFG\n"),
                 "unknown map character 'Q'"},
        BadInput{"nan_config",
                 "replicate --config " +
                     WriteFile("nan.yaml", "volitional: {factor: .nan}\n"),
                 "nan.yaml:1: key 'volitional.factor' has the value '.nan'; "
                 "expected a number: finite, in decimal"},
        BadInput{
            "octal_config",
            "replicate --config " + WriteFile("octal.yaml", "trials: 010\n"),
            "octal.yaml:1: key 'trials' has the value '010'"},
        BadInput{"duplicate_key",
                 "replicate --config " +
                     WriteFile("twice.yaml", "trials: 3\nseed: 1\ntrials: 4\n"),
                 "twice.yaml:3: key 'trials' appears again (first at line "
                 "1); expected each key once"},
        BadInput{"zero_alpha",
                 "replicate --config " +
                     WriteFile("alpha.yaml", "learner: {alpha: 0}\n"),
                 "learner.alpha = 0 is invalid"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
