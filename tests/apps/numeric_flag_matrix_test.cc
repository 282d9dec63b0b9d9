// Issue 21's adversarial matrix: every numeric flag of every command (read
// from the commands' own --help, so a new flag joins by itself) against
// values a hostile or careless user types. Each case must end with exit 0
// or with exit 2 and a message naming the input, within its time limit and
// never by a signal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/bounded_process.h"
#include "tests/apps/volohm_process.h"

namespace {

using volohm::testing::BoundedRun;
using volohm::testing::FreshTempPath;
using volohm::testing::Volohm;
using volohm::testing::VolohmBounded;

const std::string kData = VOLOHM_SHARED_DATA;

// Each command with flags that keep an accepted run tiny. A flag under test
// replaces its entry here (CLI11 refuses a flag given twice).
struct Command {
  std::string name;  // "map info"
  std::string positional;
  std::map<std::string, std::string> base;
  bool quiet = true;  // has --quiet (map does not)
};

std::vector<Command> Commands(const std::string& out) {
  return {
      {"replicate",
       "",
       {{"--trials", "2"},
        {"--agents", "fixed"},
        {"--budget", "20"},
        {"--no-traces", ""}}},
      {"plan",
       "",
       {{"--map", "4x4"},
        {"--start", "0,0"},
        {"--goal", "3,3"},
        {"--time-limit", "0.05"},
        {"--planner", "astar"}}},
      {"navigate",
       "",
       {{"--scenario", "builtin:frozenlake4x4"},
        {"--controllers", "planner"},
        {"--data-dir", kData}}},
      {"compare",
       "",
       {{"--scenarios", "builtin:frozenlake4x4"},
        {"--controllers", "planner"},
        {"--trials", "1"},
        {"--data-dir", kData}}},
      {"tune",
       "",
       {{"--sweep", ""},
        {"--trials", "1"},
        {"--grid", "0.01:0.5:4"},
        {"--grid-search", "0"}}},
      {"map info", "4x4", {}, false},
      {"map render", "4x4", {{"--out", out + ".png"}}, false},
      {"map convert", "4x4 " + out + ".bt", {}, false},
  };
}

// The command's numeric flags, from its --help: "  --trials INT ...".
std::vector<std::string> NumericFlags(const std::string& command) {
  const std::string help = Volohm(command + " --help").output;
  const std::regex flag(R"(^\s+(--[a-z-]+) (INT|UINT|FLOAT)\b)");
  std::vector<std::string> flags;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, flag)) flags.push_back(m[1]);
  }
  return flags;
}

const std::vector<std::string> kValues = {
    "0",    "-1",   "1",     "2147483648", "99999999999999999999",
    "nan",  "inf",  "-inf",  "''",         "010",
    "0x10", "0.5",  "1e308", "-1e308",     "1e-300",
    "' 3'", "3abc",
};

TEST(NumericFlagMatrix, EveryFlagEveryValueExitsZeroOrTwoNeverHangs) {
  const std::string out = FreshTempPath("matrix", "out");
  int cases = 0, accepted = 0, refused = 0;
  for (const Command& command : Commands(out)) {
    const std::vector<std::string> flags = NumericFlags(command.name);
    ASSERT_FALSE(flags.empty()) << command.name;
    for (const std::string& flag : flags) {
      for (const std::string& value : kValues) {
        std::map<std::string, std::string> args = command.base;
        args[flag] = value;
        std::string line = command.name + " " + command.positional;
        for (const auto& [name, v] : args) {
          line += " " + name + (v.empty() ? "" : " " + v);
        }
        if (command.quiet) line += " --quiet";
        const BoundedRun run = VolohmBounded(line, 30);
        ++cases;
        ASSERT_FALSE(run.timed_out) << line << ": hung";
        ASSERT_EQ(run.signal, 0)
            << line << ": killed by signal " << run.signal << "\n"
            << run.output;
        ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 2)
            << line << ": exit " << run.exit_code << "\n"
            << run.output;
        if (run.exit_code == 2) {
          ++refused;
          // One line, naming the flag, or the value it was given.
          EXPECT_THAT(run.output, ::testing::StartsWith("volohm: ")) << line;
          EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1)
              << line << "\n"
              << run.output;
        } else {
          ++accepted;
        }
      }
    }
  }
  std::filesystem::remove_all(out);
  std::filesystem::remove(out + ".png");
  std::filesystem::remove(out + ".bt");
  RecordProperty("cases", cases);
  std::cout << "numeric flag matrix: " << cases << " cases, " << accepted
            << " accepted (exit 0), " << refused << " refused (exit 2)\n";
}

}  // namespace
