#include "experiments/replicate/replicate_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::replicate {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ReplicateConfig, YamlSetsNestedOptions) {
  ReplicateOptions o;
  ApplyReplicateConfig(
      "map: 8x8\ntrials: 7\nagents: [volitional, vdbe]\nprotocol: "
      "released\nbudget: 80\n"
      "volitional: {factor: 0.9, trigger: both, decay: exponential}\nevent: "
      "auto\n"
      "metrics: {sampen: {comparison: inclusive}}\n",
      "cfg.yaml", o);
  EXPECT_EQ(o.map, "8x8");
  EXPECT_EQ(o.trials, 7);
  EXPECT_EQ(o.agents, (std::vector<std::string>{"volitional", "vdbe"}));
  EXPECT_EQ(o.protocol, Protocol::kReleased);
  EXPECT_EQ(o.ResolvedBudget(), 80);
  EXPECT_DOUBLE_EQ(o.agent.volitional.factor, 0.9);
  EXPECT_EQ(o.agent.volitional.trigger, learning::VolitionalTrigger::kBoth);
  EXPECT_EQ(o.agent.volitional.decay, learning::VolitionalDecay::kExponential);
  EXPECT_TRUE(o.event.automatic);
  EXPECT_EQ(o.sampen.comparison, core::MatchComparison::kInclusive);
}

// The `config` block of summary.json is accepted as it is and reproduces the
// options.
TEST(ReplicateConfig, SummaryConfigRoundTrips) {
  ReplicateOptions original;
  original.map = "8x8";
  original.protocol = Protocol::kReleased;
  original.agent.volitional.window = 7;
  original.agent.ph_reset.test.lambda = 4.5;
  original.event.cells = {10, 20};
  ReplicateOptions loaded;
  ApplyReplicateConfig(ConfigToJson(original).dump(), "summary.json", loaded);
  EXPECT_EQ(ConfigToJson(loaded), ConfigToJson(original));
}

TEST(ReplicateConfig, ThreadsAreReadButNeverWritten) {
  ReplicateOptions o;
  ApplyReplicateConfig("threads: 2\n", "c.yaml", o);
  EXPECT_EQ(o.threads, 2);
  EXPECT_FALSE(ConfigToJson(o).contains("threads"));
}

TEST(ReplicateConfig, AgentsAndEventTakeTheirOwnSpellings) {
  ReplicateOptions o;
  ApplyReplicateConfig("agents: all\nevent: auto\n", "c.yaml", o);
  EXPECT_EQ(o.agents, learning::KnownAgentNames());
  EXPECT_TRUE(o.event.automatic);
  EXPECT_EQ(ConfigToJson(o).at("event"), "auto");
  EXPECT_THAT(
      [&] { ApplyReplicateConfig("\nevent: somewhere\n", "c.yaml", o); },
      ThrowsMessage<core::InputError>(
          HasSubstr("c.yaml:2: key 'event': expected a list of cells or "
                    "auto, got \"somewhere\"")));
  for (const char* big : {"event: [4294967305]\n", "event: [-4294967296]\n",
                          "event: [18446744073709551615]\n"}) {
    EXPECT_THAT([&] { ApplyReplicateConfig(big, "c.yaml", o); },
                ThrowsMessage<core::InputError>(
                    HasSubstr("expected a list of cells or auto")))
        << big;
  }
  EXPECT_THAT(
      [&] { ApplyReplicateConfig("agents: [fixed, 3]\n", "c.yaml", o); },
      ThrowsMessage<core::InputError>(
          HasSubstr("key 'agents': expected all or a list of agent "
                    "names")));
}

TEST(ReplicateConfig, UnknownKeyIsNamedWithTheKnownOnes) {
  ReplicateOptions o;
  EXPECT_THAT(
      [&] {
        ApplyReplicateConfig("trials: 3\nvolitional:\n  spkie: 1\n", "cfg.yaml",
                             o);
      },
      ThrowsMessage<core::InputError>(HasSubstr(
          "cfg.yaml:3: unknown key 'volitional.spkie'; expected one of")));
}

TEST(ReplicateConfig, WrongTypeIsNamed) {
  ReplicateOptions o;
  EXPECT_THAT([&] { ApplyReplicateConfig("trials: many\n", "cfg.yaml", o); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "cfg.yaml:1: key 'trials' has the value 'many'; expected an "
                  "integer")));
  EXPECT_THAT(
      [&] { ApplyReplicateConfig("protocol: sloppy\n", "cfg.yaml", o); },
      ThrowsMessage<core::InputError>(
          HasSubstr("expected one of corrected, released")));
}

TEST(ReplicateConfig, MalformedYamlGivesTheLine) {
  ReplicateOptions o;
  EXPECT_THAT(
      [&] {
        ApplyReplicateConfig("trials: 5\nagents: [fixed\n", "cfg.yaml", o);
      },
      ThrowsMessage<core::InputError>(HasSubstr("cfg.yaml:")));
}

TEST(ReplicateConfig, MissingFileIsNamed) {
  ReplicateOptions o;
  EXPECT_THAT([&] { LoadReplicateConfig("/nonexistent.yaml", o); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("/nonexistent.yaml: cannot open")));
}

}  // namespace
}  // namespace volohm::replicate
