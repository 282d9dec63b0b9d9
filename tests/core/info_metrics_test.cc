#include "core/info_metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "core/check.h"
#include "core/rng.h"

namespace volohm::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Entropy, UniformOverFourIsTwoBits) {
  EXPECT_DOUBLE_EQ(EntropyBits({1, 1, 1, 1}), 2.0);
  EXPECT_DOUBLE_EQ(EntropyBits({5, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(EntropyBits({0, 0}), 0.0);
  EXPECT_NEAR(EntropyBits({1, 3}), 0.811278124459, 1e-12);
}

TEST(Entropy, RejectsNegativeCounts) {
  EXPECT_THAT(
      [] {
        EntropyBits({1, -1});
      },
      ThrowsMessage<InputError>(HasSubstr("count -1")));
}

TEST(MutualInformation, IndependentVariablesShareNothing) {
  EXPECT_NEAR(MutualInformationBits({2, 2, 2, 2}, 2, 2), 0.0, 1e-15);
}

TEST(MutualInformation, DeterminedVariableSharesItsEntropy) {
  // y = x over 4 equally likely values: I = H(X) = 2 bits.
  const std::vector<int> x = {0, 1, 2, 3, 0, 1, 2, 3};
  EXPECT_NEAR(MutualInformationBits(x, x, 4, 4), 2.0, 1e-12);
}

TEST(MutualInformation, PlugInValueOfASmallTable) {
  // p = [[0.4, 0.1], [0.1, 0.4]]: I = 1 - H(0.2) = 0.278071905...
  EXPECT_NEAR(MutualInformationBits({4, 1, 1, 4}, 2, 2), 1 - 0.721928094887,
              1e-12);
}

TEST(MutualInformation, RejectsOutOfRangeObservation) {
  EXPECT_THAT(
      [] {
        MutualInformationBits(std::vector<int>{0, 5}, std::vector<int>{0, 1}, 2,
                              2);
      },
      ThrowsMessage<InputError>(HasSubstr("(5, 1) lies outside")));
}

TEST(SampleEntropyOptions, DefaultIsValid) {
  EXPECT_NO_THROW(SampleEntropyOptions{}.Validate());
}

TEST(SampleEntropyOptions, RejectsNonPositiveTolerance) {
  SampleEntropyOptions o;
  o.r = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("sampen r = 0")));
  o.r = NAN;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("expected a finite r > 0")));
  o = {};
  o.m = -1;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("sampen m = -1")));
}

// The exact-match path (integer data, tolerance < 1) must count what the pair
// count counts.
TEST(SampleEntropy, FastPathAgreesWithPairCount) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> ints(300), shifted(300);
    for (int i = 0; i < 300; ++i) {
      ints[i] = rng.UniformInt(3 + trial % 4);
      shifted[i] =
          ints[i] * 1.0000001;  // not integers: forces the O(N^2) count
    }
    for (int m = 0; m <= 3; ++m) {
      SampleEntropyOptions o;
      o.m = m;
      o.tolerance = ToleranceRule::kAbsolute;
      o.r = 0.5;
      const auto fast = SampleEntropy(ints, o);
      const auto slow = SampleEntropy(shifted, o);
      EXPECT_EQ(fast.a, slow.a) << "m = " << m;
      EXPECT_EQ(fast.b, slow.b) << "m = " << m;
    }
  }
}

TEST(SampleEntropy, UndefinedWhenNoTemplatesMatch) {
  SampleEntropyOptions o;
  o.tolerance = ToleranceRule::kAbsolute;
  o.r = 0.5;
  const auto r = SampleEntropy({0, 1, 2, 3, 4, 5}, o);
  EXPECT_EQ(r.b, 0);
  EXPECT_TRUE(std::isnan(r.value));
  EXPECT_FALSE(r.defined());
}

