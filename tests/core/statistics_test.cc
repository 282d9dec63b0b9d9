#include "core/statistics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"

namespace volohm::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::vector<double> kA = {12, 15, 9, 30, 22, 18, 25, 11, 40, 16};
const std::vector<double> kB = {20, 35, 28, 19, 45, 33, 27, 50, 24, 31, 29};

TEST(Statistics, MeanSdMedian) {
  EXPECT_DOUBLE_EQ(Mean({1, 2, 3, 4}), 2.5);
  EXPECT_NEAR(StandardDeviation({1, 2, 3, 4}, 1), std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_NEAR(StandardDeviation({1, 2, 3, 4}, 0), std::sqrt(1.25), 1e-15);
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
}

// scipy.stats.trim_mean(x, 0.25).
TEST(Statistics, InterquartileMeanMatchesScipyTrimMean) {
  EXPECT_DOUBLE_EQ(InterquartileMean({1, 2, 3, 4, 5, 6, 7, 8, 9, 100}), 5.5);
  EXPECT_DOUBLE_EQ(InterquartileMean({5, 1, 9, 3, 7}), 5.0);
  EXPECT_DOUBLE_EQ(InterquartileMean({7}), 7.0);
  EXPECT_DOUBLE_EQ(InterquartileMeanOfSorted({1, 2, 3, 4, 5, 6, 7, 8, 9, 100}),
                   5.5);
}

TEST(Statistics, RejectsEmptyAndNonFinite) {
  EXPECT_THAT([] { Mean({}); },
              ThrowsMessage<InputError>(HasSubstr("needs at least 1 value")));
  EXPECT_THAT(
      [] {
        Mean({1, NAN});
      },
      ThrowsMessage<InputError>(HasSubstr("non-finite")));
  EXPECT_THAT(
      [] {
        StudentTTest({1}, {1, 2});
      },
      ThrowsMessage<InputError>(HasSubstr("needs at least 2 values")));
}

// Reference values: scipy 1.10 stats.ttest_ind(kA, kB) and equal_var=False.
TEST(Statistics, TTestsMatchScipy) {
  const TTestResult student = StudentTTest(kA, kB);
  EXPECT_NEAR(student.t, -2.663633950267928, 1e-12);
  EXPECT_DOUBLE_EQ(student.df, 19);
  EXPECT_NEAR(student.p, 0.015344974947012913, 1e-10);
  const TTestResult welch = WelchTTest(kA, kB);
  EXPECT_NEAR(welch.t, -2.662705348256195, 1e-12);
  EXPECT_NEAR(welch.df, 18.783588199206378, 1e-10);
  EXPECT_NEAR(welch.p, 0.015475018059792607, 1e-10);
}

TEST(Statistics, CohensDUsesPooledSd) {
  // Means 2 and 4, both SDs 1 (n = 3 each): d = -2.
  EXPECT_NEAR(CohensD({1, 2, 3}, {3, 4, 5}), -2.0, 1e-15);
}

// Reference values: scipy.stats.mannwhitneyu(method="asymptotic",
// use_continuity=True).
TEST(Statistics, MannWhitneyMatchesScipy) {
  MannWhitneyResult r = MannWhitneyU(kA, kB);
  EXPECT_DOUBLE_EQ(r.u, 20.0);
  EXPECT_NEAR(r.p, 0.015123134403066842, 1e-10);
  EXPECT_NEAR(r.prob_a_less, 1 - 20.0 / 110, 1e-15);
  r = MannWhitneyU({1, 2, 2, 3, 3, 3, 4, 5}, {3, 3, 4, 4, 5, 5, 6, 6, 7});
  EXPECT_DOUBLE_EQ(r.u, 11.0);
  EXPECT_NEAR(r.p, 0.01630200829707017, 1e-10);
}

TEST(Statistics, MannWhitneyOfIdenticalSamplesIsOne) {
  const MannWhitneyResult r = MannWhitneyU({5, 5, 5}, {5, 5});
  EXPECT_DOUBLE_EQ(r.p, 1.0);
  EXPECT_DOUBLE_EQ(r.prob_a_less, 0.5);
}

TEST(Statistics, BootstrapIsSeededAndCoversTheMean) {
  std::vector<double> x;
  Rng data(3);
  for (int i = 0; i < 200; ++i) x.push_back(data.Normal() + 10);
  const auto mean = [](const std::vector<double>& s) { return Mean(s); };
  Rng r1(5), r2(5);
  const Interval a = BootstrapCi(x, mean, 1000, 0.95, r1);
  const Interval b = BootstrapCi(x, mean, 1000, 0.95, r2);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LT(a.low, Mean(x));
  EXPECT_GT(a.high, Mean(x));
  // The standard error of the mean of 200 unit normals is 0.0707: the 95%
  // interval spans about 2 x 1.96 x 0.0707 = 0.277.
  EXPECT_NEAR(a.high - a.low, 0.277, 0.05);
}

TEST(Statistics, BootstrapHandsTheStatisticSortedResamples) {
  Rng rng(1);
  BootstrapCi(
      {5, 3, 9, 1, 7},
      [](const std::vector<double>& s) {
        EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
        return s.front();
      },
      50, 0.9, rng);
}

// Hand-computed: times 1 2 2 3 4 5, the 2nd 2 and the 4 censored.
TEST(KaplanMeier, StepsAndMedian) {
  const CensoredSample s{{1, 2, 2, 3, 4, 5},
                         {true, true, false, true, false, true}};
  const KaplanMeierCurve curve = KaplanMeier(s);
  ASSERT_EQ(curve.steps.size(), 5u);
  EXPECT_NEAR(curve.steps[0].survival, 5.0 / 6, 1e-15);
  EXPECT_EQ(curve.steps[1].at_risk, 5);
  EXPECT_EQ(curve.steps[1].censored, 1);
  EXPECT_NEAR(curve.steps[1].survival, 4.0 / 6, 1e-15);
  EXPECT_NEAR(curve.steps[2].survival, 4.0 / 9, 1e-15);
  EXPECT_NEAR(curve.steps[3].survival, 4.0 / 9, 1e-15);
  EXPECT_NEAR(curve.steps[4].survival, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(curve.median, 3);
}

TEST(KaplanMeier, MedianIsInfiniteWhenMostAreCensored) {
  const CensoredSample s{{10, 10, 10, 3}, {false, false, false, true}};
  EXPECT_TRUE(std::isinf(KaplanMeier(s).median));
}

// Hand-computed: a = {1, 2, 3+}, b = {2, 4}. Events at 1 (n 3/2), 2 (n 2/2, one
// each), 4 (n 0/1): O_a = 2, E_a = 0.6 + 1 = 1.6, V = 0.24 + 1/3 = 0.57333;
// chi2 = 0.16 / V; p from scipy chi2.sf.
TEST(LogRank, HandComputedExample) {
  const CensoredSample a{{1, 2, 3}, {true, true, false}};
  const CensoredSample b{{2, 4}, {true, true}};
  const LogRankResult r = LogRankTest(a, b);
  EXPECT_DOUBLE_EQ(r.observed_a, 2);
  EXPECT_NEAR(r.expected_a, 1.6, 1e-15);
  EXPECT_NEAR(r.chi_squared, 0.16 / (0.24 + 1.0 / 3), 1e-12);
  EXPECT_NEAR(r.p, 0.597311573194272, 1e-10);
}

TEST(LogRank, IdenticalSamplesDoNotDiffer) {
  const CensoredSample a{{1, 2, 3, 4}, {true, true, true, false}};
  const LogRankResult r = LogRankTest(a, a);
  EXPECT_NEAR(r.chi_squared, 0.0, 1e-15);
  EXPECT_NEAR(r.p, 1.0, 1e-12);
}

TEST(CensoredSample, RejectsMismatchedSizes) {
  const CensoredSample s{{1, 2}, {true}};
  EXPECT_THAT([&] { s.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("2 times but 1")));
}

}  // namespace
}  // namespace volohm::core

