#include "experiments/tune/response_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/rng.h"

namespace volohm::tune {
namespace {

// Runs at 8 log-spaced rates in [0.01, 1] from R(x) = a / x + b x + c with
// Gaussian noise of SD `sigma`, `trials` runs each.
std::vector<SurfacePoint> Sweep(double a, double b, double c, double sigma,
                                int trials, core::Rng& rng) {
  std::vector<SurfacePoint> points;
  for (int i = 0; i < 8; ++i) {
    const double x = 0.01 * std::pow(100.0, i / 7.0);
    for (int k = 0; k < trials; ++k) {
      points.push_back({x, a / x + b * x + c + sigma * rng.Normal(), false});
    }
  }
  return points;
}

TEST(ResponseSurface, RecoversAKnownSurfaceExactly) {
  core::Rng rng(1);
  const SurfaceFit fit =
      FitResponseSurface(Sweep(0.5, 200, 10, 0, 3, rng), {}, "exact");
  EXPECT_NEAR(fit.params[0], 0.5, 1e-6);
  EXPECT_NEAR(fit.params[1], 200, 1e-4);
  EXPECT_NEAR(fit.params[2], 10, 1e-4);
  EXPECT_TRUE(fit.interior) << fit.note;
  EXPECT_NEAR(fit.optimum, std::sqrt(0.5 / 200), 1e-6);
  EXPECT_NEAR(fit.r2, 1.0, 1e-9);
}

// The check, over 50 seeded noisy sweeps: the optimum's 95% interval
// covers the known minimiser sqrt(a / b) = 0.05 (a correct interval covers it
// in at least 44 of 50 with probability 0.97).
TEST(ResponseSurface, OptimumIntervalCoversTheKnownMinimiser) {
  const double a = 0.5, b = 200, c = 10, truth = std::sqrt(a / b);
  int covered = 0;
  for (int rep = 0; rep < 50; ++rep) {
    core::Rng rng(500 + rep);
    const SurfaceFit fit =
        FitResponseSurface(Sweep(a, b, c, 8, 20, rng), {}, "noisy");
    ASSERT_TRUE(fit.interior) << fit.note;
    covered += fit.optimum_ci.low <= truth && truth <= fit.optimum_ci.high;
  }
  EXPECT_GE(covered, 44);
}

TEST(ResponseSurface, LogQuadraticFindsTheMinimumOfAParabolaInLogX) {
  std::vector<SurfacePoint> points;
  const double truth = 0.08;
  for (int i = 0; i < 7; ++i) {
    const double x = 0.01 * std::pow(100.0, i / 6.0);
    const double u = std::log(x / truth);
    points.push_back({x, 30 + 12 * u * u, false});
    points.push_back({x, 31 + 12 * u * u, false});
  }
  SurfaceOptions options;
  options.model = SurfaceModel::kLogQuadratic;
  const SurfaceFit fit = FitResponseSurface(points, options, "parabola");
  EXPECT_TRUE(fit.interior) << fit.note;
  EXPECT_NEAR(fit.optimum, truth, 1e-6);
}

// A cost that only falls with x has no interior optimum: the edge is
// reported, with the reason (b at its bound, or a minimiser beyond the range)
// and no interval.
TEST(ResponseSurface, AMonotoneCostReportsTheEdge) {
  core::Rng rng(4);
  const SurfaceFit fit =
      FitResponseSurface(Sweep(0.5, 0, 10, 0.1, 5, rng), {}, "monotone");
  EXPECT_FALSE(fit.interior);
  EXPECT_DOUBLE_EQ(fit.optimum, 1.0);
  EXPECT_TRUE(std::isnan(fit.optimum_ci.low));
  EXPECT_THAT(fit.note, ::testing::HasSubstr("edge"));
}

TEST(ResponseSurface, CountsCensoredRunsAndRefusesDegenerateInput) {
  using ::testing::HasSubstr;
  core::Rng rng(5);
  std::vector<SurfacePoint> points = Sweep(0.5, 200, 10, 1, 3, rng);
  points[0].censored = true;
  points[0].cost = 1000;
  EXPECT_EQ(FitResponseSurface(points, {}, "one censored").censored, 1);
  EXPECT_EQ(FitResponseSurface(points, {}, "one censored").groups[0].censored,
            1);

  std::vector<SurfacePoint> all_censored = points;
  for (auto& p : all_censored) p.censored = true;
  try {
    FitResponseSurface(all_censored, {}, "sweep.jsonl");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sweep.jsonl: every one of the 24 runs"));
  }
  const std::vector<SurfacePoint> three = {
      {0.1, 5, false}, {0.2, 4, false}, {0.3, 6, false}, {0.3, 6, false}};
  try {
    FitResponseSurface(three, {}, "three rates");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least 4 distinct"));
  }
  points[3].cost = std::nan("");
  EXPECT_THROW(FitResponseSurface(points, {}, "nan"), core::InputError);
  points[3].cost = 1;
  points[3].x = 0;
  EXPECT_THROW(FitResponseSurface(points, {}, "zero rate"), core::InputError);
}

}  // namespace
}  // namespace volohm::tune
