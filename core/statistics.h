// Descriptive statistics, two-sample tests and survival analysis for censored
// samples. Every function throws InputError on an input it cannot summarise
// (too few values, NaN).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "core/rng.h"

namespace volohm::core {

double Mean(const std::vector<double>& x);

// Standard deviation with divisor N - ddof (ddof 1: the sample SD; ddof 0:
// numpy's default).
double StandardDeviation(const std::vector<double>& x, int ddof = 1);

double Median(std::vector<double> x);

// Interquartile mean: the mean after removing floor(N / 4) values from each end
// of the sorted sample (scipy.stats.trim_mean(x, 0.25), the IQM of Agarwal et
// al. 2021).
double InterquartileMean(std::vector<double> x);

struct Interval {
  double low = 0;
  double high = 0;
};

// The interquartile mean of a sample already sorted in ascending order.
double InterquartileMeanOfSorted(const std::vector<double>& sorted);

// Percentile bootstrap confidence interval of `statistic`, with `resamples`
// draws from `rng`. The statistic receives each resample sorted in ascending
// order (resamples are built by counting draws over the sorted sample, so no
// resample is sorted by comparison).
Interval BootstrapCi(
    const std::vector<double>& x,
    const std::function<double(const std::vector<double>&)>& statistic,
    int resamples, double confidence, Rng& rng);

struct TTestResult {
  double t = 0;
  double df = 0;
  double p = 1;  // two-sided
};

// Two-sample t-test with a pooled variance (scipy.stats.ttest_ind,
// equal_var=True).
TTestResult StudentTTest(const std::vector<double>& a,
                         const std::vector<double>& b);

// Welch's t-test with the Welch-Satterthwaite degrees of freedom.
TTestResult WelchTTest(const std::vector<double>& a,
                       const std::vector<double>& b);

// The `probability` quantile of Student's t with `dof` degrees of freedom
// (dof > 0; +inf gives the normal quantile).
double StudentTQuantile(double probability, double dof);

// Cohen's d: (mean(a) - mean(b)) / pooled SD (divisor n_a + n_b - 2).
double CohensD(const std::vector<double>& a, const std::vector<double>& b);

struct MannWhitneyResult {
  double u = 0;  // U of sample a: #(a_i > b_j) + #(a_i == b_j) / 2
  double p =
      1;  // two-sided, normal approximation with tie and continuity corrections
  double prob_a_less = 0;  // P(a < b) + P(a == b) / 2: the probability of
                           // improvement when smaller is better
  double variance = 0;     // of U under the null, with the tie correction
};

// Mann-Whitney U test (scipy.stats.mannwhitneyu, method="asymptotic",
// use_continuity=True).
MannWhitneyResult MannWhitneyU(const std::vector<double>& a,
                               const std::vector<double>& b);

// Samples a and b within each of several strata (scenarios, say).
template <typename Sample>
using Strata = std::vector<std::pair<Sample, Sample>>;

// Van Elteren's stratified rank-sum test: each stratum's Mann-Whitney U,
// weighted by 1 / (its size + 1), summed, and its normal approximation; a
// difference between strata is not read as one between a and b. Strata with
// an empty sample are left out. prob_a_less pools the within-stratum pairs
// only. With one stratum it is Mann-Whitney's test without the continuity
// correction.
MannWhitneyResult VanElterenTest(const Strata<std::vector<double>>& strata);

// A sample of times to an event, some of them right-censored.
struct CensoredSample {
  std::vector<double> time;
  std::vector<bool> observed;  // false: censored at `time`
  void Validate() const;
};

struct SurvivalStep {
  double time = 0;
  int at_risk = 0;
  int events = 0;
  int censored = 0;
  double survival = 1;  // S(t) just after `time`
};

struct KaplanMeierCurve {
  std::vector<SurvivalStep> steps;  // one per distinct time, ascending
  double median =
      0;  // the first time with S(t) <= 0.5; +inf if S never falls that low
};

// The Kaplan-Meier estimator. At a tied time, events are counted before
// censorings.
KaplanMeierCurve KaplanMeier(const CensoredSample& sample);

struct LogRankResult {
  double chi_squared = 0;
  double p = 1;
  double observed_a = 0;
  double expected_a = 0;
};

// The two-sample log-rank (Mantel-Cox) test, chi-squared with one degree of
// freedom.
LogRankResult LogRankTest(const CensoredSample& a, const CensoredSample& b);

// The stratified log-rank test: observed minus expected events and their
// variance summed over the strata, chi-squared with one degree of freedom.
LogRankResult StratifiedLogRankTest(const Strata<CensoredSample>& strata);

}  // namespace volohm::core