namespace volohm::core {
namespace {

// Two strata in which a and b are alike, but a is mostly in the fast one and
// b in the slow one: pooled, a looks faster; within the strata it is not.
Strata<std::vector<double>> SimpsonStrata() {
  const std::vector<double> fast = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<double> slow = {101, 102, 103, 104, 105, 106,
                                    107, 108, 109, 110, 111, 112};
  return {{fast, {3.5, 9.5}}, {{103.5, 109.5}, slow}};
}

TEST(VanElteren, SeesNoDifferenceWithinStrataWherePoolingDoes) {
  std::vector<double> a, b;
  for (const auto& [sa, sb] : SimpsonStrata()) {
    a.insert(a.end(), sa.begin(), sa.end());
    b.insert(b.end(), sb.begin(), sb.end());
  }
  EXPECT_LT(MannWhitneyU(a, b).p, 0.01);
  const MannWhitneyResult r = VanElterenTest(SimpsonStrata());
  EXPECT_GT(r.p, 0.8);
  EXPECT_NEAR(r.prob_a_less, 0.5, 0.05);
}

// One stratum: Mann-Whitney's normal approximation without the continuity
// correction.
TEST(VanElteren, WithOneStratumIsMannWhitneyWithoutContinuity) {
  const std::vector<double> a = {1.2, 3.4, 2.2, 5.0, 0.3, 2.2};
  const std::vector<double> b = {4.1, 6.3, 2.2, 7.7, 5.5};
  const MannWhitneyResult mw = MannWhitneyU(a, b);
  const double z = std::abs(mw.u - 15.0) / std::sqrt(mw.variance);
  const double p = std::erfc(z / std::sqrt(2.0));
  const MannWhitneyResult r = VanElterenTest({{a, b}});
  EXPECT_NEAR(r.p, p, 1e-12);
  EXPECT_NEAR(r.prob_a_less, mw.prob_a_less, 1e-12);
}

TEST(StratifiedLogRank, SumsTheStrata) {
  Strata<CensoredSample> strata;
  for (const auto& [sa, sb] : SimpsonStrata()) {
    strata.push_back({{sa, std::vector<bool>(sa.size(), true)},
                      {sb, std::vector<bool>(sb.size(), true)}});
  }
  CensoredSample a, b;
  for (const auto& [sa, sb] : strata) {
    a.time.insert(a.time.end(), sa.time.begin(), sa.time.end());
    a.observed.insert(a.observed.end(), sa.observed.begin(), sa.observed.end());
    b.time.insert(b.time.end(), sb.time.begin(), sb.time.end());
    b.observed.insert(b.observed.end(), sb.observed.begin(), sb.observed.end());
  }
  EXPECT_LT(LogRankTest(a, b).p, 0.01);
  EXPECT_GT(StratifiedLogRankTest(strata).p, 0.5);
  // One stratum is the plain test.
  EXPECT_DOUBLE_EQ(StratifiedLogRankTest({{a, b}}).p, LogRankTest(a, b).p);
}

}  // namespace
}  // namespace volohm::core
