// The reference cases of ../shared/data/sampen/CASES.md, each with its source.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/info_metrics.h"

namespace volohm::core {
namespace {

std::vector<double> ReadNumbers(const std::string& path, int skip_lines) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::string line;
  for (int i = 0; i < skip_lines; ++i) std::getline(in, line);
  std::vector<double> x;
  double v;
  while (in >> v) x.push_back(v);
  return x;
}

SampleEntropyOptions Absolute(int m, double r, MatchComparison comparison) {
  SampleEntropyOptions o;
  o.m = m;
  o.r = r;
  o.tolerance = ToleranceRule::kAbsolute;
  o.comparison = comparison;
  return o;
}

// nolds' default tolerance: 0.1164 * (0.5627 * ln(m) + 1.3334) * SD (divisor N
// - 1).
double NoldsTolerance(const std::vector<double>& x, int m) {
  double mean = 0;
  for (const double v : x) mean += v / x.size();
  double ss = 0;
  for (const double v : x) ss += (v - mean) * (v - mean);
  return 0.1164 * (0.5627 * std::log(m) + 1.3334) *
         std::sqrt(ss / (x.size() - 1));
}

// Case A: nolds test_sampen_base, hand-counted.
TEST(SampleEntropyCases, NoldsHandCountedVectors) {
  const std::vector<double> x1 = {0, 1, 5, 4, 1, 0, 1, 5, 3};
  EXPECT_NEAR(NoldsTolerance(x1, 2), 0.410851, 1e-6);
  auto r = SampleEntropy(
      x1, Absolute(2, NoldsTolerance(x1, 2), MatchComparison::kStrict));
  EXPECT_EQ(r.a, 1);
  EXPECT_EQ(r.b, 2);
  EXPECT_NEAR(r.value, 0.693147, 1e-6);

  r = SampleEntropy({1, 2, 1, 2.4, 1, 4},
                    Absolute(1, 0.5, MatchComparison::kStrict));
  EXPECT_EQ(r.a, 2);
  EXPECT_EQ(r.b, 4);
  EXPECT_NEAR(r.value, 0.693147, 1e-6);

  r = SampleEntropy({0,   20, 1,   2,   3,   4,   40, 60,  1.4, 2.4,
                     3.4, 80, 100, 1.4, 2.4, 3.4, 4,  120, 140, 180},
                    Absolute(3, 0.5, MatchComparison::kStrict));
  EXPECT_EQ(r.a, 1);
  EXPECT_EQ(r.b, 4);
  EXPECT_NEAR(r.value, 1.386294, 1e-6);
}

// Case C: nolds test_sampen_logistic, the logistic map x <- r x (1 - x) from
// 0.45.
TEST(SampleEntropyCases, LogisticMapOrderAndChaos) {
  const auto logistic = [](double rate) {
    std::vector<double> x;
    double v = 0.45;
    for (int i = 0; i < 1000; ++i) {
      v = rate * v * (1 - v);
      x.push_back(v);
    }
    return x;
  };
  for (const double rate : {2.8, 3.3, 3.5}) {
    const auto x = logistic(rate);
    const auto r = SampleEntropy(
        x, Absolute(2, NoldsTolerance(x, 2), MatchComparison::kStrict));
    EXPECT_NEAR(r.value, 0.0, 1e-3) << "r = " << rate;
  }
  auto chaotic = logistic(3.9);
  chaotic.erase(chaotic.begin(), chaotic.begin() + 100);
  const auto r = SampleEntropy(chaotic, Absolute(2, NoldsTolerance(chaotic, 2),
                                                 MatchComparison::kStrict));
  EXPECT_NEAR(r.value, 0.50755, 1e-3);
}

// Case D: antropy's doctests and unit test (r = 0.2 x population SD, strict).
TEST(SampleEntropyCases, AntropySineRampAndRandom) {
  SampleEntropyOptions
      o;  // the defaults are antropy's: m 2, 0.2 x SD (ddof 0), strict
  std::vector<double> sine(3000);
  for (int n = 0; n < 3000; ++n) sine[n] = std::sin(2 * M_PI * n / 100);
  auto r = SampleEntropy(sine, o);
  EXPECT_NEAR(r.tolerance, 0.14142135623730948, 1e-12);
  EXPECT_EQ(r.a, 481443);
  EXPECT_EQ(r.b, 566823);
  EXPECT_NEAR(r.value, 0.1633, 5e-5);

  std::vector<double> ramp(1000);
  for (int n = 0; n < 1000; ++n) ramp[n] = n;
  r = SampleEntropy(ramp, o);
  EXPECT_EQ(r.a, 55233);
  EXPECT_EQ(r.b, 55233);
  EXPECT_EQ(r.value, 0.0);

  const auto random =
      ReadNumbers(std::string(VOLOHM_SHARED_DATA) +
                      "/sampen/antropy_RANDOM_TS_mt19937_seed1234567_3000.txt",
                  0);
  ASSERT_EQ(random.size(), 3000u);
  r = SampleEntropy(random, o);
  EXPECT_NEAR(r.tolerance, 0.05740430330162854, 1e-12);
  EXPECT_EQ(r.a, 6278);
  EXPECT_EQ(r.b, 56231);
  EXPECT_NEAR(r.value, 2.192, 5e-4);
}

// Case E: EntropyHub's example 1 (r = 0.2 x population SD, inclusive <=), m =
// 0..4.
TEST(SampleEntropyCases, EntropyHubGaussianExample) {
  const auto x = ReadNumbers(
      std::string(VOLOHM_SHARED_DATA) + "/sampen/entropyhub_gaussian.txt", 1);
  ASSERT_EQ(x.size(), 5000u);
  const std::vector<double> published = {2.1789, 2.1757, 2.1819, 2.2209,
                                         2.1756};
  const std::vector<int64_t> a = {1414258, 160520, 18106, 1964, 223};
  const std::vector<int64_t> b = {12497500, 1413976, 160487, 18101, 1964};
  for (int m = 0; m <= 4; ++m) {
    SampleEntropyOptions o;
    o.m = m;
    o.comparison = MatchComparison::kInclusive;
    const auto r = SampleEntropy(x, o);
    EXPECT_EQ(r.a, a[m]) << "m = " << m;
    EXPECT_EQ(r.b, b[m]) << "m = " << m;
    EXPECT_NEAR(r.value, published[m], 1e-3) << "m = " << m;
  }
}

// Case F: a hand-checkable vector; < against <= on integer data.
TEST(SampleEntropyCases, HandCountedInclusiveAndStrict) {
  const std::vector<double> x = {0, 1, 5, 4, 1, 0, 1, 5, 3};
  const std::vector<int64_t> a_inclusive = {14, 5, 2, 1},
                             b_inclusive = {36, 13, 4, 1};
  const std::vector<double> v_inclusive = {0.944462, 0.955511, 0.693147, 0};
  const std::vector<int64_t> a_strict = {5, 2, 1, 0}, b_strict = {36, 5, 2, 1};
  const std::vector<double> v_strict = {1.974081, 0.916291, 0.693147, INFINITY};
  for (int m = 0; m <= 3; ++m) {
    auto r = SampleEntropy(x, Absolute(m, 1.0, MatchComparison::kInclusive));
    EXPECT_EQ(r.a, a_inclusive[m]) << "m = " << m;
    EXPECT_EQ(r.b, b_inclusive[m]) << "m = " << m;
    EXPECT_NEAR(r.value, v_inclusive[m], 1e-6) << "m = " << m;
    r = SampleEntropy(x, Absolute(m, 1.0, MatchComparison::kStrict));
    EXPECT_EQ(r.a, a_strict[m]) << "m = " << m;
    EXPECT_EQ(r.b, b_strict[m]) << "m = " << m;
    if (std::isinf(v_strict[m])) {
      EXPECT_TRUE(std::isinf(r.value));
    } else {
      EXPECT_NEAR(r.value, v_strict[m], 1e-6) << "m = " << m;
    }
    const auto half =
        SampleEntropy(x, Absolute(m, 0.5, MatchComparison::kStrict));
    EXPECT_EQ(half.a, r.a);
    EXPECT_EQ(half.b, r.b);
  }
}

}  // namespace
}  // namespace volohm::core
