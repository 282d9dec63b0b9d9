// Statistics of a replicate run: per-agent distributions of episodes to
// convergence (censored runs enter at the budget and are counted), the pairwise
// tests of the volitional agent against each other agent, and the verdict on
// each claim of the paper.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/statistics.h"
#include "experiments/replicate/replicate_experiment.h"

namespace volohm::replicate {

struct EpisodesSummary {
  int n = 0;
  int converged = 0;
  int censored = 0;
  double mean = 0;  // censored runs enter at the budget
  double sd = 0;    // sample SD (divisor n - 1)
  double median = 0;
  double iqm = 0;
  core::Interval iqm_ci95;  // percentile bootstrap
  double km_median =
      0;  // Kaplan-Meier median (+inf when fewer than half converge)
};

struct MeanSd {
  int n = 0;  // values that entered (SampEn is undefined on some windows)
  double mean = 0;
  double sd = 0;
};

struct AgentSummary {
  std::string name;
  int n = 0;
  int mastered = 0;
  EpisodesSummary greedy;
  EpisodesSummary behaviour;
  MeanSd mi_bits;
  MeanSd sampen;
  double triggers_after_event = 0;  // mean per trial
  const EpisodesSummary& by(Criterion c) const {
    return c == Criterion::kGreedy ? greedy : behaviour;
  }
};

struct Comparison {
  std::string a;
  std::string b;
  Criterion criterion = Criterion::kBehaviour;
  core::TTestResult student;
  core::TTestResult welch;
  double cohens_d =
      0;  // (mean a - mean b) / pooled SD: negative when a needs fewer episodes
  core::MannWhitneyResult mann_whitney;
  core::LogRankResult logrank;
  core::TTestResult mi_welch;  // on MI bits
};

enum class Verdict { kSupported, kNotSupported, kNotTestable };
const char* VerdictName(Verdict verdict);

struct Claim {
  std::string id;
  std::string statement;  // the paper's claim, with its numbers
  std::string measured;   // what this run measured
  Verdict verdict = Verdict::kNotTestable;
};

// The paper's reported figures (PAPER.md).
struct PaperFigures {
  struct Row {
    const char* agent;
    double mean;
    double sd;
    double mi;  // NaN when not reported
  };
  static const std::vector<Row>& Rows();
  static constexpr double kStudentT = 15.98;
  static constexpr int kStudentDf = 98;
  static constexpr double kCohensD = 3.18;
};

struct ReplicateSummary {
  std::vector<AgentSummary> agents;  // in the run's agent order
  std::vector<Comparison>
      comparisons;  // volitional vs each other agent, both criteria
  std::vector<Claim> claims;

  const AgentSummary* Find(const std::string& name) const;
  const Comparison* FindComparison(const std::string& a, const std::string& b,
                                   Criterion criterion) const;
};

ReplicateSummary Summarize(const ReplicateResult& result);

// The distribution of post-event episode counts (censored runs at their
// budget, observed = converged), the IQM's interval bootstrapped with `rng`.
EpisodesSummary SummarizeEpisodeCounts(const core::CensoredSample& sample,
                                       int resamples, core::Rng& rng);
// The tests of sample a against sample b (t, Welch, d, Mann-Whitney,
// log-rank; no MI: mi_welch is NaN). `a`, `b` and `criterion` are left unset.
Comparison CompareEpisodeCounts(const core::CensoredSample& a,
                                const core::CensoredSample& b);

// The tests of `a` against `b` (agents of `result`) under criterion `c`.
Comparison CompareAgents(const ReplicateResult& result, const std::string& a,
                         const std::string& b, Criterion c);

nlohmann::json EpisodesSummaryToJson(const EpisodesSummary& s);
nlohmann::json ComparisonToJson(const Comparison& c);

// The `summary.json` document: schema, config, paper, agents, comparisons
// (headline criterion), criteria (both), claims, timing and version.
nlohmann::json SummaryToJson(const ReplicateResult& result,
                             const ReplicateSummary& summary);

// The resolved configuration, in the keys `--config` accepts.
nlohmann::json ConfigToJson(const ReplicateOptions& options);

}  // namespace volohm::replicate
