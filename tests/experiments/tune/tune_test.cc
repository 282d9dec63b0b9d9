#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "experiments/tune/tune_analysis.h"
#include "experiments/tune/tune_summary.h"
#include "experiments/tune/tune_target.h"

namespace volohm::tune {
namespace {

using ::testing::HasSubstr;

replicate::ReplicateOptions Lake(int threads = 1) {
  replicate::ReplicateOptions o;
  o.threads = threads;
  return o;
}

TEST(RateGrid, ParsesRangesAndListsAndNamesTheFlagInErrors) {
  const auto r = ParseRateGrid("0.01:1:5", "--grid");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_DOUBLE_EQ(r.front(), 0.01);
  EXPECT_NEAR(r[2], 0.1, 1e-12);
  EXPECT_NEAR(r.back(), 1.0, 1e-12);
  EXPECT_EQ(ParseRateGrid("0.3,0.1,0.2,0.4", "--grid"),
            (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
  EXPECT_THAT(
      [] { ParseRateGrid("0.1,0.2,0.2,0.3", "--grid"); },
      ::testing::ThrowsMessage<core::InputError>(HasSubstr("4 distinct")));
  EXPECT_THAT([] { ParseRateGrid("1:0.1:5", "--grid"); },
              ::testing::ThrowsMessage<core::InputError>(
                  HasSubstr("--grid: '1:0.1:5': expected LOW < HIGH")));
  EXPECT_THROW(ParseRateGrid("0.1:x:5", "--grid"), core::InputError);
  EXPECT_THROW(ParseRateGrid("0.1:1:3", "--grid"), core::InputError);
  EXPECT_THROW(ParseRateGrid("-0.1,0.2,0.3,0.4", "--grid"), core::InputError);
}

TEST(DecayRate, MapsToTheFactorOrTheRate) {
  learning::VolitionalOptions v;
  SetDecayRate(0.1, v);
  EXPECT_DOUBLE_EQ(v.factor, std::exp(-0.1));
  EXPECT_NEAR(DecayRateOf(v), 0.1, 1e-15);
  v.decay = learning::VolitionalDecay::kExponential;
  SetDecayRate(0.002, v);
  EXPECT_DOUBLE_EQ(v.rate, 0.002);
  EXPECT_DOUBLE_EQ(DecayRateOf(v), 0.002);
}

// A small FrozenLake sweep: four rates, six trials each, and everything the
// tune layer fits from it.
TEST(TuneSweep, FitsASweepAndDoesNotDependOnThreads) {
  const std::vector<double> rates = {0.01, 0.04, 0.16, 0.64};
  const TuneData one = RunRateSweep(FrozenLakeTarget(Lake(1), "volitional"),
                                    rates, 7, 6, Traces::kKeep);
  const TuneData two = RunRateSweep(FrozenLakeTarget(Lake(2), "volitional"),
                                    rates, 7, 6, Traces::kKeep);
  ASSERT_EQ(one.runs.size(), 24u);
  ASSERT_EQ(one.traces.size(), 24u);
  for (size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].cost, two.runs[i].cost);
    EXPECT_EQ(one.traces[i].entropy, two.traces[i].entropy);
  }
  EXPECT_NEAR(one.base_rate, -std::log(0.95), 1e-12);
  const TuneAnalysis a = AnalyzeTune(one, {});
  EXPECT_EQ(a.surface.groups.size(), 4u);
  EXPECT_EQ(a.fits.size(), 48u);  // entropy and return per trace
  EXPECT_GE(a.surface.optimum, 0.01);
  EXPECT_LE(a.surface.optimum, 0.64);
  EXPECT_EQ(a.grid.evaluations, 24);
  ASSERT_EQ(a.entropy_rates.size(), 1u);
  EXPECT_EQ(a.entropy_rates[0].traces, 24);
}

TEST(TuneSweep, RatesShareTheirTrialSeeds) {
  // At one rate twice, the runs are identical: every rate sees the same
  // seeds, so the sweep compares rates, not luck.
  const TuneData d = RunRateSweep(FrozenLakeTarget(Lake(), "volitional"),
                                  {0.05, 0.05}, 3, 5, Traces::kDrop);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d.runs[i].cost, d.runs[i + 5].cost);
}

TEST(TuneValidation, PairsTheArmsOnHeldOutSeeds) {
  const TuneTarget target = FrozenLakeTarget(Lake(), "volitional");
  const Validation v = RunValidation(
      target, {{"default", 0.0513}, {"tuned", 0.0513}, {"grid-best", 0.3}}, 3,
      8);
  ASSERT_EQ(v.arms.size(), 3u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(v.arms[0].runs[i].cost, v.arms[1].runs[i].cost);
  }
  EXPECT_EQ(v.verdict, "equal");
  ASSERT_EQ(v.comparisons.size(), 2u);
  EXPECT_EQ(v.comparisons[0].b, "default");
  // Held out: the sweep's seed 3 and the validation's seed differ, and so do
  // their runs' seeds.
  EXPECT_NE(v.seed, 3u);
  EXPECT_THROW(RunValidation(target, {{"tuned", 0.1}}, 3, 1), core::InputError);
}

TEST(TuneSummary, TunedConfigCarriesTheDecayOnly) {
  TuneOutcome o;
  o.tuned_rate = 0.2;
  nlohmann::json j = TunedConfigJson(o);
  EXPECT_EQ(j["volitional"]["decay"], "multiplicative");
  EXPECT_DOUBLE_EQ(j["volitional"]["factor"].get<double>(), std::exp(-0.2));
  EXPECT_EQ(j.size(), 1u);
  EXPECT_EQ(j["volitional"].size(), 2u);
  o.data.decay = learning::VolitionalDecay::kExponential;
  j = TunedConfigJson(o);
  EXPECT_DOUBLE_EQ(j["volitional"]["rate"].get<double>(), 0.2);
}

TEST(TuneAnalysis, RefusesRunsThatAreAllCensored) {
  TuneData d;
  d.agent = "volitional";
  for (const double rate : {0.01, 0.1, 0.2, 0.4}) {
    d.runs.push_back({"log", rate, 1000, true});
  }
  EXPECT_THAT([&] { AnalyzeTune(d, {}); },
              ::testing::ThrowsMessage<core::InputError>(
                  HasSubstr("every one of the 4 runs is censored")));
  d.runs.clear();
  EXPECT_THAT([&] { AnalyzeTune(d, {}); },
              ::testing::ThrowsMessage<core::InputError>(
                  HasSubstr("no runs of agent 'volitional'")));
}

}  // namespace
}  // namespace volohm::tune

