#include "core/rng.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace volohm::core {
namespace {

TEST(Rng, SameSeedGivesSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(Rng, DifferentSeedsGiveDifferentStreams) {
  Rng a(1), b(2);
  EXPECT_NE(a.NextU64(), b.NextU64());
}

TEST(Rng, Uniform01StaysInUnitInterval) {
  Rng rng(7);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Rng, UniformIntCoversEachValueEvenly) {
  Rng rng(9);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[rng.UniformInt(7)];
  for (const int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng rng(11);
  double sum = 0, sum_sq = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.02);
}

TEST(DeriveSeed, DependsOnEveryPart) {
  std::set<uint64_t> seeds;
  seeds.insert(DeriveSeed(1, "replicate", "fixed", 0));
  seeds.insert(DeriveSeed(2, "replicate", "fixed", 0));
  seeds.insert(DeriveSeed(1, "compare", "fixed", 0));
  seeds.insert(DeriveSeed(1, "replicate", "random", 0));
  seeds.insert(DeriveSeed(1, "replicate", "fixed", 1));
  EXPECT_EQ(seeds.size(), 5u);
  EXPECT_EQ(DeriveSeed(1, "replicate", "fixed", 3),
            DeriveSeed(1, "replicate", "fixed", 3));
}

}  // namespace
}  // namespace volohm::core
