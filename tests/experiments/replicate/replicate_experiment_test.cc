#include "experiments/replicate/replicate_experiment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::replicate {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ReplicateOptions Small() {
  ReplicateOptions o;
  o.trials = 6;
  o.bootstrap_resamples = 100;
  return o;
}

nlohmann::json WithoutTiming(nlohmann::json summary) {
  summary.erase("timing");
  return summary;
}

TEST(Replicate, SameSeedSameSummaryWhateverTheThreadCount) {
  ReplicateOptions o = Small();
  o.agents = learning::KnownAgentNames();
  o.threads = 1;
  const auto one = RunReplicate(o);
  o.threads = 2;
  const auto two = RunReplicate(o);
  EXPECT_EQ(WithoutTiming(SummaryToJson(one, Summarize(one))),
            WithoutTiming(SummaryToJson(two, Summarize(two))));
  for (size_t i = 0; i < one.trials.size(); ++i) {
    EXPECT_EQ(one.trials[i].trace.size(), two.trials[i].trace.size());
  }
}

TEST(Replicate, DifferentSeedsDiffer) {
  ReplicateOptions o = Small();
  const auto a = RunReplicate(o);
  o.seed += 1;
  const auto b = RunReplicate(o);
  EXPECT_NE(WithoutTiming(SummaryToJson(a, Summarize(a))),
            WithoutTiming(SummaryToJson(b, Summarize(b))));
}

TEST(Replicate, TrialMastersAppliesTheEventAndConverges) {
  const ReplicateOptions o = Small();
  const TrialResult t =
      RunReplicateTrial(o, core::NamedFrozenLakeMap("4x4"), "fixed", 0);
  EXPECT_TRUE(t.mastered);
  EXPECT_GE(t.pretrain_episodes, o.mastery.k);
  EXPECT_EQ(t.event_cells, (std::vector<int>{9}));
  EXPECT_TRUE(t.greedy.converged);
  EXPECT_GE(t.greedy.episodes, o.greedy_k);
  EXPECT_TRUE(t.behaviour.converged);
  EXPECT_GE(t.behaviour.episodes, o.behaviour_window);
  EXPECT_GE(t.post_episodes, std::max(t.greedy.episodes, t.behaviour.episodes));
  EXPECT_GE(t.post_episodes, o.min_post_episodes);
  EXPECT_GT(t.mi_bits, 0.0);
  // Traces: the pre-event tail, then one row per post-event episode.
  ASSERT_FALSE(t.trace.empty());
  EXPECT_EQ(t.trace.front().episode, -o.pre_trace_episodes + 1);
  EXPECT_EQ(t.trace.back().episode, t.post_episodes);
}

TEST(Replicate, CensoredTrialsEnterAtTheBudget) {
  ReplicateOptions o = Small();
  o.budget = 3;  // shorter than the behaviour window of 5: nobody can converge
  const auto result = RunReplicate(o);
  for (const auto& t : result.trials) {
    EXPECT_FALSE(t.behaviour.converged);
    EXPECT_EQ(t.behaviour.episodes, 3);
    EXPECT_LE(t.post_episodes, 3);
  }
  const auto summary = Summarize(result);
  for (const auto& a : summary.agents) {
    EXPECT_EQ(a.behaviour.censored, a.n);
    EXPECT_DOUBLE_EQ(a.behaviour.mean, 3.0);
    EXPECT_TRUE(std::isinf(a.behaviour.km_median));
  }
}

TEST(Replicate, ReleasedProtocolCapsAtFifty) {
  ReplicateOptions o = Small();
  o.protocol = Protocol::kReleased;
  const auto result = RunReplicate(o);
  for (const auto& t : result.trials) {
    EXPECT_LE(t.behaviour.episodes, 50);
    EXPECT_LE(t.post_episodes, 50);
  }
}

TEST(Replicate, AutomaticEventBlocksACellOfTheGreedyRoute) {
  ReplicateOptions o = Small();
  o.event.automatic = true;
  o.event.cells.clear();
  const auto result = RunReplicate(o);
  for (const auto& t : result.trials) {
    ASSERT_EQ(t.event_cells.size(), 1u);
    const int cell = t.event_cells[0];
    EXPECT_EQ(result.map[cell], core::Tile::kFrozen);
    core::TileMap changed = result.map;
    changed[cell] = core::Tile::kHole;
    EXPECT_GE(core::ShortestRouteLength(changed), 6);
  }
}

TEST(Replicate, SlipperyMapRuns) {
  ReplicateOptions o = Small();
  o.slippery = true;
  o.trials = 2;
  o.budget = 100;
  o.mastery.max_episodes = 300;
  const auto result = RunReplicate(o);
  EXPECT_EQ(result.trials.size(), 6u);
}

TEST(Replicate, RejectsAnEventThatDisconnectsTheGoal) {
  ReplicateOptions o = Small();
  o.event.cells = {14};
  EXPECT_THAT([&] { RunReplicate(o); }, ThrowsMessage<core::InputError>(
                                            HasSubstr("disconnects the goal")));
}

TEST(Replicate, ProgressCallbackSeesEveryTrial) {
  ReplicateOptions o = Small();
  o.threads = 2;
  std::atomic<int> done{0};
  RunReplicate(o, [&] { done++; });
  EXPECT_EQ(done.load(), 18);
}

}  // namespace
}  // namespace volohm::replicate