namespace volohm::tune {
namespace {

// A surface over rates 0.01 .. 0.5 with its optimum at 0.05.
TuneOutcome Placed() {
  TuneOutcome o;
  SurfaceFit& f = o.analysis.surface;
  f.interior = true;
  f.optimum = 0.05;
  f.optimum_ci = {0.03, 0.08};
  for (const double x : {0.01, 0.05, 0.1, 0.5}) {
    SurfaceGroup g;
    g.x = x;
    f.groups.push_back(g);
  }
  return o;
}

// tune recommends only what it can place and what the held-out check finds
// better than the default.
TEST(JudgeRecommendation, RefusesAnOptimumNotPlacedOrNotBetter) {
  TuneOutcome o = Placed();
  JudgeRecommendation(o);
  EXPECT_TRUE(o.recommended);
  EXPECT_EQ(o.caveat, "");

  o = Placed();
  o.analysis.surface.optimum_ci = {1.6e-5, 6.3e3};
  JudgeRecommendation(o);
  EXPECT_FALSE(o.recommended);
  EXPECT_THAT(o.caveat, ::testing::HasSubstr("the optimum is not placed"));

  o = Placed();
  o.analysis.surface.interior = false;
  o.analysis.surface.note = "the minimum lies at the range's low end";
  JudgeRecommendation(o);
  EXPECT_FALSE(o.recommended);
  EXPECT_THAT(o.caveat, ::testing::HasSubstr("no optimum inside"));

  for (const char* verdict : {"equal", "worse"}) {
    o = Placed();
    o.validation = Validation();
    o.validation->verdict = verdict;
    JudgeRecommendation(o);
    EXPECT_FALSE(o.recommended) << verdict;
    EXPECT_THAT(o.caveat, ::testing::HasSubstr(verdict));
  }
  o = Placed();
  o.validation = Validation();
  o.validation->verdict = "better";
  JudgeRecommendation(o);
  EXPECT_TRUE(o.recommended);
}

}  // namespace
}  // namespace volohm::tune
