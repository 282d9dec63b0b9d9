#include "experiments/replicate/replicate_summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::replicate {
namespace {

// A hand-built result: volitional converges at 10 every time, fixed at 20 or is
// censored.
ReplicateResult Synthetic() {
  ReplicateResult r;
  r.options.trials = 4;
  r.options.bootstrap_resamples = 50;
  r.options.agents = {"fixed", "volitional"};
  r.map = core::NamedFrozenLakeMap("4x4");
  for (int i = 0; i < 4; ++i) {
    TrialResult v;
    v.agent = "volitional";
    v.trial = i;
    v.mastered = true;
    v.behaviour = {true, 10 + i};
    v.greedy = {true, 8 + i};
    v.mi_bits = 1.0 + 0.01 * i;
    v.sampen = 0.5;
    r.trials.push_back(v);
    TrialResult f;
    f.agent = "fixed";
    f.trial = i;
    f.mastered = true;
    f.behaviour = i < 3 ? Convergence{true, 20 + i} : Convergence{false, 1000};
    f.greedy = {true, 30 + i};
    f.mi_bits = 0.5 + 0.01 * i;
    f.sampen = NAN;
    r.trials.push_back(f);
  }
  return r;
}

TEST(ReplicateSummary, CountsCensoringAndSummarisesBothCriteria) {
  const auto s = Summarize(Synthetic());
  const AgentSummary* fixed = s.Find("fixed");
  ASSERT_NE(fixed, nullptr);
  EXPECT_EQ(fixed->behaviour.converged, 3);
  EXPECT_EQ(fixed->behaviour.censored, 1);
  EXPECT_DOUBLE_EQ(fixed->behaviour.mean, (20 + 21 + 22 + 1000) / 4.0);
  EXPECT_DOUBLE_EQ(fixed->greedy.median, 31.5);
  EXPECT_EQ(fixed->sampen.n,
            0);  // undefined SampEn values do not enter the mean
  EXPECT_EQ(s.Find("volitional")->sampen.n, 4);
}

// A trial that never mastered the map before the event cannot re-converge:
// it is counted apart and enters no figure.
TEST(ReplicateSummary, LeavesOutTrialsThatNeverMastered) {
  ReplicateResult r = Synthetic();
  TrialResult never;
  never.agent = "fixed";
  never.trial = 4;
  never.mastered = false;
  never.behaviour = never.greedy = {true, 1};
  never.mi_bits = 9;
  r.trials.push_back(never);
  const auto s = Summarize(r);
  const AgentSummary* fixed = s.Find("fixed");
  EXPECT_EQ(fixed->n, 5);
  EXPECT_EQ(fixed->mastered, 4);
  EXPECT_EQ(fixed->behaviour.n, 4);
  EXPECT_EQ(fixed->behaviour.converged, 3);
  EXPECT_DOUBLE_EQ(fixed->greedy.median, 31.5);
  EXPECT_NEAR(fixed->mi_bits.mean, 0.515, 1e-12);
  // No trial of an agent mastered: its figures are empty, and the claims
  // about it cannot be tested.
  for (TrialResult& t : r.trials) {
    if (t.agent == "volitional") t.mastered = false;
  }
  const auto none = Summarize(r);
  EXPECT_EQ(none.Find("volitional")->behaviour.n, 0);
  EXPECT_TRUE(std::isnan(none.Find("volitional")->behaviour.mean));
  EXPECT_NE(none.claims[0].verdict, Verdict::kSupported);
  EXPECT_NE(none.claims[0].measured.find("no trial of volitional"),
            std::string::npos);
}

TEST(ReplicateSummary, ComparesVolitionalAgainstEachOtherAgentOnBothCriteria) {
  const auto s = Summarize(Synthetic());
  ASSERT_EQ(s.comparisons.size(), 2u);
  const Comparison* c =
      s.FindComparison("volitional", "fixed", Criterion::kGreedy);
  ASSERT_NE(c, nullptr);
  EXPECT_LT(c->cohens_d, 0);
  EXPECT_DOUBLE_EQ(c->mann_whitney.prob_a_less, 1.0);
}

TEST(ReplicateSummary, ClaimsFollowTheNumbers) {
  ReplicateResult r = Synthetic();
  r.options.criterion = Criterion::kGreedy;
  const auto s = Summarize(r);
  ASSERT_EQ(s.claims.size(), 5u);
  EXPECT_EQ(s.claims[0].id, "volitional-faster-than-fixed");
  EXPECT_EQ(s.claims[0].verdict,
            Verdict::kSupported);  // 9.5 vs 31.5, no overlap
  EXPECT_EQ(s.claims[1].verdict, Verdict::kSupported);  // d far beyond 0.8
  EXPECT_EQ(s.claims[2].verdict,
            Verdict::kNotTestable);  // no random agent in this run
  EXPECT_EQ(s.claims[3].verdict, Verdict::kSupported);  // MI 1.0 vs 0.5
  EXPECT_EQ(s.claims[4].verdict, Verdict::kNotTestable);
  // Swap the agents' roles: the claims must fail.
  for (auto& t : r.trials)
    t.agent = t.agent == "fixed" ? "volitional" : "fixed";
  const auto swapped = Summarize(r);
  EXPECT_EQ(swapped.claims[0].verdict, Verdict::kNotSupported);
  EXPECT_EQ(swapped.claims[1].verdict, Verdict::kNotSupported);
  EXPECT_EQ(swapped.claims[3].verdict, Verdict::kNotSupported);
}

TEST(ReplicateSummary, JsonHasTheDocumentedKeys) {
  const ReplicateResult r = Synthetic();
  const auto j = SummaryToJson(r, Summarize(r));
  for (const char* key :
       {"config", "paper", "agents", "comparisons", "claims", "version"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const auto& v = j["agents"]["volitional"];
  for (const char* key : {"n", "converged", "censored"})
    EXPECT_TRUE(v.contains(key)) << key;
  for (const char* key : {"mean", "sd", "median", "iqm", "ci95"}) {
    EXPECT_TRUE(v["episodes_to_convergence"].contains(key)) << key;
  }
  EXPECT_TRUE(v["mi_bits"].contains("mean"));
  EXPECT_TRUE(v["sampen"].contains("sd"));
  const auto& c = j["comparisons"][0];
  for (const char* key :
       {"a", "b", "student_t", "student_df", "student_p", "welch_t", "welch_df",
        "welch_p", "cohens_d", "mann_whitney_p", "logrank_p"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(j["paper"]["agents"]["volitional"]["mean"].get<double>(),
                   65.48);
}

}  // namespace
}  // namespace volohm::replicate