TEST(PolicyEntropyWindow, IsTheConditionalEntropyOfTheWindowsPairs) {
  PolicyEntropyWindow w(2, 4, 2);
  EXPECT_DOUBLE_EQ(w.Bits(), 0);
  // Episode 1: state 0 takes actions 0 and 1 once each (1 bit), state 1 takes
  // action 2 twice (0 bits); H(A|S) = 0.5 * 1 + 0.5 * 0.
  w.Add(0, 0);
  w.Add(0, 1);
  w.Add(1, 2);
  w.Add(1, 2);
  w.EndEpisode();
  EXPECT_DOUBLE_EQ(w.Bits(), 0.5);
  // Episode 2: state 1 takes action 3 twice: state 1 now has 2 x action 2
  // and 2 x action 3 (1 bit), so H(A|S) = 1.
  w.Add(1, 3);
  w.Add(1, 3);
  w.EndEpisode();
  EXPECT_DOUBLE_EQ(w.Bits(), 1.0);
  // Episode 3 pushes episode 1 out: only state 1 with actions 3, 3, 0, 0.
  w.Add(1, 0);
  w.Add(1, 0);
  w.EndEpisode();
  EXPECT_DOUBLE_EQ(w.Bits(), 1.0);
  w.Add(1, 0);
  w.EndEpisode();  // episodes 3 and 4: action 0 three times
  EXPECT_DOUBLE_EQ(w.Bits(), 0.0);
  w.Clear();
  EXPECT_DOUBLE_EQ(w.Bits(), 0.0);
  EXPECT_THROW(PolicyEntropyWindow(2, 4, 0), InputError);
}

// The sliding window equals SampleEntropy of the window after every push:
// small alphabets (the flat counts), values that force the maps (negative,
// large), template lengths past the flat limit, windows shorter than a
// template, both tolerance rules and comparisons, and tolerances wide enough
// to leave the exact-match path.
TEST(SlidingSampleEntropy, RefusesAWindowItCouldNotHold) {
  for (const int window : {0, kMaxSampleEntropyWindow + 1}) {
    try {
      SlidingSampleEntropy sliding(window, SampleEntropyOptions{});
      ADD_FAILURE() << "accepted window " << window;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("expected 1 to 1048576"));
    }
  }
}

TEST(SlidingSampleEntropy, EqualsSampleEntropyOfTheWindowAfterEveryPush) {
  Rng rng(11);
  int checks = 0;
  for (int round = 0; round < 300; ++round) {
    SampleEntropyOptions options;
    options.m = static_cast<int>(rng.UniformInt(6));
    options.r = round % 7 == 0 ? 2.0 : 0.2;
    options.tolerance = round % 3 == 0   ? ToleranceRule::kSdSample
                        : round % 3 == 1 ? ToleranceRule::kSdPopulation
                                         : ToleranceRule::kAbsolute;
    if (options.tolerance == ToleranceRule::kAbsolute) options.r = 0.5;
    options.comparison =
        round % 2 ? MatchComparison::kStrict : MatchComparison::kInclusive;
    const int window = 1 + static_cast<int>(rng.UniformInt(60));
    const int alphabet = 1 + static_cast<int>(rng.UniformInt(5));
    SlidingSampleEntropy sliding(window, options);
    std::deque<int> recent;
    for (int step = 0; step < 150; ++step) {
      int value = static_cast<int>(rng.UniformInt(alphabet));
      if (round % 5 == 4 && step == 90) value = -3;  // maps from here on
      if (round % 11 == 10 && step == 40) value = 99;
      sliding.Push(value);
      recent.push_back(value);
      if (static_cast<int>(recent.size()) > window) recent.pop_front();
      const SampleEntropyResult got = sliding.Result();
      const SampleEntropyResult want = SampleEntropy(
          std::vector<double>(recent.begin(), recent.end()), options);
      ASSERT_EQ(got.a, want.a) << "round " << round << " step " << step;
      ASSERT_EQ(got.b, want.b) << "round " << round << " step " << step;
      ASSERT_EQ(got.tolerance, want.tolerance);
      if (std::isnan(want.value)) {
        ASSERT_TRUE(std::isnan(got.value));
      } else {
        ASSERT_EQ(got.value, want.value);
      }
      ++checks;
    }
  }
  EXPECT_EQ(checks, 300 * 150);
}

}  // namespace
}  // namespace volohm::core
