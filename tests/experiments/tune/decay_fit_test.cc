#include "experiments/tune/decay_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/check.h"
#include "core/rng.h"

namespace volohm::tune {
namespace {

struct Truth {
  double y0 = 2.0;
  double y_inf = 0.3;
  double kappa = 0.1;
};

// A trace of `n` episodes from `truth` with Gaussian noise of SD `sigma`.
void Synthesize(const Truth& truth, int n, double sigma, core::Rng& rng,
                std::vector<double>& t, std::vector<double>& y) {
  t.clear();
  y.clear();
  for (int i = 0; i < n; ++i) {
    t.push_back(i);
    y.push_back(truth.y_inf +
                (truth.y0 - truth.y_inf) * std::exp(-truth.kappa * i) +
                sigma * rng.Normal());
  }
}

TEST(DecayFit, RecoversExactData) {
  std::vector<double> t, y;
  core::Rng rng(1);
  Synthesize({}, 40, 0.0, rng, t, y);
  const DecayFit fit = FitDecay(t, y, {}, "exact");
  EXPECT_NEAR(fit.y0.value, 2.0, 1e-6);
  EXPECT_NEAR(fit.y_inf.value, 0.3, 1e-6);
  EXPECT_NEAR(fit.kappa.value, 0.1, 1e-6);
  EXPECT_NEAR(fit.r2, 1.0, 1e-9);
}

TEST(DecayFit, FitsARecoveryCurveThatRises) {
  std::vector<double> t, y;
  core::Rng rng(2);
  Synthesize({0.0, 1.0, 0.05}, 120, 0.05, rng, t, y);
  const DecayFit fit = FitDecay(t, y, {}, "return");
  EXPECT_TRUE(fit.identifiable) << fit.note;
  EXPECT_TRUE(fit.kappa.Covers(0.05));
  EXPECT_NEAR(fit.y_inf.value, 1.0, 0.05);
}

// The check: over 100 seeded repetitions each parameter's interval
// covers the truth. A correct 95% interval covers it in at least 95 of 100 with
// probability 0.62 only, so the 95% intervals must cover in at least 90 (a
// correct one fails that with probability 0.01) and the 99% intervals in at
// least 95 (probability of failing 0.003).
TEST(DecayFit, IntervalsCoverTheTruthAtTheirLevel) {
  const Truth truth;
  int covered95[3] = {0, 0, 0}, covered99[3] = {0, 0, 0};
  DecayFitOptions at99;
  at99.confidence = 0.99;
  for (int rep = 0; rep < 100; ++rep) {
    core::Rng rng(1000 + rep);
    std::vector<double> t, y;
    Synthesize(truth, 60, 0.08, rng, t, y);
    const DecayFit f95 = FitDecay(t, y, {}, "synthetic");
    const DecayFit f99 = FitDecay(t, y, at99, "synthetic");
    ASSERT_TRUE(f95.identifiable) << f95.note;
    covered95[0] += f95.y0.Covers(truth.y0);
    covered95[1] += f95.y_inf.Covers(truth.y_inf);
    covered95[2] += f95.kappa.Covers(truth.kappa);
    covered99[0] += f99.y0.Covers(truth.y0);
    covered99[1] += f99.y_inf.Covers(truth.y_inf);
    covered99[2] += f99.kappa.Covers(truth.kappa);
  }
  for (int i = 0; i < 3; ++i) {
    std::printf("parameter %d: 95%% covers %d, 99%% covers %d of 100\n", i,
                covered95[i], covered99[i]);
    EXPECT_GE(covered95[i], 90) << "parameter " << i;
    EXPECT_GE(covered99[i], 95) << "parameter " << i;
  }
}

TEST(DecayFit, OutliersDoNotMoveTheRate) {
  const Truth truth;
  core::Rng rng(7);
  std::vector<double> t, y;
  Synthesize(truth, 80, 0.05, rng, t, y);
  for (size_t i = 5; i < y.size(); i += 10) y[i] += 3.0;  // 8 gross outliers
  const DecayFit fit = FitDecay(t, y, {}, "outliers");
  DecayFitOptions least_squares;
  least_squares.huber_k = 1e9;
  const DecayFit plain = FitDecay(t, y, least_squares, "outliers");
  EXPECT_GE(fit.outliers, 8);
  EXPECT_LT(std::fabs(fit.y_inf.value - truth.y_inf),
            0.25 * std::fabs(plain.y_inf.value - truth.y_inf));
  EXPECT_NEAR(fit.kappa.value, truth.kappa, 0.1 * truth.kappa);
  EXPECT_NEAR(fit.y_inf.value, truth.y_inf, 0.03);
}

TEST(DecayFit, AFlatTraceIsNotIdentifiable) {
  core::Rng rng(3);
  std::vector<double> t, y;
  Synthesize({1.0, 1.0, 0.1}, 50, 0.05, rng, t, y);
  const DecayFit fit = FitDecay(t, y, {}, "flat");
  EXPECT_FALSE(fit.identifiable);
  EXPECT_FALSE(fit.note.empty());
}

TEST(DecayFit, RefusesDegenerateInput) {
  using ::testing::HasSubstr;
  const std::vector<double> t = {0, 1, 2, 3, 4}, y = {1, 0.5, 0.3, 0.2, 0.1};
  try {
    FitDecay(t, y, {}, "trace volitional/3");
    FAIL() << "five points were fitted";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("trace volitional/3"));
    EXPECT_THAT(e.what(), HasSubstr("at least 8 points, got 5"));
  }
  std::vector<double> t10, y10;
  for (int i = 0; i < 10; ++i) {
    t10.push_back(i);
    y10.push_back(std::exp(-0.3 * i));
  }
  y10[4] = std::numeric_limits<double>::quiet_NaN();
  try {
    FitDecay(t10, y10, {}, "nan trace");
    FAIL() << "a NaN was fitted";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("point 4 is not finite"));
  }
  EXPECT_THROW(FitDecay(std::vector<double>(10, 1.0), y, {}, "one time"),
               core::InputError);
}

}  // namespace
}  // namespace volohm::tune
